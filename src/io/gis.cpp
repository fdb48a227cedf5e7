// GIS vector layers through GDAL/OGR (gis.hpp, FORMATS.md "GIS layers").

#include "landsite/gis.hpp"

#include <fmt/format.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>

#include "io/json_reader.hpp"
#include "io/shape_input.hpp"

namespace landsite {
namespace {

Unexpected invalid(std::string item, std::string detail) {
  return make_error(ErrorCode::kInvalid, std::move(item), std::move(detail));
}

struct DatasetCloser {
  void operator()(void* ds) const { GDALClose(ds); }
};
struct FeatureDestroyer {
  void operator()(void* f) const { OGR_F_Destroy(static_cast<OGRFeatureH>(f)); }
};

// A vertex GDAL read but that is no point: GDAL's GeoJSON reader takes NaN and Infinity.
Expected<std::vector<Vec2>> ring_of(OGRGeometryH ring, const std::string& item, int r) {
  const int n = OGR_G_GetPointCount(ring);
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) {
    const Vec2 p{OGR_G_GetX(ring, i), OGR_G_GetY(ring, i)};
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      return invalid(item, fmt::format("ring {} vertex {} is ({}, {}): a coordinate that is NaN or "
                                       "infinite is not a point (not finite)",
                                       r, i, p.x, p.y));
    }
    out.push_back(p);
  }
  return out;
}

Expected<Shape> shape_of(OGRGeometryH polygon, const std::string& item) {
  Shape s;
  const int rings = OGR_G_GetGeometryCount(polygon);
  for (int r = 0; r < rings; ++r) {
    Expected<std::vector<Vec2>> ring = ring_of(OGR_G_GetGeometryRef(polygon, r), item, r);
    if (!ring) return Unexpected{ring.error()};
    if (r == 0) {
      s.outer = std::move(*ring);
    } else {
      s.holes.push_back(std::move(*ring));
    }
  }
  return s;
}

// GeoJSON text is scanned, not parsed, for a top-level "crs": GDAL reads files that a strict
// JSON reader refuses (NaN or Infinity anywhere, even in a property), and such a file must be
// judged by what it states like any other (FORMATS.md "GIS layers").
constexpr std::size_t kNone = std::string_view::npos;

std::size_t skip_space(std::string_view t, std::size_t i) {
  while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) ++i;
  return i;
}

// One past the closing quote of the string that opens at t[i], kNone if it never closes.
std::size_t skip_string(std::string_view t, std::size_t i) {
  for (++i; i < t.size(); ++i) {
    if (t[i] == '\\') {
      ++i;
    } else if (t[i] == '"') {
      return i + 1;
    }
  }
  return kNone;
}

// One past the value that starts at t[i]: a string, an object or a list (brackets counted
// outside strings), or a bare token (number, NaN, null, ...) up to the next delimiter.
std::size_t skip_value(std::string_view t, std::size_t i) {
  int depth = 0;
  while (i < t.size()) {
    const char c = t[i];
    if (c == '"') {
      i = skip_string(t, i);
      if (i == kNone || depth == 0) return i;
      continue;
    }
    if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      if (depth == 0) return i;
      if (--depth == 0) return i + 1;
    } else if (c == ',' && depth == 0) {
      return i;
    }
    ++i;
  }
  return depth == 0 ? i : kNone;
}

bool is_null_token(std::string_view t, std::size_t i) {
  if (t.substr(i, 4) != "null") return false;
  const std::size_t end = skip_space(t, i + 4);
  return end < t.size() && (t[end] == ',' || t[end] == '}');
}

// Whether the top-level object has a "crs" member other than null; std::nullopt when the text
// is no object this scan can follow.
std::optional<bool> states_crs(std::string_view t) {
  if (t.substr(0, 3) == "\xEF\xBB\xBF") t.remove_prefix(3);  // a UTF-8 byte order mark
  std::size_t i = skip_space(t, 0);
  if (i >= t.size() || t[i] != '{') return std::nullopt;
  bool stated = false;
  for (i = skip_space(t, i + 1); i < t.size() && t[i] != '}'; i = skip_space(t, i + 1)) {
    const std::size_t key_end = t[i] == '"' ? skip_string(t, i) : kNone;
    if (key_end == kNone) return std::nullopt;
    const std::string_view key = t.substr(i + 1, key_end - i - 2);
    i = skip_space(t, key_end);
    if (i >= t.size() || t[i] != ':') return std::nullopt;
    i = skip_space(t, i + 1);
    if (key == "crs" && !is_null_token(t, i)) stated = true;
    i = skip_space(t, skip_value(t, i));
    if (i >= t.size()) return std::nullopt;
    if (t[i] == '}') break;
    if (t[i] != ',') return std::nullopt;
  }
  return stated;
}

// RFC 7946 makes lon/lat the default of a GeoJSON file without `crs` (or with `"crs": null`),
// and GDAL reports WGS 84 for it; a body-fixed hazard map is not lon/lat, so such a file is
// read in the scenario's units (FORMATS.md "GIS layers") and only a stated `crs` is judged.
bool geojson_states_crs(const std::filesystem::path& path) {
  Expected<std::string> text = read_file(path);
  if (!text) return true;  // cannot tell: judge GDAL's CRS
  return states_crs(*text).value_or(true);
}

