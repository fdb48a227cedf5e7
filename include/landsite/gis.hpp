#pragma once
/// \file gis.hpp
/// Hazard maps from GIS vector files through GDAL/OGR (GeoJSON, Shapefile, GeoPackage and every
/// other vector format GDAL reads), in the target landsite_gis so that a program that reads
/// only JSON does not link GDAL (FORMATS.md "GIS layers").

#include <filesystem>
#include <string>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/io.hpp"

namespace landsite {

/// Every Polygon and MultiPolygon feature of a layer (`layer` empty: the first layer), one
/// LayerShape per polygon, coordinates as stored. Errors (kInvalid, item naming the feature
/// "feature 12"): another geometry type, an empty geometry, a file GDAL cannot open as vector
/// data, a missing layer, a layer whose stated CRS is geographic (degrees), with how to
/// reproject, a vertex that is not finite (NaN, infinite). A layer without a CRS (a GeoJSON
/// file without `crs` or with `"crs": null`, a GeoPackage's undefined SRS) is taken in the
/// scenario's units.
Expected<std::vector<LayerShape>> read_gis_layer(const std::filesystem::path& path,
                                                 const std::string& layer);

/// load_scenario with read_gis_layer as the reader of hazards entries {"file": ...}.
Expected<LoadedScenario> load_scenario_with_gis(const std::filesystem::path& path,
                                                LoadOptions options = {});

/// Appends the polygons of a GIS layer to the scenario's hazards as decomposed shapes
/// (`landsite solve --hazards FILE`). Errors name the feature; the caller names the file.
Expected<void> add_gis_hazards(Scenario& scenario, const std::filesystem::path& path,
                               const std::string& layer = {});

}  // namespace landsite
