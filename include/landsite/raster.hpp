#pragma once
/// \file raster.hpp
/// Raster files through GDAL (any format it reads: GeoTIFF, PDS, PDS4, ISIS3, ENVI, ASCII
/// grid), and the whole terrain chain of `landsite terrain` (docs/terrain.md): raster in,
/// hazard decision, polygons, scenario.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/io.hpp"
#include "landsite/terrain.hpp"

namespace landsite {

/// Largest raster read, in cells: 2^27 (11585 x 11585), 1 GB of heights as doubles.
inline constexpr long long kMaxRasterCells = 1LL << 27;

/// A check of a raster's grid (size, cell size, extent), made from its header before any cell
/// is read: its error is read_raster's.
using RasterGridCheck = std::function<Expected<void>(const GridGeometry&)>;

/// Reads band 1 of a raster as heights (or hazard values) in map units. Nodata and non-finite
/// values become NaN. Refused (item names what is wrong): a file GDAL cannot read, fewer than
/// 2 x 2 cells, more than kMaxRasterCells cells, no geotransform, a rotated or mirrored
/// geotransform, a geographic CRS (degrees), a grid `accept` refuses (from the header alone).
Expected<ElevationGrid> read_raster(const std::filesystem::path& path,
                                    const RasterGridCheck& accept = {});

/// Every file GDAL reads for the raster at `path`: the file itself first, then the sidecars its
/// driver opens (a GeoTIFF's .aux.xml or world file, an ASCII grid's .prj, an ENVI header).
/// Empty when GDAL cannot open it as a raster. For fingerprints of inputs (a campaign plan's).
std::vector<std::filesystem::path> raster_files(const std::filesystem::path& path);

/// Writes heights as a Float32 GeoTIFF (NaN as nodata) with a local metric CRS, atomically
/// (a temporary file in the same folder, then rename).
Expected<void> write_dem_geotiff(const std::filesystem::path& path, const ElevationGrid& dem);

/// Writes a hazard decision as a Byte GeoTIFF on the same grid (1 hazard, 0 safe), atomically.
Expected<void> write_mask_geotiff(const std::filesystem::path& path, const HazardMask& mask);

/// What `landsite terrain` and the Python `terrain` are asked for.
struct TerrainJob {
  std::filesystem::path input;
  bool mask = false;                  ///< the input is a ready hazard raster
  std::optional<double> threshold;    ///< with mask: values above it are hazards
  DetectionSettings detection;        ///< window <= 0: the lander's enclosing diameter
  std::vector<ConvexPolygon> lander;  ///< required
  std::optional<Vec2> target;         ///< default: the region's centre
  double margin = 0.0;                ///< grow hazards by this much, >= 0
  double simplify = 0.05;             ///< added-area ratio of the outward simplification
  std::string name;                   ///< default: from the input file's name
};

/// Time per stage in seconds.
struct TerrainTimes {
  double read = 0.0, detect = 0.0, vectorise = 0.0, simplify = 0.0, decompose = 0.0;
};

/// The report of docs/terrain.md "Report".
struct TerrainReport {
  GridGeometry grid;
  double window = 0.0;            ///< used, map units (0 with mask)
  std::size_t hazard_cells = 0;   ///< after the margin
  DetectionCounts counts;         ///< why cells were flagged (detector only)
  double hazard_cell_area = 0.0;  ///< hazard_cells * cell area
  double polygon_area = 0.0;      ///< the written polygons' area
  double added_pct = 0.0;         ///< 100 (polygon_area / hazard_cell_area - 1)
  std::size_t polygons = 0, holes = 0, vertices = 0;
  std::size_t pieces = 0;  ///< convex pieces the solvers see (docs/shapes.md "Decomposition")
  TerrainTimes times;
};

struct TerrainOutput {
  ScenarioShapes scenario;  ///< the scenario file (landsite/io.hpp writes and reads it)
  HazardMask decision;      ///< the per-cell decision (before the margin)
  ElevationGrid input;      ///< the raster as read
  TerrainReport report;
};

/// A stage name ("read", "detect", "vectorise", "simplify", "decompose") and its fraction done.
using StageProgress = std::function<void(std::string_view, double)>;

/// Runs the chain; nothing is written. Errors: kIo/kParse/kInvalid about the input file
/// (item empty or naming what is wrong), kUsage naming the option ("max_slope", "window", ...).
Expected<TerrainOutput> run_terrain(const TerrainJob& job, const StageProgress& progress = {});

/// A preview picture (SVG with the hillshade and hazard cells as an embedded PNG, hazard
/// polygons as paths).
Expected<std::string> terrain_preview_svg(const TerrainOutput& output);

}  // namespace landsite
