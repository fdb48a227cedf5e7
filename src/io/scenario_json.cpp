// Scenario files (FORMATS.md, "Scenario file"): the schema. The JSON reader (json_reader.hpp)
// turns the text into a DOM whose errors name where they happened; here every key is checked
// for presence and type, every polygon goes through ConvexPolygon::from_points, and the whole
// scenario through validate().

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include "io/json_reader.hpp"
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

// Largest accepted vertex count of one polygon. Deliberate limit beyond FORMATS.md:
// ConvexPolygon::from_points checks repeated vertices and self-intersections over all pairs,
// O(n^2) (10^4 vertices take ~0.5 s on the reference machine, 10^6 would take hours), and a
// convex hazard or lander piece with more than 10^4 vertices is not a real input.
constexpr std::size_t kMaxVertices = 10000;

Expected<Vec2> read_pair(const Json& j, const std::string& item) {
  return json::read_pair(j, item, kMaxCoordinate);
}

Expected<ConvexPolygon> read_polygon(const Json& j, const std::string& item,
                                     const LoadOptions& options) {
  if (!j.is_array()) return invalid(item, "must be a list of [x, y] vertices, " + got(j));
  if (j.size() > kMaxVertices) {
    return invalid(item,
                   fmt::format("has {} vertices; at most {} are accepted", j.size(), kMaxVertices));
  }
  std::vector<Vec2> points;
  points.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Expected<Vec2> p = read_pair(j[i], fmt::format("{}[{}]", item, i));
    if (!p) return Unexpected{p.error()};
    points.push_back(*p);
  }
  Expected<ConvexPolygon> poly = ConvexPolygon::from_points(points);
  if (!poly) {
    std::string detail = poly.error().detail;
    if (options.decompose_nonconvex && detail.rfind("is not convex", 0) == 0) {
      detail += "; decomposition of non-convex polygons is not available in this version";
    }
    return invalid(item, std::move(detail));
  }
  return poly;
}

Expected<std::vector<ConvexPolygon>> read_polygon_list(const Json& j, const std::string& item,
                                                       const LoadOptions& options) {
  if (!j.is_array()) return invalid(item, "must be a list of polygons, " + got(j));
  std::vector<ConvexPolygon> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    Expected<ConvexPolygon> poly = read_polygon(j[i], fmt::format("{}[{}]", item, i), options);
    if (!poly) return Unexpected{poly.error()};
    out.push_back(std::move(*poly));
  }
  return out;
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
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis == 0 ? s.region.min.x : s.region.min.y;
    const double hi = axis == 0 ? s.region.max.x : s.region.max.y;
    if (!(lo < hi)) {
      return invalid("region", fmt::format("min must be smaller than max in both axes ({}: min {} "
                                           ">= max {})",
                                           axis == 0 ? 'x' : 'y', lo, hi));
    }
  }

  const auto lander = root.find("lander");
  if (lander == root.end()) return invalid("lander", "missing (required: a list of polygons)");
  Expected<std::vector<ConvexPolygon>> pieces = read_polygon_list(*lander, "lander", options);
  if (!pieces) return Unexpected{pieces.error()};
  if (pieces->empty()) return invalid("lander", "is empty: needs at least one polygon");
  s.lander = std::move(*pieces);

  const auto hazards = root.find("hazards");
  if (hazards == root.end()) {
    return invalid("hazards", "missing (required: a list of polygons, which may be empty)");
  }
  Expected<std::vector<ConvexPolygon>> obstacles = read_polygon_list(*hazards, "hazards", options);
  if (!obstacles) return Unexpected{obstacles.error()};
  s.hazards = std::move(*obstacles);

  if (const auto it = root.find("target"); it != root.end()) {
    const Expected<Vec2> target = read_pair(*it, "target");
    if (!target) return Unexpected{target.error()};
    s.target = *target;
  }

  if (const auto it = root.find("weights"); it != root.end()) {
    const Expected<Vec2> w = read_pair(*it, "weights");
    if (!w) return Unexpected{w.error()};
    // Paper Eq. 1: Q must be positive definite on (x, y) for the offset to be a distance.
    if (!(w->x > 0.0)) return invalid("weights[0]", fmt::format("must be > 0, got {}", w->x));
    if (!(w->y > 0.0)) return invalid("weights[1]", fmt::format("must be > 0, got {}", w->y));
    s.weights = *w;
  }

  if (std::optional<Error> e = validate(s)) return Unexpected{std::move(*e)};
  return out;
}

}  // namespace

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
  return parse_scenario(*text, options);
}

}  // namespace landsite
