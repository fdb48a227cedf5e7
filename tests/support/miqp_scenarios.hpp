#pragma once
// Scenarios for the MIQP tests: polygons from literals, small random maps, the bundled examples
// (examples/*.json, found through LANDSITE_SOURCE_DIR), and the formulation options of a map.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "landsite/scenario.hpp"
#include "miqp/formulation.hpp"
#include "support/maps.hpp"

namespace landsite::test {

inline ConvexPolygon polygon(std::vector<Vec2> pts) {
  auto p = ConvexPolygon::from_points(pts);
  EXPECT_TRUE(p.has_value()) << (p.has_value() ? "" : p.error().message());
  return std::move(p.value());
}

using testing::paper_lander;

/// A random convex polygon: the hull of `n` points in a disc of radius r about c.
inline ConvexPolygon random_convex(std::mt19937& rng, Vec2 c, double r, int n) {
  std::uniform_real_distribution<> u(-1.0, 1.0);
  for (;;) {
    std::vector<Vec2> pts;
    while (static_cast<int>(pts.size()) < n) {
      const Vec2 p{u(rng), u(rng)};
      if (norm2(p) <= 1.0) pts.push_back(c + p * r);
    }
    std::vector<Vec2> hull = convex_hull(pts);
    if (hull.size() < 3) continue;
    auto poly = ConvexPolygon::from_points(hull);
    if (poly && poly->area() > 0.05 * r * r) return std::move(poly.value());
  }
}

/// A small map: `pieces` lander pieces (1 or 2) and `hazards` random hazards of up to
/// `max_vertices` vertices near the target, in a region of side `side`.
inline Scenario small_scenario(std::mt19937& rng, int pieces, int hazards, int max_vertices,
                               double side = 10.0) {
  Scenario s;
  s.name = "small random map";
  s.region = {{0.0, 0.0}, {side, side}};
  const Vec2 c{0.5 * side, 0.5 * side};
  s.target = c;
  if (pieces >= 1)
    s.lander.push_back(polygon({{-0.5, -0.3}, {0.4, -0.4}, {0.3, 0.5}, {-0.4, 0.3}}));
  if (pieces >= 2) s.lander.push_back(polygon({{0.5, 0.4}, {1.0, 0.6}, {0.6, 1.0}}));
  std::uniform_real_distribution<> u(-2.0, 2.0);
  std::uniform_int_distribution<> nv(3, std::max(3, max_vertices));
  for (int k = 0; k < hazards; ++k) {
    s.hazards.push_back(random_convex(rng, c + Vec2{u(rng), u(rng)}, 0.8, nv(rng)));
  }
  return s;
}

/// The options of the MIQP at reference angle `theta_ref` over the whole region, with big-M and
/// upper bound d_sr and the scenario's target and weights.
inline FormulationOptions options_for(const Scenario& s, SearchSet set, double theta_ref) {
  FormulationOptions o;
  o.search_set = set;
  o.big_m = s.d_sr();
  o.upper_bound = s.d_sr();
  o.theta_ref_rad = theta_ref;
  o.position_box = s.region;
  o.target = *s.target;
  o.weights = s.weights;
  return o;
}

/// The indices of every hazard of `s`.
inline std::vector<std::uint32_t> all_hazards(const Scenario& s) {
  std::vector<std::uint32_t> k(s.hazards.size());
  for (std::uint32_t i = 0; i < k.size(); ++i) k[i] = i;
  return k;
}

/// examples/<name>.json.
inline Scenario example(const std::string& name) { return testing::load_example(name); }

}  // namespace landsite::test
