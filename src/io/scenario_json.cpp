// Scenario files (FORMATS.md, "Scenario file"): the schema. The JSON reader (json_reader.hpp)
// turns the text into a DOM whose errors name where they happened; here every key is checked
// for presence and type, every polygon goes through add_shape (a convex piece as given, or the
// convex pieces of any simple polygon with holes), and the whole scenario through validate().

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "io/json_reader.hpp"
#include "io/shape_input.hpp"
#include "landsite/io.hpp"

namespace landsite {
namespace {

using json::got;
using json::invalid;
using json::Json;

// Largest accepted magnitude of a coordinate. The contract asks only for finite numbers, but the
// kernels form products of up to four coordinates (cross products of edge vectors, squared
// lengths of squared-distance terms); below 1e75 those stay far from double overflow (1.8e308),
// so a map in any unit a user could mean (millimetres of a planet: 1e10) is far inside it.
constexpr double kMaxCoordinate = 1e75;

Expected<Vec2> read_pair(const Json& j, const std::string& item) {
  return json::read_pair(j, item, kMaxCoordinate);
}

// `[[x, y], ...]`: one ring of vertices.
Expected<std::vector<Vec2>> read_ring(const Json& j, const std::string& item) {
  if (!j.is_array()) return invalid(item, "must be a list of [x, y] vertices, " + got(j));
  if (j.size() > kMaxShapeVertices) {
    return invalid(
        item, fmt::format("has {} vertices; at most {} are accepted", j.size(), kMaxShapeVertices));
  }
  std::vector<Vec2> points;
  points.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Expected<Vec2> p = read_pair(j[i], json::element_path(item, i));
    if (!p) return Unexpected{p.error()};
    points.push_back(*p);
  }
  return points;
}

// What the text and the value paths check alike once the numbers are read.
Expected<void> check_region(const Box2& region) {
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis == 0 ? region.min.x : region.min.y;
    const double hi = axis == 0 ? region.max.x : region.max.y;
    if (!(lo < hi)) {
      return invalid("region", fmt::format("min must be smaller than max in both axes ({}: min {} "
                                           ">= max {})",
                                           axis == 0 ? 'x' : 'y', lo, hi));
    }
  }
  return {};
}

// Paper Eq. 1: Q must be positive definite on (x, y) for the offset to be a distance.
Expected<void> check_weights(Vec2 w) {
  if (!(w.x > 0.0)) return invalid("weights[0]", fmt::format("must be > 0, got {}", w.x));
  if (!(w.y > 0.0)) return invalid("weights[1]", fmt::format("must be > 0, got {}", w.y));
  return {};
}

// {"file": PATH, "layer": NAME}: every polygon of a GIS layer (FORMATS.md "GIS layers"), the
// path relative to the scenario's folder; each feature's errors name the entry and the feature.
Expected<void> read_layer_entry(const Json& j, const std::string& item, const LoadOptions& options,
                                ShapeList& list, std::vector<std::string>& warnings) {
  json::warn_unknown(j, {"file", "layer"}, item, warnings);
  Expected<std::string> file = json::read_string(j["file"], json::member_path(item, "file"));
  if (!file) return Unexpected{file.error()};
  std::string layer;
  if (const auto it = j.find("layer"); it != j.end()) {
    Expected<std::string> name = json::read_string(*it, json::member_path(item, "layer"));
    if (!name) return Unexpected{name.error()};
    layer = std::move(*name);
  }
  if (!options.read_layer) {
    return invalid(item,
                   "GIS layers are read by the GIS library (landsite/gis.hpp), which this "
                   "loader was not given");
  }
  const std::filesystem::path path = options.base_dir / std::filesystem::path(*file);
  Expected<std::vector<LayerShape>> shapes = options.read_layer(path, layer);
  if (!shapes) {
    return Unexpected{Error{shapes.error().code,
                            fmt::format("{} ({})", item, json::printable(path.string())),
                            shapes.error().message()}};
  }
  for (LayerShape& s : *shapes) {
    const std::string where = fmt::format("{} ({} {})", item, json::printable(*file), s.feature);
    if (auto added = add_shape(std::move(s.shape), where, false, options, list); !added) {
      return added;
    }
  }
  return {};
}

