#pragma once
// Synthetic small-body terrain (docs/terrain.md "Synthetic terrain"): a metric digital elevation
// model made of fractal roughness (diamond-square), simple craters with a depth-to-diameter
// ratio of 0.10 to 0.13 and boulders with a power-law size distribution, shaped as
// half-ellipsoids. Seedable and reproducible on every platform.

#include <cstdint>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/terrain.hpp"

namespace landsite {

/// What to generate. Lengths in metres.
struct DemSettings {
  int width = 256;
  int height = 256;
  double cell = 0.25;               ///< cell side
  std::uint64_t seed = 1;           ///< same seed, same settings: the same heights, bit for bit
  double roughness = 0.5;           ///< standard deviation of the fractal surface over the map
  double hurst = 0.8;               ///< Hurst exponent of the fractal surface, in (0, 1)
  double crater_density = 1.5;      ///< craters per (largest crater diameter)^2 of map area
  double boulder_alpha = 2.9;       ///< N(>D) ~ D^-alpha; Bennu 2.9, Ryugu 2.65, Itokawa 3.1
  double boulders_per_100m2 = 0.5;  ///< boulders longer than 1 m per 100 m^2 of map
};

struct Crater {
  Vec2 centre;
  double diameter;
  double depth;
};

struct Boulder {
  Vec2 centre;
  double length;  ///< the long axis
  double width;   ///< the short axis
  double height;  ///< about half the length
  double angle;   ///< of the long axis, radians
};

struct Dem {
  ElevationGrid grid;  ///< x0 = 0, top edge y0 = height * cell, north-up
  std::vector<Crater> craters;
  std::vector<Boulder> boulders;
};

/// Generates the terrain; kUsage errors name the setting ("size", "cell", "boulder_alpha", ...).
Expected<Dem> generate_dem(const DemSettings& settings);

}  // namespace landsite
