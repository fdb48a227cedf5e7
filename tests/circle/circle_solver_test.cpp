// The circular baseline against independent code: hand-made maps whose nearest free centre is
// known in closed form, random maps checked against a dense grid of centres and a dense sample
// of the W-ellipse inside the answer (each centre judged by this file's own point-to-polygon
// distance), the paper's grid map (the circle cannot land among the rocks, the conforming
// footprint can), and every returned pose through verify.

#include "circle/circle_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/hazard_index.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "support/alloc_counter.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::paper_lander;
using testing::polygon;

ConvexPolygon box_polygon(double x0, double y0, double x1, double y1) {
  return polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// A lander whose enclosing radius about F is exactly `r`: a small square with one vertex at
// distance r (so the circle's radius is known by construction).
std::vector<ConvexPolygon> lander_of_radius(double r) {
  const double h = r / std::sqrt(2.0);
  return {polygon({{-h, -h}, {h, -h}, {h, h}, {-h, h}})};
}

// ---- independent reference: point-to-polygon distance by its own formulas ------------------

double dist_to_segment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 e = b - a;
  const double t = std::clamp(dot(p - a, e) / dot(e, e), 0.0, 1.0);
  return std::hypot(a.x + e.x * t - p.x, a.y + e.y * t - p.y);
}

// Euclidean distance from p to the polygon (0 inside): the vertex list in either orientation.
double dist_to_polygon(const ConvexPolygon& poly, Vec2 p) {
  const auto v = poly.vertices();
  int pos = 0;
  int neg = 0;
  double best = kInf;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i];
    const Vec2 b = v[(i + 1) % v.size()];
    const double c = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (c > 0.0) ++pos;
    if (c < 0.0) ++neg;
    best = std::min(best, dist_to_segment(a, b, p));
  }
  return (pos == 0 || neg == 0) ? 0.0 : best;
}

double nearest_hazard(const Scenario& s, Vec2 p) {
  double best = kInf;
  for (const ConvexPolygon& h : s.hazards) best = std::min(best, dist_to_polygon(h, p));
  return best;
}

// The disc of radius r about p misses every hazard's interior (within tol) and p is in the
// region.
bool circle_free(const Scenario& s, Vec2 p, double r, double tol) {
  return s.region.contains(p, tol) && nearest_hazard(s, p) >= r - tol;
}

// The circle solver on its own scenario and index (the Planner's dispatch is tested apart).
class CircleRig {
 public:
  explicit CircleRig(Scenario s, HazardIndex::Mode mode = HazardIndex::Mode::kTree)
      : s_(std::move(s)), index_(s_.hazards, mode), solver_({s_, index_}) {}
  // As the Planner does: the settings' time limit is the context's deadline.
  SolveResult solve(Vec2 target, const SolveSettings& st) {
    return solver_.solve(target, st, SolveContext{Deadline::after(st.time_limit_or_default()), {}});
  }

 private:
  Scenario s_;
  HazardIndex index_;
  CircleSolver solver_;
};

SolveSettings circle_settings(double footprint_radius = 0.0) {
  SolveSettings st;
  st.method = Method::kCircle;
  if (footprint_radius > 0.0) st.footprint_radius = footprint_radius;
  return st;
}

Scenario single_square(Vec2 weights = {1.0, 1.0}) {
  Scenario s;
  s.region = {{0.0, 0.0}, {10.0, 10.0}};
  s.lander = lander_of_radius(1.0);
  s.hazards = {box_polygon(4.0, 4.0, 6.0, 6.0)};
  s.weights = weights;
  return s;
}

// Every returned pose: theta 0, verify-safe with the real footprint, counters consistent with
// this file's own distance.
void check_result(const Scenario& s, const SolveResult& res, double r) {
  ASSERT_TRUE(res.pose.has_value());
  EXPECT_EQ(res.pose->theta, 0.0);
  const VerifyReport rep = verify(s, *res.pose);
  EXPECT_TRUE(rep.safe);
  EXPECT_TRUE(rep.in_region);
  EXPECT_GE(res.clearance, 0.0);
  ASSERT_TRUE(res.counter("footprint_radius").has_value());
  EXPECT_DOUBLE_EQ(*res.counter("footprint_radius"), r);
  ASSERT_TRUE(res.counter("circle_clearance").has_value());
  const double own = s.hazards.empty() ? kInf : nearest_hazard(s, res.pose->t) - r;
  if (std::isfinite(own)) {
    EXPECT_NEAR(*res.counter("circle_clearance"), own, 1e-9);
    EXPECT_GE(own, -1e-8);
  } else {
    EXPECT_EQ(*res.counter("circle_clearance"), kInf);
  }
  EXPECT_NEAR(res.offset, weighted_offset(s.weights, res.pose->t, res.target), 1e-12);
}