// A polygon: a bare vertex list, or {"outer": ring, "holes": [ring, ...]} (FORMATS.md
// "Scenario file", docs/shapes.md); appended to `list` as its convex pieces.
Expected<void> read_shape(const Json& j, const std::string& item, const LoadOptions& options,
                          ShapeList& list, std::vector<std::string>& warnings) {
  if (j.is_array()) {
    Expected<std::vector<Vec2>> outer = read_ring(j, item);
    if (!outer) return Unexpected{outer.error()};
    return add_shape(Shape{std::move(*outer), {}}, item, /*plain=*/true, options, list);
  }
  if (!j.is_object()) {
    return invalid(
        item, "must be a list of [x, y] vertices or {\"outer\": ..., \"holes\": ...}, " + got(j));
  }
  if (j.contains("file")) return read_layer_entry(j, item, options, list, warnings);
  json::warn_unknown(j, {"outer", "holes"}, item, warnings);
  const auto outer_it = j.find("outer");
  if (outer_it == j.end()) {
    return invalid(json::member_path(item, "outer"),
                   "missing (required: a list of [x, y] vertices)");
  }
  Shape shape;
  Expected<std::vector<Vec2>> outer = read_ring(*outer_it, json::member_path(item, "outer"));
  if (!outer) return Unexpected{outer.error()};
  shape.outer = std::move(*outer);
  if (const auto holes = j.find("holes"); holes != j.end()) {
    const std::string holes_item = json::member_path(item, "holes");
    if (!holes->is_array()) return invalid(holes_item, "must be a list of rings, " + got(*holes));
    for (std::size_t k = 0; k < holes->size(); ++k) {
      Expected<std::vector<Vec2>> hole = read_ring((*holes)[k], json::element_path(holes_item, k));
      if (!hole) return Unexpected{hole.error()};
      shape.holes.push_back(std::move(*hole));
    }
  }
  return add_shape(std::move(shape), item, /*plain=*/false, options, list);
}

Expected<ShapeList> read_shape_list(const Json& j, const std::string& item,
                                    const LoadOptions& options,
                                    std::vector<std::string>& warnings) {
  if (!j.is_array()) return invalid(item, "must be a list of polygons, " + got(j));
  ShapeList list;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (auto read = read_shape(j[i], json::element_path(item, i), options, list, warnings); !read) {
      return Unexpected{read.error()};
    }
  }
  return list;
}

