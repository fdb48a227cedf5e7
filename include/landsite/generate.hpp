#pragma once
/// \file generate.hpp
/// Synthetic safety maps (`landsite generate`, target landsite_generate): boulder fields with a
/// power-law size-frequency distribution, the usual model of small-body surfaces (the cumulative
/// number of boulders larger than r falls as N(>r) ~ r^-alpha). Each boulder is a random convex
/// polygon; the generator is seedable and reproducible on every platform (its own random
/// numbers, no std:: distributions).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

/// What to generate. Lengths are in the scenario's units.
struct BoulderFieldSettings {
  Box2 region{{0.0, 0.0}, {200.0, 200.0}};  ///< the scenario's region; boulder centres lie in it
  int count = 12000;                        ///< number of hazards
  double alpha = 2.5;      ///< cumulative size-frequency slope: N(>r) ~ r^-alpha, > 0
  double r_min = 0.1;      ///< smallest boulder radius (circumradius about its centre), > 0
  double r_max = 2.0;      ///< largest boulder radius, >= r_min
  int min_vertices = 5;    ///< vertices drawn per boulder before the convex hull, >= 3
  int max_vertices = 9;    ///< >= min_vertices
  std::uint64_t seed = 1;  ///< same seed, same settings: the same field, byte for byte
  int decimals = 4;        ///< coordinates are rounded to this many decimals before the hull, so
                           ///< that the written file is exactly the scenario in memory; 0..12
  std::vector<ConvexPolygon> lander;  ///< empty: the paper's four-legged lander
  std::optional<Vec2> target;         ///< empty: the region's centre
  std::string name;                   ///< empty: a description of the settings
};

/// A generated field: the scenario and, per hazard, the centre and radius it was drawn with.
struct BoulderField {
  Scenario scenario;
  std::vector<Vec2> centres;  ///< centre of hazard k
  std::vector<double> radii;  ///< radius r drawn for hazard k; its vertices lie within r of
                              ///< the centre (up to the rounding to `decimals`)
};

/// Draws the field. Each boulder: radius r by inverse transform of the truncated power law
/// P(R > r) = (r^-a - r_max^-a) / (r_min^-a - r_max^-a); centre uniform in the region; n
/// vertices (uniform in [min_vertices, max_vertices]) at jittered even angles and radii in
/// [0.7 r, r], rotated at random, rounded, then their convex hull. Fails (kUsage) when a
/// setting is out of range; the item names the setting.
Expected<BoulderField> generate_boulder_field(const BoulderFieldSettings& settings);

/// The paper's four-legged lander (examples/paper_map.json): a body and four feet.
std::vector<ConvexPolygon> paper_lander();

}  // namespace landsite
