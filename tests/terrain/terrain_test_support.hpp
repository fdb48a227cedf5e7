#pragma once
// Height grids and masks built in code for the terrain tests.

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>

#include "landsite/terrain.hpp"

namespace landsite::test {

/// A north-up grid of width x height cells of side `cell`, top-left corner at (x0, y0).
inline GridGeometry grid(int width, int height, double cell, double x0 = 0.0, double y0 = 0.0) {
  return GridGeometry{width, height, x0, y0 + height * cell, cell, -cell};
}

/// Heights z(x, y) sampled at the cell centres.
inline ElevationGrid sample(const GridGeometry& g, const std::function<double(Vec2)>& z) {
  ElevationGrid dem{g, std::vector<double>(g.cells())};
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) dem.heights[g.index(c, r)] = z(g.cell_centre(c, r));
  }
  return dem;
}

/// A mask whose cells are hazards with probability p.
inline HazardMask random_mask(const GridGeometry& g, double p, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution hit(p);
  HazardMask m{g, std::vector<std::uint8_t>(g.cells())};
  for (auto& v : m.hazard) v = hit(rng) ? 1 : 0;
  return m;
}

}  // namespace landsite::test
