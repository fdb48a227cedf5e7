#pragma once
// Scenarios shared by the test suites: the paper's lander, random small maps (fixed seeds), a
// lander without any symmetry, and the bundled examples.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "landsite/geometry.hpp"
#include "landsite/io.hpp"
#include "landsite/scenario.hpp"
#include "support/files.hpp"

namespace landsite::testing {

inline ConvexPolygon polygon(std::vector<Vec2> pts) { return *ConvexPolygon::from_points(pts); }

// The paper's four-legged lander (examples/paper_map.json): a body and four feet; symmetric
// under quarter turns.
inline std::vector<ConvexPolygon> paper_lander() {
  return {
      polygon({{-0.4, -0.4}, {0.4, -0.4}, {0.4, 0.4}, {-0.4, 0.4}}),
      polygon({{0.3, 0.4}, {0.4, 0.3}, {0.875, 0.725}, {0.875, 0.875}, {0.725, 0.875}}),
      polygon({{-0.725, 0.875}, {-0.875, 0.875}, {-0.875, 0.725}, {-0.4, 0.3}, {-0.3, 0.4}}),
      polygon({{-0.3, -0.4}, {-0.4, -0.3}, {-0.875, -0.725}, {-0.875, -0.875}, {-0.725, -0.875}}),
      polygon({{0.725, -0.875}, {0.875, -0.875}, {0.875, -0.725}, {0.4, -0.3}, {0.3, -0.4}})};
}

// A three-legged lander with unequal legs and an off-centre body: no rotational symmetry.
inline std::vector<ConvexPolygon> lopsided_lander() {
  return {polygon({{-0.5, -0.3}, {0.6, -0.35}, {0.45, 0.4}, {-0.35, 0.3}}),
          polygon({{0.9, 0.1}, {1.15, 0.05}, {1.1, 0.3}}),
          polygon({{-0.6, 0.8}, {-0.45, 0.7}, {-0.4, 0.95}}),
          polygon({{-0.2, -0.9}, {0.05, -1.0}, {0.0, -0.75}})};
}

// A random convex hazard: the hull of points scattered in a disc about `center`.
inline ConvexPolygon random_hazard(std::mt19937& rng, Vec2 center, double radius) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi);
  std::uniform_real_distribution<double> unit(0.3, 1.0);
  std::vector<Vec2> pts;
  for (int i = 0; i < 7; ++i) {
    pts.push_back(center + rotate(Vec2{radius * unit(rng), 0.0}, angle(rng)));
  }
  return polygon(convex_hull(pts));
}

// The hull of `vertices` points uniform in a square of half-side in [0.05, 4.05) about a centre
// uniform in [-50, 50]^2 (far from the origin, so that a small margin or ellipse is far below
// the coordinates too); nullopt when the points are degenerate.
inline std::optional<ConvexPolygon> random_far_hull(std::mt19937& rng, int vertices) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vec2 c{50.0 * unit(rng), 50.0 * unit(rng)};
  const double r = 0.05 + 4.0 * std::abs(unit(rng));
  std::vector<Vec2> pts;
  for (int i = 0; i < vertices; ++i) pts.push_back(c + Vec2{r * unit(rng), r * unit(rng)});
  auto h = ConvexPolygon::from_points(convex_hull(pts));
  if (!h) return std::nullopt;
  return std::move(*h);
}

// `count` random hazards of radius in [lo, hi] on a side x side region; the target is the
// centroid of the first hazard, so that the answer is never the target itself.
inline Scenario random_map(unsigned seed, int count, double side = 10.0, double lo = 0.3,
                           double hi = 1.6, std::vector<ConvexPolygon> lander = paper_lander()) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, side);
  std::uniform_real_distribution<double> size(lo, hi);
  Scenario s;
  s.region = {{0.0, 0.0}, {side, side}};
  s.lander = std::move(lander);
  for (int k = 0; k < count; ++k) {
    s.hazards.push_back(random_hazard(rng, {coord(rng), coord(rng)}, size(rng)));
  }
  s.target = s.hazards.front().vertex_centroid();
  return s;
}

// Distance from p to a convex polygon (0 inside).
inline double distance_to_polygon(const ConvexPolygon& poly, Vec2 p) {
  if (contains(poly, p)) return 0.0;
  double best = kInf;
  const auto v = poly.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    best = std::min(best, distance_to_segment(v[i], v[(i + 1) % v.size()], p));
  }
  return best;
}

/// examples/<name>.json (a test failure, and an empty scenario, when it cannot be read).
inline Scenario load_example(const std::string& name) {
  auto loaded = load_scenario(source_dir() / "examples" / (name + ".json"));
  if (!loaded) {
    ADD_FAILURE() << "examples/" << name << ".json: " << loaded.error().message();
    return Scenario{};
  }
  return std::move(loaded->scenario);
}

/// Loads examples/paper_map.json into `out`; false (with a test failure) when it cannot, so that
/// callers stop with ASSERT_TRUE instead of solving an empty scenario.
inline bool load_paper_map(Scenario& out) {
  auto loaded = load_scenario(source_dir() / "examples" / "paper_map.json");
  if (!loaded) {
    ADD_FAILURE() << "examples/paper_map.json: " << loaded.error().message();
    return false;
  }
  out = std::move(loaded->scenario);
  return true;
}

}  // namespace landsite::testing
