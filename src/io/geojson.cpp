// GeoJSON out and in (FORMATS.md "GeoJSON"): a result as a FeatureCollection of the target, F
// and the placed footprints; a scenario as layers (region, hazards as drawn, lander at the
// origin, target), and such a file back into a scenario. Coordinates are the scenario's units.

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "io/shape_input.hpp"
#include "landsite/io.hpp"

namespace landsite {
namespace {

using Json = nlohmann::ordered_json;

Json position(Vec2 p) { return Json::array({p.x, p.y}); }

// A closed GeoJSON ring; RFC 7946 orders outer rings CCW and holes CW.
Json ring_json(std::vector<Vec2> ring, bool outer) {
  if ((signed_area2(ring) > 0.0) != outer) std::reverse(ring.begin(), ring.end());
  Json out = Json::array();
  for (Vec2 p : ring) out.push_back(position(p));
  if (!ring.empty()) out.push_back(position(ring.front()));
  return out;
}

Json polygon_geometry(const Shape& s) {
  Json rings = Json::array({ring_json(s.outer, true)});
  for (const std::vector<Vec2>& hole : s.holes) rings.push_back(ring_json(hole, false));
  return Json{{"type", "Polygon"}, {"coordinates", std::move(rings)}};
}

Json feature(Json geometry, Json properties) {
  return Json{{"type", "Feature"},
              {"properties", std::move(properties)},
              {"geometry", std::move(geometry)}};
}

Json point(Vec2 p) { return Json{{"type", "Point"}, {"coordinates", position(p)}}; }

Shape placed(const ConvexPolygon& piece, const Pose2& pose) {
  Shape s;
  for (Vec2 p : piece.vertices()) s.outer.push_back(pose.apply(p));
  return s;
}

std::vector<std::size_t> pieces_per_shape(const std::vector<std::size_t>& shape_of,
                                          std::size_t shapes) {
  std::vector<std::size_t> count(shapes, shape_of.empty() ? 1 : 0);
  for (std::size_t k : shape_of) ++count[k];
  return count;
}

std::string dump(const Json& j) {
  return j.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace

std::string result_to_geojson(const SolveResult& result, const Scenario& scenario) {
  Json features = Json::array();
  Json record = Json::parse(result_to_json(result, scenario), nullptr, false);
  if (record.is_discarded()) record = Json::object();
  features.push_back(feature(point(result.target), Json{{"layer", "target"}}));
  const auto add_pose = [&](const Pose2& pose, const std::string& rank, Json props) {
    props["layer"] = "F";
    props["rank"] = rank;
    features.push_back(feature(point(pose.t), props));
    for (std::size_t i = 0; i < scenario.lander.size(); ++i) {
      features.push_back(feature(polygon_geometry(placed(scenario.lander[i], pose)),
                                 Json{{"layer", "footprint"}, {"rank", rank}, {"piece", i}}));
    }
  };
  if (result.pose) add_pose(*result.pose, "best", record);
  for (std::size_t k = 0; k < result.alternatives.size(); ++k) {
    const Alternative& a = result.alternatives[k];
    add_pose(a.pose, fmt::format("alternative {}", k + 1),
             Json{{"offset", a.offset}, {"clearance", a.clearance}});
  }
  if (!result.pose) features[0]["properties"].update(record);
  return dump(Json{{"type", "FeatureCollection"}, {"features", std::move(features)}});
}

std::string scenario_to_geojson(const Scenario& s) {
  Json features = Json::array();
  const Box2& r = s.region;
  features.push_back(
      feature(polygon_geometry(Shape{{r.min, {r.max.x, r.min.y}, r.max, {r.min.x, r.max.y}}, {}}),
              Json{{"layer", "region"}, {"name", s.name}, {"weights", position(s.weights)}}));
  const ScenarioShapes given = shapes_as_given(s);
  const std::vector<Shape>& hazards = given.hazards;
  const std::vector<std::size_t> pieces = pieces_per_shape(s.hazard_shape_of, hazards.size());
  for (std::size_t k = 0; k < hazards.size(); ++k) {
    features.push_back(feature(polygon_geometry(hazards[k]),
                               Json{{"layer", "hazard"}, {"index", k}, {"pieces", pieces[k]}}));
  }
  const std::vector<Shape>& lander = given.lander;
  for (std::size_t k = 0; k < lander.size(); ++k) {
    features.push_back(
        feature(polygon_geometry(lander[k]), Json{{"layer", "lander"}, {"index", k}}));
  }
  if (s.target) features.push_back(feature(point(*s.target), Json{{"layer", "target"}}));
  return dump(Json{{"type", "FeatureCollection"}, {"features", std::move(features)}});
}

namespace {

using json::got;
using json::invalid;

// Coordinates are held to the scenario file's limit (scenario_json.cpp).
constexpr double kMaxCoordinate = 1e75;

Expected<std::vector<Vec2>> read_position_ring(const json::Json& j, const std::string& item) {
  if (!j.is_array()) return invalid(item, "must be a list of positions, " + got(j));
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json::Json& p = j[i];
    // A position may carry an altitude; the map is planar.
    if (p.is_array() && p.size() == 3) {
      const json::Json xy = json::Json::array({p[0], p[1]});
      Expected<Vec2> v = json::read_pair(xy, json::element_path(item, i), kMaxCoordinate);
      if (!v) return Unexpected{v.error()};
      out.push_back(*v);
      continue;
    }
    Expected<Vec2> v = json::read_pair(p, json::element_path(item, i), kMaxCoordinate);
    if (!v) return Unexpected{v.error()};
    out.push_back(*v);
  }
  return out;
}

Expected<Shape> read_polygon_coordinates(const json::Json& j, const std::string& item) {
  if (!j.is_array() || j.empty())
    return invalid(item, "must be a non-empty list of rings, " + got(j));
  Shape s;
  for (std::size_t r = 0; r < j.size(); ++r) {
    Expected<std::vector<Vec2>> ring = read_position_ring(j[r], json::element_path(item, r));
    if (!ring) return Unexpected{ring.error()};
    if (r == 0) {
      s.outer = std::move(*ring);
    } else {
      s.holes.push_back(std::move(*ring));
    }
  }
  return s;
}

// The shapes of a Polygon or MultiPolygon geometry.
Expected<std::vector<Shape>> read_polygons(const json::Json& g, const std::string& item) {
  if (!g.is_object()) return invalid(item, "must be a geometry object, " + got(g));
  const std::string type = g.value("type", "");
  const auto coords = g.find("coordinates");
  const std::string coords_item = json::member_path(item, "coordinates");
  if (coords == g.end()) return invalid(coords_item, "missing");
  std::vector<Shape> out;
  if (type == "Polygon") {
    Expected<Shape> s = read_polygon_coordinates(*coords, coords_item);
    if (!s) return Unexpected{s.error()};
    out.push_back(std::move(*s));
  } else if (type == "MultiPolygon") {
    if (!coords->is_array())
      return invalid(coords_item, "must be a list of polygons, " + got(*coords));
    for (std::size_t k = 0; k < coords->size(); ++k) {
      Expected<Shape> s =
          read_polygon_coordinates((*coords)[k], json::element_path(coords_item, k));
      if (!s) return Unexpected{s.error()};
      out.push_back(std::move(*s));
    }
  } else {
    return invalid(json::member_path(item, "type"),
                   fmt::format("is '{}'; only Polygon and MultiPolygon can be hazards, the region "
                               "or the lander",
                               json::printable(type)));
  }
  return out;
}

}  // namespace

Expected<LoadedScenario> parse_scenario_geojson(std::string_view text, const LoadOptions& options) {
  try {
    Expected<json::Json> root = json::parse(text, "a GeoJSON FeatureCollection");
    if (!root) return Unexpected{root.error()};
    if (!root->is_object() || root->value("type", "") != "FeatureCollection" ||
        !root->contains("features") || !(*root)["features"].is_array()) {
      return invalid("", "must be a GeoJSON FeatureCollection with a list of features");
    }
    LoadedScenario out;
    Scenario& s = out.scenario;
    ShapeList hazards;
    ShapeList lander;
    bool have_region = false;
    const json::Json& features = (*root)["features"];
    for (std::size_t i = 0; i < features.size(); ++i) {
      const std::string item = json::element_path("features", i);
      const json::Json& f = features[i];
      if (!f.is_object()) return invalid(item, "must be a Feature object, " + got(f));
      const json::Json props = f.contains("properties") && f["properties"].is_object()
                                   ? f["properties"]
                                   : json::Json::object();
      const std::string layer = props.contains("layer") && props["layer"].is_string()
                                    ? props["layer"].get<std::string>()
                                    : std::string("hazard");
      const std::string geometry_item = json::member_path(item, "geometry");
      const json::Json geometry = f.contains("geometry") ? f["geometry"] : json::Json();
      if (layer == "target") {
        const json::Json c =
            geometry.is_object() ? geometry.value("coordinates", json::Json()) : json::Json();
        Expected<Vec2> t =
            json::read_pair(c, json::member_path(geometry_item, "coordinates"), kMaxCoordinate);
        if (!t) return Unexpected{t.error()};
        s.target = *t;
        continue;
      }
      if (layer != "region" && layer != "hazard" && layer != "lander") {
        out.warnings.push_back(fmt::format("{}: layer '{}' is not part of a scenario, ignored",
                                           item, json::printable(layer)));
        continue;
      }
      Expected<std::vector<Shape>> shapes = read_polygons(geometry, geometry_item);
      if (!shapes) return Unexpected{shapes.error()};
      if (layer == "region") {
        Box2 box;
        for (const Shape& sh : *shapes)
          for (Vec2 p : sh.outer) box.expand(p);
        s.region = box;
        have_region = true;
        if (props.contains("name") && props["name"].is_string()) s.name = props["name"];
        if (props.contains("weights")) {
          Expected<Vec2> w = json::read_pair(
              props["weights"], json::member_path(item, "properties.weights"), kMaxCoordinate);
          if (!w) return Unexpected{w.error()};
          s.weights = *w;
        }
        continue;
      }
      ShapeList& list = layer == "lander" ? lander : hazards;
      for (std::size_t k = 0; k < shapes->size(); ++k) {
        const std::string where =
            shapes->size() == 1 ? geometry_item : fmt::format("{}[{}]", geometry_item, k);
        if (auto added = add_shape(std::move((*shapes)[k]), where, false, options, list); !added) {
          return Unexpected{added.error()};
        }
      }
    }
    if (!have_region)
      return invalid("", "has no feature with \"layer\": \"region\" (the region F must stay in)");
    if (lander.pieces.empty())
      return invalid("", "has no feature with \"layer\": \"lander\" (the footprint)");
    s.hazards = std::move(hazards.pieces);
    s.hazard_shapes = std::move(hazards.shapes);
    s.hazard_shape_of = std::move(hazards.shape_of);
    s.lander = std::move(lander.pieces);
    s.lander_shapes = std::move(lander.shapes);
    s.lander_shape_of = std::move(lander.shape_of);
    if (auto valid = validate(s); !valid) return Unexpected{valid.error()};
    return out;
  } catch (const std::exception& e) {
    return make_error(ErrorCode::kParse, "", std::string("cannot be read: ") + e.what());
  }
}

}  // namespace landsite