// GDAL's GeoPackage driver stores a layer written without a CRS under srs_id 0 ("Undefined
// geographic SRS", a row GeoPackage 1.2 requires) or -1 ("Undefined Cartesian SRS"), and reads
// it back as such a CRS without an authority: the layer has no CRS, like a Shapefile without
// its .prj, and is read in the scenario's units.
bool is_undefined_srs(OGRSpatialReferenceH srs) {
  const char* name = OSRGetName(srs);
  if (name == nullptr || OSRGetAuthorityName(srs, nullptr) != nullptr) return false;
  const std::string_view n(name);
  return n == "Undefined geographic SRS" || n == "Undefined Cartesian SRS";
}

Expected<void> check_crs(OGRLayerH layer, GDALDatasetH ds, const std::filesystem::path& path) {
  OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(layer);
  if (srs == nullptr || !OSRIsGeographic(srs) || is_undefined_srs(srs)) return {};
  const std::string driver = GDALGetDriverShortName(GDALGetDatasetDriver(ds));
  if (driver == "GeoJSON" && !geojson_states_crs(path)) return {};
  const char* name = OSRGetName(srs);
  return make_error(
      ErrorCode::kInvalid, "",
      fmt::format("the layer's CRS ({}) is geographic (degrees); hazard maps must be in "
                  "a projected or body-fixed metric CRS. Reproject it, e.g. ogr2ogr "
                  "-t_srs EPSG:32633 out.gpkg {} (pick the CRS of your map)",
                  name != nullptr ? name : "unnamed", path.filename().string()));
}

}  // namespace

Expected<std::vector<LayerShape>> read_gis_layer(const std::filesystem::path& path,
                                                 const std::string& layer_name) {
  static std::once_flag registered;
  std::call_once(registered, [] {
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);  // errors come back as values, never on stderr
  });
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return make_error(ErrorCode::kIo, "", fmt::format("'{}': no such file", path.string()));
  }
  const std::unique_ptr<void, DatasetCloser> ds(
      GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  if (!ds) {
    return invalid("", fmt::format("'{}' is not a GIS vector file that GDAL can read (GeoJSON, "
                                   "Shapefile, GeoPackage, ...)",
                                   path.filename().string()));
  }
  OGRLayerH layer = layer_name.empty() ? GDALDatasetGetLayer(ds.get(), 0)
                                       : GDALDatasetGetLayerByName(ds.get(), layer_name.c_str());
  if (layer == nullptr) {
    return invalid("", layer_name.empty() ? std::string("has no layer")
                                          : fmt::format("has no layer '{}'", layer_name));
  }
  if (Expected<void> crs = check_crs(layer, ds.get(), path); !crs) {
    return Unexpected{crs.error()};
  }
  std::vector<LayerShape> out;
  OGR_L_ResetReading(layer);
  for (;;) {
    const std::unique_ptr<void, FeatureDestroyer> feature(OGR_L_GetNextFeature(layer));
    if (!feature) break;
    OGRFeatureH f = feature.get();
    const std::string id = fmt::format("feature {}", OGR_F_GetFID(f));
    OGRGeometryH g = OGR_F_GetGeometryRef(f);
    if (g == nullptr || OGR_G_IsEmpty(g)) return invalid(id, "has an empty geometry");
    const OGRwkbGeometryType type = wkbFlatten(OGR_G_GetGeometryType(g));
    if (type == wkbPolygon) {
      Expected<Shape> s = shape_of(g, id);
      if (!s) return Unexpected{s.error()};
      out.push_back({std::move(*s), id});
    } else if (type == wkbMultiPolygon) {
      const int parts = OGR_G_GetGeometryCount(g);
      for (int k = 0; k < parts; ++k) {
        const std::string part = fmt::format("{} part {}", id, k);
        Expected<Shape> s = shape_of(OGR_G_GetGeometryRef(g, k), part);
        if (!s) return Unexpected{s.error()};
        out.push_back({std::move(*s), part});
      }
    } else {
      return invalid(id, fmt::format("is a {}; only Polygon and MultiPolygon features are hazards",
                                     OGRGeometryTypeToName(type)));
    }
  }
  return out;
}

Expected<LoadedScenario> load_scenario_with_gis(const std::filesystem::path& path,
                                                LoadOptions options) {
  options.read_layer = read_gis_layer;
  return load_scenario(path, options);
}

Expected<void> add_gis_hazards(Scenario& scenario, const std::filesystem::path& path,
                               const std::string& layer) {
  Expected<std::vector<LayerShape>> shapes = read_gis_layer(path, layer);
  if (!shapes) return Unexpected{shapes.error()};
  ShapeList list;
  list.pieces = std::move(scenario.hazards);
  list.shapes = std::move(scenario.hazard_shapes);
  list.shape_of = std::move(scenario.hazard_shape_of);
  // A scenario built in code without kept shapes: every piece becomes its own shape first.
  if (list.shapes.empty()) {
    for (std::size_t i = 0; i < list.pieces.size(); ++i) {
      const std::span<const Vec2> v = list.pieces[i].vertices();
      list.shapes.push_back(Shape{{v.begin(), v.end()}, {}});
      list.shape_of.push_back(i);
    }
  }
  Expected<void> added;
  for (LayerShape& s : *shapes) {
    added = add_shape(std::move(s.shape), s.feature, false, LoadOptions{}, list);
    if (!added) break;
  }
  scenario.hazards = std::move(list.pieces);
  scenario.hazard_shapes = std::move(list.shapes);
  scenario.hazard_shape_of = std::move(list.shape_of);
  return added;
}

}  // namespace landsite
