// The nearest free point among obstacles of many vertices (the binary-search depth test and the
// sweep over edge crossings, free_point.cpp) against a brute-force reference written here from
// Fact 2 of docs/certificate.md: every vertex, every W-projection onto an edge and every
// crossing of two edges of different obstacles or the region, nearest first, the first one
// that no obstacle contains deeper than the tolerance (tested edge by edge).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "exact/free_point.hpp"
#include "exact/obstacle_set.hpp"
#include "geometry/weighted.hpp"
#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"

namespace landsite {
namespace {

// A convex polygon of `sides` vertices: a jittered regular polygon's hull.
std::vector<Vec2> round_obstacle(std::mt19937& rng, Vec2 c, double r, int sides) {
  std::uniform_real_distribution<double> jitter(0.97, 1.0);
  std::vector<Vec2> pts;
  for (int i = 0; i < sides; ++i) {
    pts.push_back(c + rotate(Vec2{r * jitter(rng), 0.0}, 2.0 * kPi * i / sides));
  }
  return convex_hull(pts);
}

bool blocked_reference(const ObstacleSet& obs, Vec2 p, double tol) {
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const auto v = obs.vertices(i);
    const auto n = obs.normals(i);
    double worst = -kInf;
    for (std::size_t e = 0; e < v.size(); ++e) worst = std::max(worst, dot(n[e], p - v[e]));
    if (worst < -tol) return true;
  }
  return false;
}

std::optional<double> nearest_reference(const ObstacleSet& obs, const FreePointQuery& q) {
  std::vector<std::vector<std::pair<Vec2, Vec2>>> groups;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const auto v = obs.vertices(i);
    groups.emplace_back();
    for (std::size_t e = 0; e < v.size(); ++e)
      groups.back().push_back({v[e], v[(e + 1) % v.size()]});
  }
  const Box2& r = q.region;
  const Vec2 c[4] = {r.min, {r.max.x, r.min.y}, r.max, {r.min.x, r.max.y}};
  groups.emplace_back();
  for (int j = 0; j < 4; ++j) groups.back().push_back({c[j], c[(j + 1) % 4]});
  std::vector<Vec2> cand{q.target};
  for (const auto& g : groups) {
    for (const auto& [a, b] : g) {
      cand.push_back(a);
      cand.push_back(weighted_projection(q.weights, a, b, q.target));
    }
  }
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    for (std::size_t hi = gi + 1; hi < groups.size(); ++hi) {
      for (const auto& [a, b] : groups[gi]) {
        for (const auto& [c2, d] : groups[hi]) {
          if (auto x = segment_intersection(a, b, c2, d)) cand.push_back(*x);
        }
      }
    }
  }
  std::optional<double> best;
  for (Vec2 p : cand) {
    if (!r.contains(p, q.inside_tol) || blocked_reference(obs, p, q.inside_tol)) continue;
    const double d = weighted_offset(q.weights, p, q.target);
    if (!best || d < *best) best = d;
  }
  return best;
}

void add_obstacle(ObstacleSet& obs, const std::vector<Vec2>& v, int tag) {
  const auto slot = obs.reserve_vertices(v.size());
  std::copy(v.begin(), v.end(), slot.begin());
  obs.commit(v.size(), static_cast<std::uint32_t>(tag));
}

// The query's answer against the reference; true when there is one.
bool expect_reference_answer(const ObstacleSet& obs, const FreePointQuery& q,
                             FreePointWorkspace& ws, int trial) {
  const auto got = nearest_free_point(obs, q, ws);
  const auto want = nearest_reference(obs, q);
  EXPECT_EQ(got.has_value(), want.has_value()) << "trial " << trial;
  if (!got || !want) return false;
  EXPECT_NEAR(got->distance, *want, 1e-12) << "trial " << trial;
  EXPECT_FALSE(blocked_reference(obs, got->p, q.inside_tol * (1.0 + 1e-3))) << "trial " << trial;
  return true;
}

// Checks `trials` cases against the reference: `make(trial, obs)` draws the obstacles into obs
// and returns the query (its region and tolerance are set here). Returns how many had an answer.
template <class Make>
int count_reference_answers(int trials, Make make) {
  FreePointWorkspace ws;
  int found = 0;
  for (int trial = 0; trial < trials; ++trial) {
    ObstacleSet obs;
    obs.clear();
    FreePointQuery q = make(trial, obs);
    q.region = {{0.0, 0.0}, {10.0, 10.0}};
    q.inside_tol = 1e-9;
    found += expect_reference_answer(obs, q, ws, trial) ? 1 : 0;
  }
  return found;
}

TEST(LargeObstacles, NearestFreePointMatchesBruteForce) {
  std::mt19937 rng(2000);
  std::uniform_real_distribution<double> coord(2.0, 8.0);
  std::uniform_real_distribution<double> radius(0.5, 1.5);
  std::uniform_int_distribution<int> sides(3, 300);
  const int found = count_reference_answers(60, [&](int trial, ObstacleSet& obs) {
    for (int k = 0; k < 2 + trial % 5; ++k) {
      add_obstacle(obs, round_obstacle(rng, {coord(rng), coord(rng)}, radius(rng), sides(rng)), k);
    }
    FreePointQuery q;
    // Targets inside an obstacle make every edge's projection a candidate.
    q.target = trial % 2 == 0
                   ? obs.vertices(0)[0] * 0.5 + obs.vertices(0)[1] * 0.5 - Vec2{0.05, 0.05}
                   : Vec2{coord(rng), coord(rng)};
    q.weights = trial % 3 == 0 ? Vec2{1.0, 2.5} : Vec2{1.0, 1.0};
    return q;
  });
  EXPECT_GT(found, 50);
}

// A target deep inside an obstacle, which others overlap: the candidates nearer than the
// target's depth are left out as blocked (free_point.cpp, blocked_radius), and the answer is
// still the brute-force one, in the round and the elongated W-norm.
TEST(LargeObstacles, NearestFreePointFromDeepInsideMatchesBruteForce) {
  std::mt19937 rng(2001);
  std::uniform_real_distribution<double> coord(3.0, 7.0);
  std::uniform_real_distribution<double> radius(0.8, 2.0);
  std::uniform_int_distribution<int> sides(3, 40);
  const int found = count_reference_answers(200, [&](int trial, ObstacleSet& obs) {
    const Vec2 centre{coord(rng), coord(rng)};
    for (int k = 0; k < 2 + trial % 6; ++k) {
      // The first around the target, the others near it.
      const Vec2 c = k == 0 ? centre : centre + Vec2{coord(rng) - 5.0, coord(rng) - 5.0} * 0.8;
      add_obstacle(obs, round_obstacle(rng, c, radius(rng), sides(rng)), k);
    }
    FreePointQuery q;
    q.target = centre + Vec2{coord(rng) - 5.0, coord(rng) - 5.0} * 0.1;
    q.weights = trial % 3 == 0 ? Vec2{1.0, 6.0} : (trial % 3 == 1 ? Vec2{0.2, 1.0} : Vec2{1, 1});
    return q;
  });
  EXPECT_GT(found, 150);
}

}  // namespace
}  // namespace landsite