Expected<LoadedScenario> from_dom(const Json& root, const LoadOptions& options) {
  if (!root.is_object()) {
    return invalid("",
                   "the top level must be a JSON object {\"region\": ..., \"lander\": ..., "
                   "\"hazards\": ...}, " +
                       got(root));
  }
  LoadedScenario out;
  Scenario& s = out.scenario;
  json::warn_unknown(root, {"name", "region", "lander", "hazards", "target", "weights"}, "",
                     out.warnings);

  if (const auto it = root.find("name"); it != root.end()) {
    if (!it->is_string()) return invalid("name", "must be a string, " + got(*it));
    s.name = it->get<std::string>();
  }

  const auto region = root.find("region");
  if (region == root.end()) {
    return invalid("region", "missing (required: {\"min\": [x, y], \"max\": [x, y]})");
  }
  if (!region->is_object()) {
    return invalid("region",
                   "must be an object {\"min\": [x, y], \"max\": [x, y]}, " + got(*region));
  }
  json::warn_unknown(*region, {"min", "max"}, "region", out.warnings);
  const auto read_bound = [&region](const char* key) -> Expected<Vec2> {
    const std::string item = std::string("region.") + key;
    const auto it = region->find(key);
    if (it == region->end()) return invalid(item, "missing (required: [x, y])");
    return read_pair(*it, item);
  };
  const Expected<Vec2> region_min = read_bound("min");
  if (!region_min) return Unexpected{region_min.error()};
  const Expected<Vec2> region_max = read_bound("max");
  if (!region_max) return Unexpected{region_max.error()};
  s.region.min = *region_min;
  s.region.max = *region_max;
  if (Expected<void> e = check_region(s.region); !e) return Unexpected{e.error()};

  const auto lander = root.find("lander");
  if (lander == root.end()) return invalid("lander", "missing (required: a list of polygons)");
  Expected<ShapeList> pieces = read_shape_list(*lander, "lander", options, out.warnings);
  if (!pieces) return Unexpected{pieces.error()};
  if (pieces->pieces.empty()) return invalid("lander", "is empty: needs at least one polygon");
  s.lander = std::move(pieces->pieces);
  s.lander_shapes = std::move(pieces->shapes);
  s.lander_shape_of = std::move(pieces->shape_of);

  const auto hazards = root.find("hazards");
  if (hazards == root.end()) {
    return invalid("hazards", "missing (required: a list of polygons, which may be empty)");
  }
  Expected<ShapeList> obstacles = read_shape_list(*hazards, "hazards", options, out.warnings);
  if (!obstacles) return Unexpected{obstacles.error()};
  s.hazards = std::move(obstacles->pieces);
  s.hazard_shapes = std::move(obstacles->shapes);
  s.hazard_shape_of = std::move(obstacles->shape_of);

  if (const auto it = root.find("target"); it != root.end()) {
    const Expected<Vec2> target = read_pair(*it, "target");
    if (!target) return Unexpected{target.error()};
    s.target = *target;
  }

  if (const auto it = root.find("weights"); it != root.end()) {
    const Expected<Vec2> w = read_pair(*it, "weights");
    if (!w) return Unexpected{w.error()};
    if (Expected<void> e = check_weights(*w); !e) return Unexpected{e.error()};
    s.weights = *w;
  }

  if (auto valid = validate(s); !valid) return Unexpected{valid.error()};
  return out;
}

// The value path: the checks read_pair and read_ring make on the text, on doubles.
Expected<void> check_pair(Vec2 p, const std::string& item) {
  if (Expected<double> x = json::check_number(p.x, item + "[0]", kMaxCoordinate); !x)
    return Unexpected{x.error()};
  if (Expected<double> y = json::check_number(p.y, item + "[1]", kMaxCoordinate); !y)
    return Unexpected{y.error()};
  return {};
}

Expected<void> check_ring(const std::vector<Vec2>& ring, const std::string& item) {
  if (ring.size() > kMaxShapeVertices) {
    return invalid(item, fmt::format("has {} vertices; at most {} are accepted", ring.size(),
                                     kMaxShapeVertices));
  }
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (Expected<void> e = check_pair(ring[i], json::element_path(item, i)); !e) return e;
  }
  return {};
}

// A list as the text writer writes it: a shape without holes as a vertex list, one with holes
// as {"outer": ..., "holes": ...}.
Expected<ShapeList> shape_list_of(std::vector<Shape> shapes, const std::string& item,
                                  const LoadOptions& options) {
  ShapeList list;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const std::string where = json::element_path(item, i);
    Shape& shape = shapes[i];
    const bool plain = shape.holes.empty();
    Expected<void> e = check_ring(shape.outer, plain ? where : json::member_path(where, "outer"));
    for (std::size_t k = 0; e.has_value() && k < shape.holes.size(); ++k) {
      e = check_ring(shape.holes[k], json::element_path(json::member_path(where, "holes"), k));
    }
    if (!e.has_value()) return Unexpected{e.error()};
    if (auto added = add_shape(std::move(shape), where, plain, options, list); !added) {
      return Unexpected{added.error()};
    }
  }
  return list;
}

}  // namespace

