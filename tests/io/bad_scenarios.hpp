#pragma once
// Every bad scenario text of FORMATS.md "Scenario file", with the item and reason the error must
// name. Shared by the loader's unit tests (tests/io) and the command-line tests (tests/cli), so
// that the library and the executable are held to the same table.

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "landsite/expected.hpp"

namespace landsite::testing {

/// The pieces of a scenario text; an empty piece leaves its key out.
struct ScenarioParts {
  std::string name = R"("small test map")";
  std::string region = R"({"min": [0, 0], "max": [10, 10]})";
  std::string lander = R"([[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]])";
  std::string hazards = R"([[[2, 2], [4, 2], [3, 4]], [[6, 6], [8, 6], [8, 8], [6, 8]]])";
  std::string target = R"([5, 5])";
  std::string weights = R"([1, 1])";
  std::string extra;  ///< raw text appended inside the object (`"k": v`)
};

inline std::string compose(const ScenarioParts& p) {
  std::string out = "{";
  const auto add = [&out](const char* key, const std::string& value) {
    if (value.empty()) return;
    if (out.size() > 1) out += ",\n ";
    out += '"';
    out += key;
    out += "\": ";
    out += value;
  };
  add("name", p.name);
  add("region", p.region);
  add("lander", p.lander);
  add("hazards", p.hazards);
  add("target", p.target);
  add("weights", p.weights);
  if (!p.extra.empty()) out += ",\n " + p.extra;
  return out + "}\n";
}

/// The valid scenario every bad case is a variation of.
inline std::string valid_scenario_text() { return compose(ScenarioParts{}); }

/// One bad input: its text, the error code, the exact item (`hazards[3]`; "" for none, or a
/// prefix such as "line " when ending in a space) and a phrase the reason must contain.
struct BadScenario {
  std::string name;  ///< a test name: letters, digits, underscores
  std::string text;
  ErrorCode code = ErrorCode::kInvalid;
  std::string item;
  std::string reason;
};

/// True when `actual` is the expected item: equal, or starting with it when it ends in a space.
inline bool item_matches(const std::string& expected, const std::string& actual) {
  if (!expected.empty() && expected.back() == ' ') return actual.rfind(expected, 0) == 0;
  return expected == actual;
}

inline std::vector<BadScenario> bad_scenarios() {
  std::vector<BadScenario> out;
  const auto with = [](auto change) {
    ScenarioParts p;
    change(p);
    return compose(p);
  };
  const std::string valid = valid_scenario_text();

  // Text that is not one JSON value.
  out.push_back({"empty_file", "", ErrorCode::kParse, "", "is empty"});
  out.push_back({"only_white_space", " \n\t\r\n", ErrorCode::kParse, "", "white space"});
  out.push_back({"malformed_json", R"({"region": {"min": [0, 0], "max": [10, 10]}, "lander": [})",
                 ErrorCode::kParse, "line ", "malformed JSON"});
  out.push_back({"unquoted_key", "{region: 1}", ErrorCode::kParse, "line ", "malformed JSON"});
  out.push_back({"truncated_json", valid.substr(0, valid.size() * 3 / 5), ErrorCode::kParse,
                 "line ", "end of input"});
  out.push_back({"trailing_garbage", valid + "}x", ErrorCode::kParse, "line ",
                 "after the end of the JSON value"});
  out.push_back({"two_objects", valid + valid, ErrorCode::kParse, "line ",
                 "after the end of the JSON value"});
  out.push_back({"binary_junk_png_header",
                 std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\x03\x20", 20), ErrorCode::kParse,
                 "line ", "malformed JSON"});
  {
    std::mt19937 rng(42);  // fixed seed: the same junk every run
    std::string junk(4096, '\0');
    for (char& c : junk) c = static_cast<char>(rng() & 0xff);
    junk[0] = '\xfe';  // not a JSON value's first byte whatever the seed gives
    out.push_back({"binary_junk_random", junk, ErrorCode::kParse, "line ", "malformed JSON"});
  }
  out.push_back({"nul_byte_inside", valid.substr(0, 20) + std::string(1, '\0') + valid.substr(20),
                 ErrorCode::kParse, "line ", "malformed JSON"});
  out.push_back({"nul_byte_after_the_value", valid + std::string(1, '\0') + "}x", ErrorCode::kParse,
                 "line ", "NUL byte after the end of the JSON value"});
  out.push_back({"nul_byte_at_the_end", valid + std::string(1, '\0'), ErrorCode::kParse, "line ",
                 "NUL byte after the end of the JSON value"});
  out.push_back({"invalid_utf8_in_string", with([](ScenarioParts& p) { p.name = "\"a\xff\xfe\""; }),
                 ErrorCode::kParse, "line ", "malformed JSON"});
  out.push_back({"duplicate_key", with([](ScenarioParts& p) {
                   p.extra = R"("region": {"min": [0, 0], "max": [5, 5]})";
                 }),
                 ErrorCode::kParse, "region", "appears twice"});
  // Deep nesting must neither overflow the stack nor flood stderr.
  out.push_back({"deeply_nested_array", std::string(200000, '['), ErrorCode::kParse, "line ",
                 "malformed JSON"});
  out.push_back({"deeply_nested_closed", std::string(100000, '[') + std::string(100000, ']'),
                 ErrorCode::kInvalid, "", "must be a JSON object"});

  // Not an object.
  out.push_back({"top_level_list", "[1, 2, 3]", ErrorCode::kInvalid, "", "got a list"});
  out.push_back({"top_level_string", "\"paper_map\"", ErrorCode::kInvalid, "", "got a string"});
  out.push_back({"top_level_number", "42", ErrorCode::kInvalid, "", "got a number"});
  out.push_back({"top_level_null", "null", ErrorCode::kInvalid, "", "got null"});

  // Missing or wrongly typed keys.
  out.push_back({"missing_region", with([](ScenarioParts& p) { p.region.clear(); }),
                 ErrorCode::kInvalid, "region", "missing"});
  out.push_back({"missing_lander", with([](ScenarioParts& p) { p.lander.clear(); }),
                 ErrorCode::kInvalid, "lander", "missing"});
  out.push_back({"missing_hazards", with([](ScenarioParts& p) { p.hazards.clear(); }),
                 ErrorCode::kInvalid, "hazards", "missing"});
  out.push_back({"missing_region_min",
                 with([](ScenarioParts& p) { p.region = R"({"max": [1, 1]})"; }),
                 ErrorCode::kInvalid, "region.min", "missing"});
  out.push_back({"missing_region_max",
                 with([](ScenarioParts& p) { p.region = R"({"min": [1, 1]})"; }),
                 ErrorCode::kInvalid, "region.max", "missing"});
  out.push_back({"region_not_object", with([](ScenarioParts& p) { p.region = "[0, 0, 10, 10]"; }),
                 ErrorCode::kInvalid, "region", "must be an object"});
  out.push_back({"region_min_string",
                 with([](ScenarioParts& p) { p.region = R"({"min": "0,0", "max": [10, 10]})"; }),
                 ErrorCode::kInvalid, "region.min", "got a string"});
  out.push_back({"lander_not_list", with([](ScenarioParts& p) { p.lander = R"({"body": 1})"; }),
                 ErrorCode::kInvalid, "lander", "must be a list of polygons"});
  out.push_back({"hazards_not_list", with([](ScenarioParts& p) { p.hazards = "7"; }),
                 ErrorCode::kInvalid, "hazards", "must be a list of polygons"});
  out.push_back({"lander_polygon_not_list", with([](ScenarioParts& p) { p.lander = "[5]"; }),
                 ErrorCode::kInvalid, "lander[0]", "must be a list of [x, y] vertices"});
  out.push_back({"vertex_is_string", with([](ScenarioParts& p) {
                   p.hazards = R"([[[2, 2], [4, 2], [3, 4]], [[6, 6], [8, 6], "8,8", [6, 8]]])";
                 }),
                 ErrorCode::kInvalid, "hazards[1][2]", "must be [x, y]"});
  out.push_back({"vertex_three_numbers",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [4, 2, 0], [3, 4]]])"; }),
                 ErrorCode::kInvalid, "hazards[0][1]", "got a list of 3"});
  out.push_back({"vertex_one_number",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [4], [3, 4]]])"; }),
                 ErrorCode::kInvalid, "hazards[0][1]", "got a list of 1"});
  out.push_back({"coordinate_string",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [4, "2"], [3, 4]]])"; }),
                 ErrorCode::kInvalid, "hazards[0][1][1]", "must be a number, got a string"});
  out.push_back({"coordinate_null",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [4, 2], [null, 4]]])"; }),
                 ErrorCode::kInvalid, "hazards[0][2][0]", "got null"});
  out.push_back({"coordinate_boolean", with([](ScenarioParts& p) {
                   p.lander = R"([[[-0.5, -0.5], [0.5, true], [0.5, 0.5]]])";
                 }),
                 ErrorCode::kInvalid, "lander[0][1][1]", "got a boolean"});
  out.push_back({"name_not_string", with([](ScenarioParts& p) { p.name = "7"; }),
                 ErrorCode::kInvalid, "name", "must be a string"});

  // Vertices that are not two finite numbers: nlohmann reports 1e400 as out_of_range.406
  // ("number overflow") instead of producing infinity.
  out.push_back({"coordinate_overflow",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [4, 1e400], [3, 4]]])"; }),
                 ErrorCode::kInvalid, "hazards[0][1][1]", "'1e400' overflows a double"});
  out.push_back({"coordinate_negative_overflow", with([](ScenarioParts& p) {
                   p.lander = R"([[[-0.5, -0.5], [0.5, -0.5], [-1e400, 0.5]]])";
                 }),
                 ErrorCode::kInvalid, "lander[0][2][0]", "finite"});
  out.push_back({"coordinate_overflow_integer", with([](ScenarioParts& p) {
                   p.hazards = "[[[2, 2], [4, 1" + std::string(400, '0') + "], [3, 4]]]";
                 }),
                 ErrorCode::kInvalid, "hazards[0][1][1]", "finite"});
  out.push_back({"coordinate_too_large",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [4e300, 2], [3, 4]]])"; }),
                 ErrorCode::kInvalid, "hazards[0][1][0]", "too large"});
  out.push_back({"region_overflow", with([](ScenarioParts& p) {
                   p.region = R"({"min": [0, 0], "max": [1e999, 10]})";
                 }),
                 ErrorCode::kInvalid, "region.max[0]", "finite"});

  // Polygons that are not valid convex polygons.
  out.push_back({"two_vertices",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [4, 2]]])"; }),
                 ErrorCode::kInvalid, "hazards[0]", "needs at least 3"});
  out.push_back({"empty_polygon", with([](ScenarioParts& p) { p.lander = "[[]]"; }),
                 ErrorCode::kInvalid, "lander[0]", "needs at least 3"});
  out.push_back({"closing_vertex_leaves_two", with([](ScenarioParts& p) {
                   p.hazards = R"([[[2, 2], [3, 4], [4, 2]], [[2, 2], [4, 2], [2, 2]]])";
                 }),
                 ErrorCode::kInvalid, "hazards[1]", "distinct vertices"});
  // A vertex so far away that the others merge, and vertices that differ below a double's
  // spacing at their magnitude: the reason says why, not only how many were left.
  out.push_back({"one_vertex_at_1e75",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [2.5, 2], [1e75, 3]]])"; }),
                 ErrorCode::kInvalid, "hazards[0]",
                 "2 distinct vertices, needs at least 3 (vertices closer than 1e+63, 1e-12 of the "
                 "polygon's extent 1e+75, count as one point; coordinates as large as 1e+75 are "
                 "astronomically large for a map"});
  out.push_back({"vertices_apart_below_a_doubles_spacing", with([](ScenarioParts& p) {
                   p.hazards = R"([[[1e20, 2], [100000000000000000001, 2], [1e20, 3]]])";
                 }),
                 ErrorCode::kInvalid, "hazards[0]",
                 "a double holds them only to the nearest 2.22e+04"});
  out.push_back({"collinear_zero_area",
                 with([](ScenarioParts& p) { p.hazards = R"([[[2, 2], [3, 3], [4, 4]]])"; }),
                 ErrorCode::kInvalid, "hazards[0]", "zero area"});
  out.push_back({"repeated_point", with([](ScenarioParts& p) {
                   p.hazards = R"([[[2, 2], [4, 2], [4, 4], [4, 2], [2, 4]]])";
                 }),
                 ErrorCode::kInvalid, "hazards[0]", "same point"});
  out.push_back({"self_intersecting", with([](ScenarioParts& p) {
                   p.hazards = R"([[[2, 2], [4, 2], [3, 4]], [[6, 6], [8, 8], [8, 6], [6, 8]]])";
                 }),
                 ErrorCode::kInvalid, "hazards[1]", "self-intersecting"});
  // Shapes of any form (docs/shapes.md): the ring at fault is named.
  const std::string three =
      R"([[2, 2], [4, 2], [3, 4]], [[2, 2], [4, 2], [3, 4]], [[2, 2], [4, 2], [3, 4]])";
  out.push_back({"hole_crosses_outer_ring", with([&three](ScenarioParts& p) {
                   p.hazards = "[" + three + R"(, {"outer": [[5, 5], [9, 5], [9, 9], [5, 9]],
                                   "holes": [[[8, 6], [10, 6], [10, 7], [8, 7]]]}])";
                 }),
                 ErrorCode::kInvalid, "hazards[3].holes[0]", "crosses the outer ring"});
  out.push_back({"self_intersecting_outer_ring", with([](ScenarioParts& p) {
                   p.hazards = R"([{"outer": [[5, 5], [9, 9], [9, 5], [5, 9]]}])";
                 }),
                 ErrorCode::kInvalid, "hazards[0].outer", "crosses itself"});
  out.push_back({"non_convex_self_intersecting", with([](ScenarioParts& p) {
                   p.hazards = R"([[[0, 0], [6, 0], [6, 6], [3, 1], [0, 6], [4, 3]]])";
                 }),
                 ErrorCode::kInvalid, "hazards[0]", "self-intersecting"});
  out.push_back({"hole_outside_outer_ring", with([](ScenarioParts& p) {
                   p.hazards = R"([{"outer": [[5, 5], [9, 5], [9, 9], [5, 9]],
                                    "holes": [[[1, 1], [2, 1], [2, 2]]]}])";
                 }),
                 ErrorCode::kInvalid, "hazards[0].holes[0]", "lies outside the outer ring"});
  out.push_back({"overlapping_holes", with([](ScenarioParts& p) {
                   p.hazards = R"([{"outer": [[0, 0], [9, 0], [9, 9], [0, 9]],
                                    "holes": [[[1, 1], [5, 1], [5, 5], [1, 5]],
                                              [[3, 3], [7, 3], [7, 7], [3, 7]]]}])";
                 }),
                 ErrorCode::kInvalid, "hazards[0].holes[1]", "crosses holes[0]"});
  out.push_back({"hole_touching_outer_ring_along_a_segment", with([](ScenarioParts& p) {
                   p.hazards = R"([{"outer": [[0, 0], [9, 0], [9, 9], [0, 9]],
                                    "holes": [[[2, 0], [4, 0], [4, 2], [2, 2]]]}])";
                 }),
                 ErrorCode::kInvalid, "hazards[0].holes[0]", "touches the outer ring"});
  out.push_back({"zero_area_hole", with([](ScenarioParts& p) {
                   p.hazards = R"([{"outer": [[0, 0], [9, 0], [9, 9], [0, 9]],
                                    "holes": [[[1, 1], [2, 2], [3, 3]]]}])";
                 }),
                 ErrorCode::kInvalid, "hazards[0].holes[0]", "zero area"});
  out.push_back({"zero_area_non_convex", with([](ScenarioParts& p) {
                   p.hazards = R"([{"outer": [[1, 1], [2, 2], [3, 3], [4, 4]]}])";
                 }),
                 ErrorCode::kInvalid, "hazards[0].outer", "zero area"});
  out.push_back({"shape_without_outer",
                 with([](ScenarioParts& p) { p.hazards = R"([{"holes": []}])"; }),
                 ErrorCode::kInvalid, "hazards[0].outer", "missing"});
  out.push_back({"holes_not_a_list", with([](ScenarioParts& p) {
                   p.hazards = R"([{"outer": [[0, 0], [9, 0], [9, 9]], "holes": 3}])";
                 }),
                 ErrorCode::kInvalid, "hazards[0].holes", "must be a list"});
  out.push_back({"lander_hole_outside", with([](ScenarioParts& p) {
                   p.lander = R"([{"outer": [[-1, -1], [1, -1], [1, 1], [-1, 1]],
                                   "holes": [[[2, 2], [3, 2], [3, 3]]]}])";
                 }),
                 ErrorCode::kInvalid, "lander[0].holes[0]", "lies outside"});
  {
    // A circle of 100001 vertices: valid geometry, but beyond the loader's vertex limit.
    std::string circle = "[[";
    for (int i = 0; i < 100001; ++i) {
      const double a = 2.0 * 3.14159265358979323846 * i / 100001;
      circle += (i > 0 ? ", [" : "[") + std::to_string(5.0 + 2.0 * std::cos(a)) + ", " +
                std::to_string(5.0 + 2.0 * std::sin(a)) + "]";
    }
    circle += "]]";
    out.push_back({"too_many_vertices", with([&circle](ScenarioParts& p) { p.hazards = circle; }),
                   ErrorCode::kInvalid, "hazards[0]", "at most 100000"});
  }
  // Region, weights, target, lander.
  out.push_back({"region_min_equals_max_x",
                 with([](ScenarioParts& p) { p.region = R"({"min": [3, 0], "max": [3, 10]})"; }),
                 ErrorCode::kInvalid, "region", "min must be smaller than max"});
  out.push_back({"region_min_above_max_y",
                 with([](ScenarioParts& p) { p.region = R"({"min": [0, 12], "max": [10, 10]})"; }),
                 ErrorCode::kInvalid, "region", "y: min 12 >= max 10"});
  out.push_back({"weight_zero", with([](ScenarioParts& p) { p.weights = "[0, 1]"; }),
                 ErrorCode::kInvalid, "weights[0]", "must be > 0"});
  out.push_back({"weight_negative", with([](ScenarioParts& p) { p.weights = "[1, -2]"; }),
                 ErrorCode::kInvalid, "weights[1]", "must be > 0"});
  out.push_back({"weights_not_pair", with([](ScenarioParts& p) { p.weights = "1"; }),
                 ErrorCode::kInvalid, "weights", "must be [x, y]"});
  out.push_back({"target_one_number", with([](ScenarioParts& p) { p.target = "[5]"; }),
                 ErrorCode::kInvalid, "target", "got a list of 1"});
  out.push_back({"target_three_numbers", with([](ScenarioParts& p) { p.target = "[5, 5, 0]"; }),
                 ErrorCode::kInvalid, "target", "got a list of 3"});
  out.push_back({"target_string", with([](ScenarioParts& p) { p.target = R"("5,5")"; }),
                 ErrorCode::kInvalid, "target", "got a string"});
  out.push_back({"target_coordinate_string",
                 with([](ScenarioParts& p) { p.target = R"([5, "5"])"; }), ErrorCode::kInvalid,
                 "target[1]", "must be a number"});
  out.push_back({"empty_lander", with([](ScenarioParts& p) { p.lander = "[]"; }),
                 ErrorCode::kInvalid, "lander", "needs at least one polygon"});
  return out;
}

}  // namespace landsite::testing