// ---- hand-made cases with known answers ------------------------------------------------------

TEST(CircleHand, FreeTargetIsTheAnswer) {
  Scenario s = single_square();
  CircleRig planner(s);
  const SolveResult res = planner.solve({7.5, 5.0}, circle_settings());
  EXPECT_EQ(res.status, Status::kOptimal);
  EXPECT_EQ(res.method, Method::kCircle);
  check_result(s, res, 1.0);
  EXPECT_EQ(res.offset, 0.0);
  EXPECT_NEAR(*res.counter("circle_clearance"), 0.5, 1e-12);
}

TEST(CircleHand, TargetInsideTheSquareGoesToTheNearestOffsetEdge) {
  Scenario s = single_square();
  CircleRig planner(s);
  const SolveResult res = planner.solve({5.0, 5.5}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  EXPECT_NEAR(res.pose->t.x, 5.0, 1e-12);
  EXPECT_NEAR(res.pose->t.y, 7.0, 1e-12);
  EXPECT_NEAR(res.offset, 1.5, 1e-12);
  EXPECT_NEAR(*res.counter("circle_clearance"), 0.0, 1e-9);
}

TEST(CircleHand, TargetNearACornerGoesOntoTheArc) {
  // (6.5, 6.5) is 0.707 from the corner (6, 6): inside the rounded corner; the nearest free
  // centre is on the ray from the corner, at distance 1 from it.
  Scenario s = single_square();
  CircleRig planner(s);
  const SolveResult res = planner.solve({6.5, 6.5}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  const double q = 6.0 + 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(res.pose->t.x, q, 1e-12);
  EXPECT_NEAR(res.pose->t.y, q, 1e-12);
  EXPECT_NEAR(res.offset, 1.0 - std::sqrt(0.5), 1e-12);
}

TEST(CircleHand, WeightsPickTheCheaperAxis) {
  // Q = diag(1, 4): moving in y costs twice as much. From (5.2, 5.1) inside the square the
  // right offset edge costs 1.8, the left 2.2, the top 2 x 1.9 = 3.8, the bottom 2 x 2.1.
  Scenario s = single_square({1.0, 4.0});
  CircleRig planner(s);
  const SolveResult res = planner.solve({5.2, 5.1}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  EXPECT_NEAR(res.pose->t.x, 7.0, 1e-12);
  EXPECT_NEAR(res.pose->t.y, 5.1, 1e-12);
  EXPECT_NEAR(res.offset, 1.8, 1e-12);
}

TEST(CircleHand, WeightedArcMinimumMatchesAOneDimensionalSearch) {
  // Near the corner (6, 6) with Q = diag(1, 9) the W-nearest point of the corner arc is off the
  // ray through the target; compare with a brute-force search over the arc's angle.
  Scenario s = single_square({1.0, 9.0});
  CircleRig planner(s);
  const Vec2 target{6.3, 6.5};
  const SolveResult res = planner.solve(target, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  double best = kInf;
  for (int i = 0; i <= 200000; ++i) {
    const double a = 0.5 * kPi * i / 200000;
    best = std::min(best,
                    weighted_offset(s.weights, Vec2{6.0 + std::cos(a), 6.0 + std::sin(a)}, target));
  }
  // The offset edges: x = 7 (y <= 6) and y = 7 (x <= 6), their nearest points.
  best = std::min(best, weighted_offset(s.weights, {7.0, 6.0}, target));
  best = std::min(best, weighted_offset(s.weights, {6.0, 7.0}, target));
  EXPECT_NEAR(res.offset, best, 1e-8);
  EXPECT_LE(res.offset, best + 1e-12);
  EXPECT_NEAR(norm(res.pose->t - Vec2{6.0, 6.0}), 1.0, 1e-9);  // on the arc
  EXPECT_GT(res.pose->t.x, 6.0);
  EXPECT_GT(res.pose->t.y, 6.0);
}

Scenario gap_scenario(double gap) {
  // Two long blocks with a vertical gap of `gap` between x = 9 and x = 9 + gap.
  Scenario s;
  s.region = {{0.0, 0.0}, {20.0, 20.0}};
  s.lander = lander_of_radius(1.0);
  s.hazards = {box_polygon(2.0, 8.0, 9.0, 12.0), box_polygon(9.0 + gap, 8.0, 18.0, 12.0)};
  return s;
}

TEST(CircleHand, GapNarrowerThanTheDiameterIsClosed) {
  // Gap 1.8 < 2: the centre must leave the gap; above it, at x = 9.9 the corners (9, 12) and
  // (10.8, 12) are 0.9 away sideways, so y = 12 + sqrt(1 - 0.81).
  Scenario s = gap_scenario(1.8);
  CircleRig planner(s);
  const SolveResult res = planner.solve({9.9, 10.1}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  EXPECT_NEAR(res.pose->t.x, 9.9, 1e-9);
  EXPECT_NEAR(res.pose->t.y, 12.0 + std::sqrt(0.19), 1e-9);
  EXPECT_NEAR(res.offset, 1.9 + std::sqrt(0.19), 1e-9);
  // The arc-arc crossing touches both corners.
  EXPECT_NEAR(*res.counter("circle_clearance"), 0.0, 1e-9);
}

TEST(CircleHand, GapOfExactlyTheDiameterIsASlit) {
  // Gap 2: touching is allowed, so the centre line x = 10 is free (a zero-width corridor).
  Scenario s = gap_scenario(2.0);
  CircleRig planner(s);
  SolveResult res = planner.solve({10.0, 10.1}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  EXPECT_NEAR(res.offset, 0.0, 1e-9);
  res = planner.solve({10.3, 10.1}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  EXPECT_NEAR(res.pose->t.x, 10.0, 1e-9);
  EXPECT_NEAR(res.pose->t.y, 10.1, 1e-9);
  EXPECT_NEAR(res.offset, 0.3, 1e-9);
}

TEST(CircleHand, GapWiderThanTheDiameterIsOpen) {
  Scenario s = gap_scenario(2.2);
  CircleRig planner(s);
  SolveResult res = planner.solve({10.1, 10.1}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  EXPECT_EQ(res.offset, 0.0);
  res = planner.solve({9.5, 10.0}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  EXPECT_NEAR(res.pose->t.x, 10.0, 1e-12);
  EXPECT_NEAR(res.offset, 0.5, 1e-12);
}

TEST(CircleHand, FootprintRadiusOverridesTheEnclosingCircle) {
  Scenario s = single_square();
  CircleRig planner(s);
  const SolveResult res = planner.solve({5.0, 5.5}, circle_settings(2.0));
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 2.0);
  EXPECT_NEAR(res.pose->t.y, 8.0, 1e-12);
  EXPECT_NEAR(res.offset, 2.5, 1e-12);
}

TEST(CircleHand, RegionCoveredByTheGrownHazardIsInfeasible) {
  Scenario s;
  s.region = {{0.0, 0.0}, {4.0, 4.0}};
  s.lander = lander_of_radius(1.0);
  // Grown by 1 the square covers the region: the region's corners are 0.5 sqrt(2) from it.
  s.hazards = {box_polygon(0.5, 0.5, 3.5, 3.5)};
  CircleRig planner(s);
  const SolveResult res = planner.solve({2.0, 2.0}, circle_settings());
  EXPECT_EQ(res.status, Status::kInfeasible);
  EXPECT_FALSE(res.pose.has_value());
  EXPECT_TRUE(std::isnan(res.bound));
  // Independent check: no centre of a dense grid is free.
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 200; ++j) {
      EXPECT_FALSE(circle_free(s, {4.0 * i / 200, 4.0 * j / 200}, 1.0, 0.0));
    }
  }
  // With the square's corners 0.8 sqrt(2) > 1 from the region's, small caps in the region's
  // corners open up. The cap's point nearest to (2, 2) is where the arc about (0.8, 0.8) meets
  // the region's edge: (0, 0.2) (0.8^2 + 0.6^2 = 1), at offset sqrt(2^2 + 1.8^2).
  s.hazards = {box_polygon(0.8, 0.8, 3.2, 3.2)};
  CircleRig open(s);
  const SolveResult res2 = open.solve({2.0, 2.0}, circle_settings());
  ASSERT_EQ(res2.status, Status::kOptimal);
  check_result(s, res2, 1.0);
  EXPECT_NEAR(res2.offset, std::sqrt(7.24), 1e-9);
  // One of the eight such points (the map is symmetric): on the region's edge, touching.
  const Vec2 p = res2.pose->t;
  EXPECT_NEAR(std::min({p.x, 4.0 - p.x, p.y, 4.0 - p.y}), 0.0, 1e-9);
  EXPECT_NEAR(*res2.counter("circle_clearance"), 0.0, 1e-9);
}

TEST(CircleHand, NoHazardsAndTargetOutsideTheRegion) {
  Scenario s;
  s.region = {{0.0, 0.0}, {10.0, 10.0}};
  s.lander = lander_of_radius(1.0);
  CircleRig planner(s);
  const SolveResult res = planner.solve({12.0, 5.0}, circle_settings());
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, 1.0);
  EXPECT_EQ(res.pose->t.x, 10.0);
  EXPECT_EQ(res.pose->t.y, 5.0);
  EXPECT_EQ(*res.counter("circle_clearance"), kInf);
}

TEST(CircleHand, ZeroTimeLimitFarFromFreeSpaceReturnsNoClaim) {
  // The first round (a small search radius) finds nothing inside the big hazard; with no time
  // left there is no pose and no infeasibility claim.
  Scenario s;
  s.region = {{0.0, 0.0}, {100.0, 100.0}};
  s.lander = lander_of_radius(1.0);
  s.hazards = {box_polygon(10.0, 10.0, 90.0, 90.0)};
  CircleRig planner(s);
  SolveSettings st = circle_settings();
  st.time_limit_s = 0.0;
  const SolveResult res = planner.solve({50.0, 50.0}, st);
  EXPECT_EQ(res.status, Status::kNoSolution);
  EXPECT_FALSE(res.pose.has_value());
  const SolveResult full = planner.solve({50.0, 50.0}, circle_settings());
  ASSERT_EQ(full.status, Status::kOptimal);
  EXPECT_NEAR(full.offset, 41.0, 1e-9);
}

// ---- random maps against a dense grid --------------------------------------------------------

// testing::random_map with weights `weights` and no target (each test names its own).
Scenario random_scenario(unsigned seed, int hazards, Vec2 weights) {
  Scenario s = testing::random_map(seed, hazards);
  s.weights = weights;
  s.target.reset();
  return s;
}

// The answer is optimal: no centre of a dense grid over the region, and none of a dense polar
// sample of the W-ellipse strictly inside the answer's offset, is free (independent check).
void check_optimal(const Scenario& s, Vec2 target, double r, const SolveResult& res) {
  ASSERT_EQ(res.status, Status::kOptimal);
  check_result(s, res, r);
  EXPECT_TRUE(circle_free(s, res.pose->t, r, 1e-8));
  const double d = res.offset;
  constexpr int kGrid = 120;
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      const Vec2 f{10.0 * i / kGrid, 10.0 * j / kGrid};
      if (weighted_offset(s.weights, f, target) >= d - 1e-9) continue;
      EXPECT_FALSE(circle_free(s, f, r, 0.0)) << "grid centre " << f.x << "," << f.y;
    }
  }
  if (d < 1e-3) return;
  for (int i = 1; i <= 60; ++i) {
    const double rho = d * (1.0 - 1e-6) * i / 60.0;
    for (int k = 0; k < 360; ++k) {
      const double a = 2.0 * kPi * k / 360.0;
      const Vec2 f{target.x + rho * std::cos(a) / std::sqrt(s.weights.x),
                   target.y + rho * std::sin(a) / std::sqrt(s.weights.y)};
      EXPECT_FALSE(circle_free(s, f, r, 0.0)) << "ellipse sample " << f.x << "," << f.y;
    }
  }
}

TEST(CircleRandom, OptimalAgainstDenseSamplesAndIndexInvariant) {
  const Vec2 weights[] = {{1.0, 1.0}, {1.0, 4.0}, {3.0, 0.5}};
  int found = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const Vec2 w = weights[seed % 3];
    const Scenario s = random_scenario(seed, 6 + static_cast<int>(seed % 5), w);
    CircleRig planner(s);
    CircleRig scanning(s, HazardIndex::Mode::kScan);
    std::mt19937 rng(100 + seed);
    std::uniform_real_distribution<double> coord(0.0, 10.0);
    std::vector<Vec2> targets = {
        s.hazards.front().vertex_centroid(), {coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
    for (double footprint : {0.0, 0.6}) {
      const double r = footprint > 0.0 ? footprint : s.lander_radius();
      for (Vec2 target : targets) {
        SolveSettings st = circle_settings(footprint);
        const SolveResult res = planner.solve(target, st);
        if (res.status == Status::kInfeasible) {
          for (int i = 0; i <= 200; ++i) {
            for (int j = 0; j <= 200; ++j) {
              EXPECT_FALSE(circle_free(s, {10.0 * i / 200, 10.0 * j / 200}, r, 0.0));
            }
          }
          continue;
        }
        if (footprint > 0.0 && res.status == Status::kNoSolution) {
          // A radius below the enclosing one may leave the real footprint overlapping.
          EXPECT_TRUE(res.counter("rejected").has_value());
          continue;
        }
        ++found;
        check_optimal(s, target, r, res);
        // Identical without the spatial index.
        const SolveResult plain = scanning.solve(target, st);
        ASSERT_EQ(plain.status, res.status);
        ASSERT_TRUE(plain.pose.has_value());
        EXPECT_EQ(plain.pose->t, res.pose->t);
        EXPECT_EQ(plain.offset, res.offset);
      }
    }
  }
  EXPECT_GT(found, 50);
}

TEST(CircleRandom, CircleSafeCentresAreSafeAtEveryHeading) {
  // The footprint lies inside its enclosing circle, so the circle's answer is safe for the
  // real lander whatever the heading (verify, independent SAT code).
  int checked = 0;
  for (unsigned seed = 20; seed < 26; ++seed) {
    const Scenario s = random_scenario(seed, 10, {1.0, 1.0});
    CircleRig planner(s);
    const SolveResult res = planner.solve(s.hazards.front().vertex_centroid(), circle_settings());
    if (res.status != Status::kOptimal) continue;
    ++checked;
    for (int k = 0; k < 36; ++k) {
      const VerifyReport rep = verify(s, Pose2{res.pose->t, 2.0 * kPi * k / 36});
      EXPECT_TRUE(rep.safe) << "seed " << seed << " heading " << k;
    }
  }
  EXPECT_GE(checked, 4);
}

TEST(CircleRandom, RecordsDoNotDependOnSolveOrder) {
  // A solve whose target is free must report the same counters after a solve with many
  // candidates as on a fresh solver.
  const Scenario s = single_square();
  const Vec2 blocked{5.0, 5.5};
  const Vec2 free_target{8.0, 8.0};
  CircleRig warm(s);
  (void)warm.solve(blocked, circle_settings());
  const SolveResult a = warm.solve(free_target, circle_settings());
  CircleRig fresh(s);
  const SolveResult b = fresh.solve(free_target, circle_settings());
  ASSERT_EQ(a.counter_count, b.counter_count);
  for (std::size_t i = 0; i < a.counter_count; ++i) {
    EXPECT_STREQ(a.counters[i].name, b.counters[i].name);
    EXPECT_EQ(a.counters[i].value, b.counters[i].value) << a.counters[i].name;
  }
  EXPECT_EQ(*a.counter("candidates"), 0.0);
}

TEST(CircleRandom, WarmKernelSolveDoesNotAllocate) {
  const Scenario s = random_scenario(3, 12, {1.0, 4.0});
  HazardIndex index(s.hazards);
  CircleSolver solver({s, index});
  const Vec2 target = s.hazards.front().vertex_centroid();
  const auto first = solver.nearest_centre(target, s.lander_radius());
  const long before = test::allocation_count();
  const auto second = solver.nearest_centre(target, s.lander_radius());
  EXPECT_EQ(test::allocation_count(), before);
  ASSERT_EQ(first.has_value(), second.has_value());
  if (first) {
    EXPECT_EQ(first->p, second->p);
  }
}

// ---- the paper's grid map (Sec. IV-A, Fig. 7) ------------------------------------------------

// Reads an example scenario with nlohmann::json directly (FORMATS.md "Scenario file"), so that
// these tests do not depend on the loader under test elsewhere.
Scenario load_example(const std::string& name) {
  std::ifstream in(testing::example_path(name));
  EXPECT_TRUE(in.good()) << name;
  Scenario s;
  if (!in.good()) return s;
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto vec = [](const nlohmann::json& p) {
    return Vec2{p[0].get<double>(), p[1].get<double>()};
  };
  const auto polygons = [&](const nlohmann::json& list) {
    std::vector<ConvexPolygon> out;
    for (const auto& poly : list) {
      std::vector<Vec2> pts;
      for (const auto& p : poly) pts.push_back(vec(p));
      out.push_back(polygon(pts));
    }
    return out;
  };
  s.name = j.value("name", "");
  s.region = {vec(j["region"]["min"]), vec(j["region"]["max"])};
  s.lander = polygons(j["lander"]);
  s.hazards = polygons(j["hazards"]);
  if (j.contains("target")) s.target = vec(j["target"]);
  if (j.contains("weights")) s.weights = vec(j["weights"]);
  EXPECT_TRUE(validate(s).has_value());
  return s;
}

TEST(CircleGridMap, CircleCannotLandAmongTheRocksTheFootprintCan) {
  const Scenario s = load_example("grid_map.json");
  ASSERT_EQ(s.hazards.size(), 25u);
  const Vec2 target = *s.target;
  const double r = s.lander_radius();
  EXPECT_NEAR(r, 0.875 * std::sqrt(2.0), 1e-12);
  CircleRig rig(s);
  const SolveResult circle = rig.solve(target, circle_settings());
  ASSERT_EQ(circle.status, Status::kOptimal);
  check_result(s, circle, r);
  // The rocks are 0.5 wide at a pitch of 1.6 (gaps 1.1, less than the diameter 2.47), so the
  // centre must leave the rock field: beyond the last column or row (x or y > 7.65 + 1.1, in
  // the gap between two rocks of the last column, say), and the map is too small to leave it
  // on the other sides.
  EXPECT_GT(circle.offset, 4.0);
  EXPECT_TRUE(circle.pose->t.x > 7.65 + 1.0 || circle.pose->t.y > 7.65 + 1.0);
  check_optimal(s, target, r, circle);
  // Independently: no centre among the rocks (a dense grid of the field grown by r) is free.
  for (int i = 0; i <= 300; ++i) {
    for (int j = 0; j <= 300; ++j) {
      const Vec2 f{0.75 + 6.9 * i / 300, 0.75 + 6.9 * j / 300};
      EXPECT_FALSE(circle_free(s, f, r, 0.0));
    }
  }
  // The conforming footprint lands right among the rocks.
  SolveSettings sweep;
  sweep.method = Method::kSweep;
  sweep.headings = 360;
  Planner planner(s);
  const SolveResult conforming = planner.solve(target, sweep);
  ASSERT_TRUE(conforming.pose.has_value());
  EXPECT_TRUE(verify(s, *conforming.pose).safe);
  EXPECT_LT(conforming.offset, 1.0);
  EXPECT_LT(conforming.offset, 0.25 * circle.offset);
}

TEST(CirclePlanner, DispatchesTheCircleMethod) {
  const Scenario s = load_example("paper_map.json");
  Planner planner(s);
  CircleRig rig(s);
  SolveSettings st = circle_settings();
  const Vec2 target = *s.target;
  const SolveResult a = planner.solve(target, st);
  const SolveResult b = rig.solve(target, st);
  EXPECT_EQ(a.method, Method::kCircle);
  ASSERT_EQ(a.status, b.status);
  ASSERT_TRUE(a.pose.has_value());
  EXPECT_EQ(a.pose->t, b.pose->t);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(*a.counter("circle_clearance"), *b.counter("circle_clearance"));
}

TEST(CircleGridMap, PaperMapTargetsAreOptimal) {
  const Scenario s = load_example("paper_map.json");
  ASSERT_FALSE(s.hazards.empty());
  CircleRig planner(s);
  const double r = s.lander_radius();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> coord(0.0, 20.0);
  for (int t = 0; t < 10; ++t) {
    const Vec2 target = t == 0 ? *s.target : Vec2{coord(rng), coord(rng)};
    const SolveResult res = planner.solve(target, circle_settings());
    ASSERT_EQ(res.status, Status::kOptimal);
    check_result(s, res, r);
    // No grid centre closer than the answer is free.
    for (int i = 0; i <= 160; ++i) {
      for (int j = 0; j <= 160; ++j) {
        const Vec2 f{20.0 * i / 160, 20.0 * j / 160};
        if (weighted_offset(s.weights, f, target) >= res.offset - 1e-9) continue;
        EXPECT_FALSE(circle_free(s, f, r, 0.0));
      }
    }
  }
}

}  // namespace
}  // namespace landsite
