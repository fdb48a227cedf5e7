// GIS vector layers through GDAL/OGR (gis.hpp, FORMATS.md "GIS layers").

#include "landsite/gis.hpp"

#include <fmt/format.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <memory>
#include <mutex>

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

std::vector<Vec2> ring_of(OGRGeometryH ring) {
  const int n = OGR_G_GetPointCount(ring);
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) out.push_back({OGR_G_GetX(ring, i), OGR_G_GetY(ring, i)});
  return out;
}

Shape shape_of(OGRGeometryH polygon) {
  Shape s;
  const int rings = OGR_G_GetGeometryCount(polygon);
  for (int r = 0; r < rings; ++r) {
    std::vector<Vec2> ring = ring_of(OGR_G_GetGeometryRef(polygon, r));
    if (r == 0) {
      s.outer = std::move(ring);
    } else {
      s.holes.push_back(std::move(ring));
    }
  }
  return s;
}

// RFC 7946 makes lon/lat the default of a GeoJSON file without `crs`, and GDAL reports
// WGS 84 for it; a body-fixed hazard map is not lon/lat, so such a file is read in the
// scenario's units (FORMATS.md "GIS layers") and only a stated `crs` is judged.
bool geojson_states_crs(const std::filesystem::path& path) {
  Expected<std::string> text = read_file(path);
  if (!text) return true;  // cannot tell: judge GDAL's CRS
  Expected<json::Json> root = json::parse(*text);
  return !root || !root->is_object() || root->contains("crs");
}

Expected<void> check_crs(OGRLayerH layer, GDALDatasetH ds, const std::filesystem::path& path) {
  OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(layer);
  if (srs == nullptr || !OSRIsGeographic(srs)) return {};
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
      out.push_back({shape_of(g), id});
    } else if (type == wkbMultiPolygon) {
      const int parts = OGR_G_GetGeometryCount(g);
      for (int k = 0; k < parts; ++k) {
        out.push_back({shape_of(OGR_G_GetGeometryRef(g, k)), fmt::format("{} part {}", id, k)});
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
