// Grid geometry, hazard masks from ready rasters, and growing hazards by a margin
// (docs/terrain.md "Margin").

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "landsite/terrain.hpp"

namespace landsite {

Box2 GridGeometry::cell_box(int col, int row) const noexcept {
  Box2 b;
  b.expand({x0 + col * dx, y0 + row * dy});
  b.expand({x0 + (col + 1) * dx, y0 + (row + 1) * dy});
  return b;
}

Box2 GridGeometry::extent() const noexcept {
  Box2 b;
  b.expand({x0, y0});
  b.expand({x0 + width * dx, y0 + height * dy});
  return b;
}

Vec2 GridGeometry::cell_centre(int col, int row) const noexcept {
  return {x0 + (col + 0.5) * dx, y0 + (row + 0.5) * dy};
}

std::size_t HazardMask::count() const noexcept {
  return static_cast<std::size_t>(std::count(hazard.begin(), hazard.end(), std::uint8_t{1}));
}

HazardMask mask_from_values(const ElevationGrid& values, std::optional<double> threshold) {
  HazardMask mask{values.geometry, std::vector<std::uint8_t>(values.heights.size(), 0)};
  for (std::size_t k = 0; k < values.heights.size(); ++k) {
    const double v = values.heights[k];
    const bool flagged = std::isnan(v) || (threshold ? v > *threshold : v != 0.0);
    mask.hazard[k] = flagged ? 1 : 0;
  }
  return mask;
}

namespace {

// A hazard cell with a safe 4-neighbour: the nearest hazard point to any safe point lies on
// the boundary of the hazard union, which only such cells carry, so only they need stamping.
bool on_boundary(const HazardMask& m, int col, int row) {
  const GridGeometry& g = m.geometry;
  const auto safe = [&](int c, int r) {
    return c >= 0 && r >= 0 && c < g.width && r < g.height && m.hazard[g.index(c, r)] == 0;
  };
  return safe(col - 1, row) || safe(col + 1, row) || safe(col, row - 1) || safe(col, row + 1);
}

}  // namespace

HazardMask grow_hazards(const HazardMask& mask, double margin) {
  if (!(margin > 0.0)) return mask;
  const GridGeometry& g = mask.geometry;
  const double sx = g.dx;
  const double sy = std::abs(g.dy);
  // Cells k columns apart have squares sx * (k - 1) apart: within reach while that is below
  // the margin. half_span[k] is the widest column offset reached at row offset k.
  const int reach_rows = static_cast<int>(std::ceil(margin / sy));
  const int reach_cols = static_cast<int>(std::ceil(margin / sx));
  std::vector<int> half_span(static_cast<std::size_t>(reach_rows) + 1, -1);
  for (int k = 0; k <= reach_rows; ++k) {
    const double gy = std::max(0, k - 1) * sy;
    for (int c = reach_cols; c >= 0; --c) {
      const double gx = std::max(0, c - 1) * sx;
      if (std::hypot(gx, gy) < margin) {
        half_span[static_cast<std::size_t>(k)] = c;
        break;
      }
    }
  }
  HazardMask out = mask;
  for (int row = 0; row < g.height; ++row) {
    for (int col = 0; col < g.width; ++col) {
      if (mask.hazard[g.index(col, row)] == 0 || !on_boundary(mask, col, row)) continue;
      for (int k = -reach_rows; k <= reach_rows; ++k) {
        const int r = row + k;
        const int span = half_span[static_cast<std::size_t>(std::abs(k))];
        if (r < 0 || r >= g.height || span < 0) continue;
        const int c0 = std::max(0, col - span);
        const int c1 = std::min(g.width - 1, col + span);
        std::memset(&out.hazard[g.index(c0, r)], 1, static_cast<std::size_t>(c1 - c0 + 1));
      }
    }
  }
  return out;
}

}  // namespace landsite
