// Scenario files out (FORMATS.md "Scenario file"): the one writer of scenario JSON, for the
// command line's convert, generate and terrain, the server and the Python module. One polygon
// per line, numbers in their shortest round-trip form, so that reading the text gives back the
// same doubles.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "landsite/io.hpp"

namespace landsite {
namespace {

std::vector<Shape> pieces_of(const std::vector<ConvexPolygon>& pieces) {
  std::vector<Shape> out;
  out.reserve(pieces.size());
  for (const ConvexPolygon& p : pieces)
    out.push_back(Shape{{p.vertices().begin(), p.vertices().end()}, {}});
  return out;
}

ScenarioShapes with_lists(const Scenario& s, std::vector<Shape> lander,
                          std::vector<Shape> hazards) {
  return ScenarioShapes{s.name,   s.region, std::move(lander), std::move(hazards),
                        s.target, s.weights};
}

void append_point(std::string& out, Vec2 p) { out += fmt::format("[{}, {}]", p.x, p.y); }

void append_ring(std::string& out, const std::vector<Vec2>& ring) {
  out += '[';
  for (std::size_t k = 0; k < ring.size(); ++k) {
    if (k) out += ", ";
    append_point(out, ring[k]);
  }
  out += ']';
}

void append_shape(std::string& out, const Shape& shape) {
  if (shape.holes.empty()) {
    append_ring(out, shape.outer);
    return;
  }
  out += "{\"outer\": ";
  append_ring(out, shape.outer);
  out += ", \"holes\": [";
  for (std::size_t j = 0; j < shape.holes.size(); ++j) {
    if (j) out += ", ";
    append_ring(out, shape.holes[j]);
  }
  out += "]}";
}

// `"key": [` then one shape per line, `]` on a line of its own (`[]` when empty).
void append_list(std::string& out, const char* key, const std::vector<Shape>& shapes) {
  out += fmt::format("  \"{}\": [", key);
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    out += k == 0 ? "\n    " : ",\n    ";
    append_shape(out, shapes[k]);
  }
  out += shapes.empty() ? "]" : "\n  ]";
}

}  // namespace

ScenarioShapes shapes_as_given(const Scenario& s) {
  return with_lists(s, s.lander_shapes.empty() ? pieces_of(s.lander) : s.lander_shapes,
                    s.hazard_shapes.empty() ? pieces_of(s.hazards) : s.hazard_shapes);
}

ScenarioShapes convex_pieces(const Scenario& s) {
  return with_lists(s, pieces_of(s.lander), pieces_of(s.hazards));
}

std::string scenario_to_json_text(const ScenarioShapes& s) {
  std::string out = "{\n";
  if (!s.name.empty()) {
    out += "  \"name\": " +
           nlohmann::json(s.name).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
           ",\n";
  }
  out += "  \"region\": {\"min\": ";
  append_point(out, s.region.min);
  out += ", \"max\": ";
  append_point(out, s.region.max);
  out += "},\n";
  append_list(out, "lander", s.lander);
  out += ",\n";
  append_list(out, "hazards", s.hazards);
  if (s.target) {
    out += ",\n  \"target\": ";
    append_point(out, *s.target);
  }
  if (s.weights) {
    out += ",\n  \"weights\": ";
    append_point(out, *s.weights);
  }
  return out + "\n}\n";
}

std::string scenario_to_json_text(const Scenario& scenario) {
  return scenario_to_json_text(shapes_as_given(scenario));
}

}  // namespace landsite
