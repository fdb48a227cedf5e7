#pragma once
/// \file terrain.hpp
/// From terrain to hazards (docs/terrain.md): rasters on a north-up metric grid, the slope and
/// roughness hazard detector (a least-squares plane per window, summed-area tables), and the
/// conservative vectorisation of hazard cells into polygons with holes. Pure code: reading and
/// writing raster files lives in landsite/raster.hpp.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"

namespace landsite {

/// Where the cells of a raster lie in map units (pixel-is-area). Cell (col, row) covers
/// x in [x0 + col dx, x0 + (col + 1) dx] and y between y0 + row dy and y0 + (row + 1) dy; dy is
/// negative on the usual north-up raster (row 0 at the top), as in GDAL's geotransform.
/// Invariants: width, height >= 1; dx > 0; dy != 0; all finite.
struct GridGeometry {
  int width = 0;
  int height = 0;
  double x0 = 0.0;
  double y0 = 0.0;
  double dx = 1.0;
  double dy = -1.0;

  [[nodiscard]] std::size_t cells() const noexcept {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  [[nodiscard]] std::size_t index(int col, int row) const noexcept {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(col);
  }
  /// |dx| * |dy|: the area of one cell.
  [[nodiscard]] double cell_area() const noexcept { return dx * std::abs(dy); }
  /// The closed square of cell (col, row).
  [[nodiscard]] Box2 cell_box(int col, int row) const noexcept;
  /// The whole raster's extent.
  [[nodiscard]] Box2 extent() const noexcept;
  /// The centre of cell (col, row).
  [[nodiscard]] Vec2 cell_centre(int col, int row) const noexcept;
};

/// Heights in map units, row-major (row 0 first); NaN marks nodata (unknown terrain).
struct ElevationGrid {
  GridGeometry geometry;
  std::vector<double> heights;
};

/// One decision per cell, row-major: 1 hazard, 0 safe.
struct HazardMask {
  GridGeometry geometry;
  std::vector<std::uint8_t> hazard;

  [[nodiscard]] std::size_t count() const noexcept;
};

/// Called with the fraction done (0 to 1) of the current stage; may be empty.
using Progress = std::function<void(double)>;

/// The slope and roughness detector of docs/terrain.md ("Hazard detection").
struct DetectionSettings {
  double max_slope_deg = 10.0;  ///< a plane steeper than this is a hazard; in (0, 90)
  double max_roughness = 0.2;   ///< a height farther than this from the plane is a hazard; > 0
  double window = 0.0;          ///< side of the square window of the plane fit, map units
};

/// Why cells were flagged (a cell counts once, under the first reason that applies).
struct DetectionCounts {
  std::size_t nodata = 0;     ///< the cell's own height is unknown
  std::size_t no_plane = 0;   ///< too few known heights in the window to fit a plane
  std::size_t slope = 0;      ///< the plane is steeper than max_slope_deg
  std::size_t roughness = 0;  ///< the height departs from the plane by more than max_roughness
};

struct Detection {
  HazardMask mask;
  DetectionCounts counts;
};

/// Checks the settings against the grid: thresholds positive and finite, slope below 90
/// degrees, the window at least two cells (a plane needs three cells across) and no larger than
/// the map. kUsage errors name the setting ("max_slope", "max_roughness", "window").
Expected<void> check_detection(const GridGeometry& grid, const DetectionSettings& settings);

/// Flags every cell whose window's least-squares plane is too steep or whose height departs
/// from that plane too far, and every nodata cell. O(1) per cell whatever the window
/// (summed-area tables of the plane fit's moments), memory O(width * window rows).
Expected<Detection> detect_hazards(const ElevationGrid& dem, const DetectionSettings& settings,
                                   const Progress& progress = {});

/// A ready hazard raster: without a threshold nonzero cells are hazards; with one, cells whose
/// value exceeds it. Nodata (NaN) cells are hazards either way.
HazardMask mask_from_values(const ElevationGrid& values, std::optional<double> threshold);

/// Grows the hazards by `margin` (map units): a cell becomes a hazard when its square comes
/// closer than `margin` to a hazard cell's square, so the union of the grown cells' squares
/// contains every point within `margin` of a hazard square. margin >= 0.
HazardMask grow_hazards(const HazardMask& mask, double margin);

/// A hazard polygon: the outer ring counter-clockwise, holes (safe land inside) clockwise; no
/// repeated closing vertex.
struct HazardPolygon {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;

  /// Outer area minus the holes' areas.
  [[nodiscard]] double area() const noexcept;
};

/// The exact union of the hazard cells' squares as polygons with holes, one per 4-connected
/// group of hazard cells (cells that touch only at a corner are separate polygons), vertices
/// only where the boundary turns. No area is added or lost.
std::vector<HazardPolygon> trace_hazard_cells(const HazardMask& mask,
                                              const Progress& progress = {});

/// Simplifies the polygons outward only (GEOS's polygon hull, docs/terrain.md
/// "Vectorisation"): every result contains its input, holes only shrink and stay open, vertices
/// are a subset of the input's. Each polygon is simplified on its own, so results of
/// neighbouring polygons may overlap (harmless: hazards may overlap). `area_ratio` is the target
/// added area as a fraction of the input area per polygon (0 keeps the input as it is); >= 0.
Expected<std::vector<HazardPolygon>> simplify_outward(const std::vector<HazardPolygon>& polygons,
                                                      double area_ratio);

/// The sum of the polygons' areas.
double total_area(const std::vector<HazardPolygon>& polygons) noexcept;

}  // namespace landsite
