// A terrain scenario as a scenario file (docs/FORMATS.md "Scenario file"): a hazard without
// holes is a vertex list, one with holes is {"outer": [...], "holes": [[...], ...]}.

#include <fmt/format.h>

#include "landsite/terrain.hpp"

namespace landsite {
namespace {

// Shortest round-trip form: loading the text gives back the same doubles.
void append_point(std::string& s, Vec2 p) { s += fmt::format("[{}, {}]", p.x, p.y); }

void append_ring(std::string& s, const std::vector<Vec2>& ring) {
  s += '[';
  for (std::size_t k = 0; k < ring.size(); ++k) {
    if (k) s += ", ";
    append_point(s, ring[k]);
  }
  s += ']';
}

std::string json_string(const std::string& text) {
  std::string s = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      s += '\\';
      s += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      s += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
    } else {
      s += c;
    }
  }
  return s + '"';
}

}  // namespace

std::string terrain_scenario_to_json(const TerrainScenario& sc) {
  std::string s = "{\n";
  if (!sc.name.empty()) s += "  \"name\": " + json_string(sc.name) + ",\n";
  s += "  \"region\": {\"min\": ";
  append_point(s, sc.region.min);
  s += ", \"max\": ";
  append_point(s, sc.region.max);
  s += "},\n  \"lander\": [\n";
  for (std::size_t k = 0; k < sc.lander.size(); ++k) {
    const auto v = sc.lander[k].vertices();
    s += "    ";
    append_ring(s, std::vector<Vec2>(v.begin(), v.end()));
    s += k + 1 < sc.lander.size() ? ",\n" : "\n";
  }
  s += "  ],\n  \"hazards\": [\n";
  for (std::size_t k = 0; k < sc.hazards.size(); ++k) {
    const HazardPolygon& h = sc.hazards[k];
    s += "    ";
    if (h.holes.empty()) {
      append_ring(s, h.outer);
    } else {
      s += "{\"outer\": ";
      append_ring(s, h.outer);
      s += ", \"holes\": [";
      for (std::size_t j = 0; j < h.holes.size(); ++j) {
        if (j) s += ", ";
        append_ring(s, h.holes[j]);
      }
      s += "]}";
    }
    s += k + 1 < sc.hazards.size() ? ",\n" : "\n";
  }
  s += "  ]";
  if (sc.target) {
    s += ",\n  \"target\": ";
    append_point(s, *sc.target);
  }
  return s + "\n}\n";
}

}  // namespace landsite