Expected<LoadedScenario> scenario_from_shapes(ScenarioShapes in, const LoadOptions& options) {
  LoadedScenario out;
  Scenario& s = out.scenario;
  s.name = std::move(in.name);
  if (Expected<void> e = check_pair(in.region.min, "region.min"); !e) return Unexpected{e.error()};
  if (Expected<void> e = check_pair(in.region.max, "region.max"); !e) return Unexpected{e.error()};
  s.region = in.region;
  if (Expected<void> e = check_region(s.region); !e) return Unexpected{e.error()};

  Expected<ShapeList> pieces = shape_list_of(std::move(in.lander), "lander", options);
  if (!pieces) return Unexpected{pieces.error()};
  if (pieces->pieces.empty()) return invalid("lander", "is empty: needs at least one polygon");
  s.lander = std::move(pieces->pieces);
  s.lander_shapes = std::move(pieces->shapes);
  s.lander_shape_of = std::move(pieces->shape_of);

  Expected<ShapeList> obstacles = shape_list_of(std::move(in.hazards), "hazards", options);
  if (!obstacles) return Unexpected{obstacles.error()};
  s.hazards = std::move(obstacles->pieces);
  s.hazard_shapes = std::move(obstacles->shapes);
  s.hazard_shape_of = std::move(obstacles->shape_of);

  if (in.target) {
    if (Expected<void> e = check_pair(*in.target, "target"); !e) return Unexpected{e.error()};
    s.target = *in.target;
  }
  if (in.weights) {
    if (Expected<void> e = check_pair(*in.weights, "weights"); !e) return Unexpected{e.error()};
    if (Expected<void> e = check_weights(*in.weights); !e) return Unexpected{e.error()};
    s.weights = *in.weights;
  }

  if (auto valid = validate(s); !valid) return Unexpected{valid.error()};
  return out;
}

Expected<LoadedScenario> parse_scenario(std::string_view text, const LoadOptions& options) {
  // The library never throws across its API: anything the allocator throws becomes an error.
  try {
    Expected<Json> root = json::parse(text);
    if (!root) return Unexpected{root.error()};
    return from_dom(*root, options);
  } catch (const std::exception& e) {
    return make_error(ErrorCode::kParse, "", std::string("cannot be parsed: ") + e.what());
  }
}

Expected<LoadedScenario> load_scenario(const std::filesystem::path& path,
                                       const LoadOptions& options) {
  Expected<std::string> text = read_file(path);
  if (!text) return Unexpected{text.error()};
  if (!options.base_dir.empty()) return parse_scenario(*text, options);
  LoadOptions with_base = options;
  with_base.base_dir = path.parent_path();
  return parse_scenario(*text, with_base);
}

Expected<std::vector<ConvexPolygon>> parse_lander(std::string_view text) {
  const json::Json j = json::Json::parse(text, nullptr, false);
  if (j.is_discarded()) return json::invalid("", "is not valid JSON");
  const json::Json* pieces = &j;
  if (j.is_object()) {
    if (!j.contains("lander")) return json::invalid("lander", "missing");
    pieces = &j["lander"];
  }
  if (!pieces->is_array() || pieces->empty()) {
    return json::invalid("lander", "is not a list of polygons");
  }
  std::vector<ConvexPolygon> out;
  for (std::size_t k = 0; k < pieces->size(); ++k) {
    const std::string item = fmt::format("lander[{}]", k);
    const json::Json& poly = (*pieces)[k];
    if (!poly.is_array()) return json::invalid(item, "is not a list of [x, y] vertices");
    std::vector<Vec2> pts;
    for (const auto& v : poly) {
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
        return json::invalid(item, "is not a list of [x, y] vertices");
      }
      pts.push_back({v[0].get<double>(), v[1].get<double>()});
    }
    auto p = ConvexPolygon::from_points(pts);
    if (!p) return json::invalid(item, p.error().detail);
    out.push_back(std::move(*p));
  }
  return out;
}

}  // namespace landsite
