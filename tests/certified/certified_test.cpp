// The certified optimum over every heading (method exact) against independent code: a dense
// sweep of exact per-heading solves, single-heading solves at random headings, verify, and
// problems whose answer is known by construction (a covered region, a corridor that admits
// the lander only when turned).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/hazard_index.hpp"
#include "exact/exact_solver.hpp"
#include "exact/heading_solver.hpp"
#include "exact/sweep_solver.hpp"
#include "exact/symmetry.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "solve/reference_planner.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::lopsided_lander;
using testing::paper_lander;
using testing::polygon;
using testing::random_map;

bool safe(const Scenario& s, const Pose2& p) {
  const VerifyReport r = verify(s, p);
  return r.safe && r.in_region;
}

struct Case {
  unsigned seed;
  bool lopsided;  // the lander without symmetry (the full circle of headings is searched)
  bool weighted;  // the elliptical norm qx = 1, qy = 2.5
};

class ExactAgainstSweep : public ::testing::TestWithParam<Case> {};

TEST_P(ExactAgainstSweep, NeverWorseThanTheSweepAndTheBoundNeverAboveIt) {
  const Case c = GetParam();
  Scenario s =
      random_map(c.seed, 16, 10.0, 0.3, 1.6, c.lopsided ? lopsided_lander() : paper_lander());
  if (c.weighted) s.weights = {1.0, 2.5};
  const HazardIndex index(s.hazards);
  ExactSolver exact({s, index});
  SweepSolver sweep({s, index});
  HeadingSolver single(s, index);
  std::mt19937 rng(c.seed);
  std::uniform_real_distribution<double> coord(0.5, 9.5);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::vector<Vec2> targets = {*s.target, s.hazards[1].vertex_centroid()};
  for (int i = 0; i < 3; ++i) targets.push_back({coord(rng), coord(rng)});
  const double tol = 1e-6 * s.d_sr();
  for (const Vec2 target : targets) {
    SolveSettings settings;
    settings.method = Method::kExact;
    const SolveResult r = exact.solve(target, settings);
    ASSERT_EQ(r.status, Status::kOptimal) << "seed " << c.seed;
    ASSERT_TRUE(r.pose);
    EXPECT_TRUE(safe(s, *r.pose));
    EXPECT_NEAR(r.offset, weighted_offset(s.weights, r.pose->t, target), 1e-12);
    EXPECT_GE(r.clearance, 0.0);
    // The certificate: the bound is at most the offset and within the tolerance of it.
    EXPECT_LE(r.bound, r.offset);
    EXPECT_LE(r.offset - r.bound, tol * (1.0 + 1e-9));

    SolveSettings dense;
    dense.method = Method::kSweep;
    dense.headings = 720;
    const SolveResult d = sweep.solve(target, dense);
    ASSERT_TRUE(d.pose) << "seed " << c.seed;
    // Never worse than any sampled heading (by more than the certified tolerance), and the
    // bound is below every safe pose the sweep found.
    EXPECT_LE(r.offset, d.offset + tol) << "seed " << c.seed;
    EXPECT_LE(r.bound, d.offset) << "seed " << c.seed;
    // The bound holds at every heading: exact per-heading answers never fall below it.
    for (int i = 0; i < 24; ++i) {
      const double theta = heading(rng);
      if (const auto f = single.solve(theta, target)) {
        EXPECT_GE(f->distance, r.bound - 1e-12) << "seed " << c.seed << " theta " << theta;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Maps, ExactAgainstSweep,
                         ::testing::Values(Case{1, false, false}, Case{2, false, false},
                                           Case{3, false, true}, Case{4, true, false},
                                           Case{5, true, false}, Case{6, true, true}));

// The relaxation at the heart of the bound: a point inside a relaxed obstacle of an interval
// lies inside the exact obstacle C_hk(theta) at every heading of the interval.
TEST(IntervalBound, RelaxedObstaclesLieInsideTheExactOnesAtEveryHeadingOfTheInterval) {
  for (unsigned seed = 11; seed < 15; ++seed) {
    const Scenario s =
        random_map(seed, 12, 10.0, 0.2, 1.5, seed % 2 ? lopsided_lander() : paper_lander());
    const HazardIndex index(s.hazards);
    HeadingSolver relaxed(s, index);
    HeadingSolver exact(s, index);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Vec2 target = *s.target;
    for (const double w : {0.4, 0.1, 0.01, 1e-4}) {
      const double theta_m = -kPi + 2.0 * kPi * unit(rng);
      PreparedHeading prepared = relaxed.prepare(theta_m, target, 3.0);
      prepared.bound(w, 3.0);
      prepared.relax_all(w, {0.0, 0.0});  // all of them, not only those the bound needed
      const ObstacleSet& r = prepared.bound_obstacles();
      ASSERT_GT(r.size(), 0u);
      for (int j = 0; j < 8; ++j) {
        const double theta = theta_m + w * (2.0 * unit(rng) - 1.0);
        ObstacleSet at;
        exact.build_obstacles(theta, s.region.inflated(20.0), target, kInf, at);
        for (std::size_t i = 0; i < r.size(); ++i) {
          // The exact obstacle with the same tag (same piece, same hazard) at theta.
          std::size_t e = 0;
          while (e < at.size() && at.tag(e) != r.tag(i)) ++e;
          ASSERT_LT(e, at.size());
          for (const Vec2 v : r.vertices(i)) {
            EXPECT_LE(max_edge_distance(at.vertices(e), at.normals(e), v), 1e-12)
                << "seed " << seed << " w " << w << " theta " << theta;
          }
        }
      }
    }
  }
}

TEST(IntervalBound, IsNeverAboveTheExactAnswerAtAnyHeadingOfTheInterval) {
  const Scenario s = random_map(21, 20);
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0;
  for (int i = 0; i < 40; ++i) {
    const Vec2 target{10.0 * unit(rng), 10.0 * unit(rng)};
    const double theta_m = -kPi + 2.0 * kPi * unit(rng);
    const double w = std::pow(10.0, -3.0 * unit(rng));
    const auto b = solver.interval_bound(theta_m, w, target);
    for (int j = 0; j < 5; ++j) {
      const double theta = theta_m + w * (2.0 * unit(rng) - 1.0);
      const auto f = solver.solve(theta, target);
      if (!f) continue;
      ASSERT_TRUE(b) << "a safe pose exists in the interval, so the bound must find a point";
      EXPECT_LE(b->distance, f->distance + 1e-12);
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);  // most headings have a safe pose: not a check of nothing
}

TEST(Exact, RegionFullyCoveredByAHazardIsProvenInfeasible) {
  for (const auto& lander : {paper_lander(), lopsided_lander()}) {
    Scenario s;
    s.region = {{0.0, 0.0}, {4.0, 4.0}};
    s.lander = lander;
    s.hazards = {polygon({{-1.0, -1.0}, {5.0, -1.0}, {5.0, 5.0}, {-1.0, 5.0}})};
    Planner planner(s);
    for (const Vec2 target : {Vec2{2.0, 2.0}, Vec2{-3.0, 7.0}}) {
      const SolveResult r = planner.solve(target, SolveSettings{});
      EXPECT_EQ(r.method, Method::kExact);  // the default method
      EXPECT_EQ(r.status, Status::kInfeasible);
      EXPECT_FALSE(r.pose);
      EXPECT_EQ(r.bound, kInf);
    }
  }
}

TEST(Exact, AFootReachingOverTheRegionEdgeStandsOutsideAHazardThatFillsTheRegion) {
  // The region bounds F only: a lander that is one foot, 1 to 1.2 away from F, is safe over a
  // hazard that fills the region exactly when F is within 1 of an edge and the foot points
  // across it. From the centre of the 4 x 4 region that is 2 - 1 = 1 away (at theta = pi,
  // F = (1, 2), and its three turns).
  Scenario s;
  s.region = {{0.0, 0.0}, {4.0, 4.0}};
  s.lander = {polygon({{1.0, -0.1}, {1.2, -0.1}, {1.2, 0.1}, {1.0, 0.1}})};
  s.hazards = {polygon({{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}, {0.0, 4.0}})};
  const HazardIndex index(s.hazards);
  ExactSolver solver({s, index});
  const SolveResult r = solver.solve({2.0, 2.0}, SolveSettings{});
  ASSERT_EQ(r.status, Status::kOptimal);
  ASSERT_TRUE(r.pose);
  EXPECT_TRUE(safe(s, *r.pose));
  EXPECT_GE(r.offset, 1.0 - 1e-9);
  EXPECT_LE(r.offset, 1.0 + 1e-6 * s.d_sr());
  EXPECT_LE(r.bound, 1.0);
}

// Two long walls leave a corridor of width 0.5 along the direction phi; the lander is a 3 x 0.4
// bar along its own x axis. It fits only when turned to phi (mod pi) within
// |delta| <= ~0.033 rad (3 |sin delta| + 0.4 cos delta <= 0.5).
Scenario corridor(double phi) {
  const Vec2 c{5.0, 5.0};
  const Vec2 along = rotate(Vec2{1.0, 0.0}, phi);
  const Vec2 across = perp(along);
  const auto wall = [&](double from, double to) {
    const Vec2 a = c + across * from;
    const Vec2 b = c + across * to;
    return polygon({a - along * 10.0, a + along * 10.0, b + along * 10.0, b - along * 10.0});
  };
  Scenario s;
  s.region = {{4.0, 4.0}, {6.0, 6.0}};
  s.lander = {polygon({{-1.5, -0.2}, {1.5, -0.2}, {1.5, 0.2}, {-1.5, 0.2}})};
  s.hazards = {wall(0.25, 3.0), wall(-3.0, -0.25)};
  s.target = c;
  return s;
}

TEST(Exact, CorridorIsPassedOnlyWhenTurned) {
  const double phi = 1.0;  // 57.3 degrees: no heading of a 36-step sweep falls in the window
  const Scenario s = corridor(phi);
  Planner planner(s);
  SolveSettings settings;
  const SolveResult r = planner.solve(*s.target, settings);
  ASSERT_EQ(r.status, Status::kOptimal);
  ASSERT_TRUE(r.pose);
  EXPECT_TRUE(safe(s, *r.pose));
  EXPECT_NEAR(r.offset, 0.0, 1e-12);  // the corridor runs through the target
  // The heading lies in the window about phi (mod pi).
  const double delta = std::remainder(r.pose->theta - phi, kPi);
  EXPECT_LE(std::abs(delta), 0.034);
  // Unturned, there is no safe pose at all: proven by the per-heading solver.
  const HazardIndex index(s.hazards);
  HeadingSolver single(s, index);
  EXPECT_FALSE(single.solve(0.0, *s.target).has_value());
  EXPECT_FALSE(single.solve(phi + 0.1, *s.target).has_value());
  // A coarse sweep misses the window altogether: only the certified search finds it.
  SolveSettings coarse;
  coarse.method = Method::kSweep;
  coarse.headings = 36;
  EXPECT_EQ(planner.solve(*s.target, coarse).status, Status::kNoSolution);
  // Off the corridor's axis the lander must come back onto it: still certified.
  const SolveResult off = planner.solve({5.3, 4.6}, settings);
  ASSERT_EQ(off.status, Status::kOptimal);
  ASSERT_TRUE(off.pose);
  EXPECT_TRUE(safe(s, *off.pose));
  const Vec2 along = rotate(Vec2{1.0, 0.0}, phi);
  const Vec2 d = Vec2{5.3, 4.6} - Vec2{5.0, 5.0};
  // The corridor's centre line is the only place for F (0.05 of play either side).
  const double to_axis = std::abs(cross(along, d));
  EXPECT_LE(off.offset, to_axis);
  EXPECT_GE(off.offset, to_axis - 0.05 - 1e-9);
}

TEST(Exact, TimeLimitReturnsTheBestSoFarWithAValidBound) {
  for (unsigned seed = 7; seed < 10; ++seed) {
    const Scenario s = random_map(seed, 40);
    Planner planner(s);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(0.0, 10.0);
    for (int i = 0; i < 6; ++i) {
      const Vec2 target = i == 0 ? *s.target : Vec2{coord(rng), coord(rng)};
      const SolveResult certified = planner.solve(target, SolveSettings{});
      ASSERT_EQ(certified.status, Status::kOptimal);
      for (const double limit : {1e-9, 1e-5, 1e-4}) {
        SolveSettings quick;
        quick.time_limit_s = limit;  // stops after the first interval or a few
        const SolveResult r = planner.solve(target, quick);
        // A proven bound is at most the optimum, which is at most the certified bound plus the
        // tolerance.
        EXPECT_LE(r.bound, certified.bound + 1e-6 * s.d_sr()) << "seed " << seed << " i " << i;
        if (r.pose) {
          EXPECT_TRUE(r.status == Status::kFeasible || r.status == Status::kOptimal);
          EXPECT_TRUE(safe(s, *r.pose));
          EXPECT_GE(r.offset, certified.bound);
          EXPECT_LE(r.bound, r.offset);
        } else {
          EXPECT_EQ(r.status, Status::kNoSolution);
        }
      }
    }
  }
}

TEST(Exact, IdenticalWithAndWithoutTheSpatialIndex) {
  const Scenario s = random_map(8, 150, 30.0, 0.3, 1.5);
  Planner planner(s);
  Planner scanning = make_scanning_planner(s);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> coord(0.0, 30.0);
  for (int i = 0; i < 12; ++i) {
    const Vec2 target{coord(rng), coord(rng)};
    SolveSettings settings;
    settings.alternatives = i % 3 == 0 ? 2 : 0;
    const SolveResult a = planner.solve(target, settings);
    const SolveResult b = scanning.solve(target, settings);
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.pose.has_value(), b.pose.has_value());
    if (a.pose) {
      EXPECT_EQ(a.pose->t, b.pose->t);
      EXPECT_EQ(a.pose->theta, b.pose->theta);
    }
    EXPECT_EQ(a.offset, b.offset);
    EXPECT_EQ(a.bound, b.bound);
    EXPECT_EQ(a.clearance, b.clearance);
    EXPECT_EQ(a.counter("nodes"), b.counter("nodes"));
    ASSERT_EQ(a.alternatives.size(), b.alternatives.size());
    for (std::size_t k = 0; k < a.alternatives.size(); ++k) {
      EXPECT_EQ(a.alternatives[k].pose.t, b.alternatives[k].pose.t);
      EXPECT_EQ(a.alternatives[k].offset, b.alternatives[k].offset);
    }
  }
}

TEST(Symmetry, FoundForSymmetricLandersOnly) {
  EXPECT_EQ(rotational_symmetry(paper_lander(), 1e-12).order, 4);
  EXPECT_EQ(rotational_symmetry(lopsided_lander(), 1e-12).order, 1);
  const std::vector<ConvexPolygon> bar = {
      polygon({{-1.5, -0.2}, {1.5, -0.2}, {1.5, 0.2}, {-1.5, 0.2}})};
  EXPECT_EQ(rotational_symmetry(bar, 1e-12).order, 2);
  std::vector<Vec2> hexagon;
  for (int i = 0; i < 6; ++i) hexagon.push_back(rotate(Vec2{1.0, 0.0}, kPi * i / 3.0));
  EXPECT_EQ(rotational_symmetry(std::vector<ConvexPolygon>{polygon(hexagon)}, 1e-12).order, 6);
  // Orders above 12: a regular n-gon has order n (a divisor of its vertex count).
  for (const int n : {14, 60, 2000}) {
    std::vector<Vec2> ngon;
    for (int i = 0; i < n; ++i) ngon.push_back(rotate(Vec2{0.9, 0.0}, 2.0 * kPi * i / n));
    EXPECT_EQ(rotational_symmetry(std::vector<ConvexPolygon>{polygon(ngon)}, 1e-12).order, n);
    // Stretched, only the half turn is left.
    for (Vec2& v : ngon) v.y *= 0.7;
    EXPECT_EQ(rotational_symmetry(std::vector<ConvexPolygon>{polygon(ngon)}, 1e-12).order, 2);
  }
  // One foot moved a little: no longer symmetric.
  auto bent = paper_lander();
  bent[1] = polygon({{0.3, 0.4}, {0.4, 0.3}, {0.875, 0.725}, {0.876, 0.875}, {0.725, 0.875}});
  EXPECT_EQ(rotational_symmetry(bent, 1e-12).order, 1);
}

TEST(Symmetry, SearchingOnePeriodGivesTheSameOptimumAsTheWholeCircle) {
  // The same footprint, once as given (order 4) and once with a negligible extra piece that
  // breaks the symmetry (searched over the whole circle): the optima agree.
  for (unsigned seed = 31; seed < 34; ++seed) {
    const Scenario s = random_map(seed, 18);
    Scenario broken = s;
    broken.lander.push_back(polygon({{0.0, 0.0}, {0.01, 0.0}, {0.0, 0.01}}));  // inside the body
    const HazardIndex index(s.hazards);
    ExactSolver symmetric({s, index});
    ExactSolver whole({broken, index});
    ASSERT_EQ(symmetric.symmetry().order, 4);
    ASSERT_EQ(whole.symmetry().order, 1);
    const SolveResult a = symmetric.solve(*s.target, SolveSettings{});
    const SolveResult b = whole.solve(*s.target, SolveSettings{});
    ASSERT_EQ(a.status, Status::kOptimal);
    ASSERT_EQ(b.status, Status::kOptimal);
    EXPECT_NEAR(a.offset, b.offset, 1e-6 * s.d_sr());
  }
}

}  // namespace
}  // namespace landsite
