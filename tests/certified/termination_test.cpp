// Every run ends, and ends with a proof (docs/certificate.md section 4, "Termination"): the
// degenerate map whose only poses touch a hazard that covers the region, and a sweep over a
// 10,000-vertex hazard. Each solve has a generous time limit only so that a regression
// fails instead of hanging; the assertions require the proven answer, never one cut by it.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::load_example;

ConvexPolygon regular_polygon(Vec2 centre, double radius, int sides) {
  std::vector<Vec2> pts;
  for (int i = 0; i < sides; ++i) {
    pts.push_back(centre + rotate(Vec2{radius, 0.0}, 2.0 * kPi * i / sides));
  }
  return *ConvexPolygon::from_points(pts);
}

SolveSettings with_limit(Method method, double seconds = 60.0) {
  SolveSettings s;
  s.method = method;
  s.time_limit_s = seconds;
  return s;
}

void expect_verified(const Planner& planner, const SolveResult& r) {
  ASSERT_TRUE(r.pose.has_value());
  const VerifyReport check = verify(planner.scenario(), *r.pose);
  EXPECT_TRUE(check.safe && check.in_region);
}

// A certified optimum (a pose through verify, the gap within the tolerance) that a sweep of
// `headings` headings never beats.
SolveResult expect_certified_and_unbeaten(Planner& planner, int headings) {
  const Scenario& s = planner.scenario();
  const SolveResult r = planner.solve(*s.target, with_limit(Method::kExact, 300.0));
  EXPECT_EQ(r.status, Status::kOptimal);
  expect_verified(planner, r);
  EXPECT_LE(r.bound, r.offset);
  EXPECT_LE(r.offset - r.bound, 1e-6 * s.d_sr() * (1.0 + 1e-9));
  SolveSettings sweep = with_limit(Method::kSweep);
  sweep.headings = headings;
  const SolveResult swept = planner.solve(*s.target, sweep);
  expect_verified(planner, swept);
  EXPECT_GE(swept.offset, r.bound);
  return r;
}

// The grid map plus a hazard equal to the region, a triangular lander whose F is a vertex: a
// pose exists only with F on the region's boundary and the triangle outside it.
Scenario covered_grid() {
  Scenario s = load_example("grid_map");
  s.hazards.push_back(
      *ConvexPolygon::from_points(std::vector<Vec2>{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  s.lander = {*ConvexPolygon::from_points(std::vector<Vec2>{{0, 0}, {0.5, 0}, {0, 0.5}})};
  return s;
}

TEST(Termination, HazardCoveringTheRegionWithATinyMargin) {
  Planner planner(covered_grid());
  const Vec2 target{4.610834817992432, 3.782008522947693};
  for (const double margin : {1e-9, 1e-10, 1e-8, 1e-6, 1e-2}) {
    SCOPED_TRACE("margin " + std::to_string(margin));
    SolveSettings s = with_limit(Method::kExact);
    s.margin = margin;
    const SolveResult r = planner.solve(target, s);
    // Proven either way: the grown hazard may leave the boundary touching within the solver's
    // tolerance (a pose) or cover it (no pose); never a search cut by the limit.
    ASSERT_TRUE(r.status == Status::kOptimal || r.status == Status::kInfeasible)
        << to_string(r.status);
    if (margin >= 1e-8) {
      EXPECT_EQ(r.status, Status::kInfeasible);
    }
    if (r.status == Status::kOptimal) {
      ASSERT_TRUE(r.pose.has_value());
      EXPECT_LE(r.bound, r.offset);
    }
  }
  // Without a margin the boundary poses are safe: a proven optimum.
  const SolveResult r = planner.solve(target, with_limit(Method::kExact));
  ASSERT_EQ(r.status, Status::kOptimal);
  expect_verified(planner, r);
}

// The sweep over a 10,000-vertex hazard completes every heading.
TEST(Termination, SweepOverATenThousandVertexHazard) {
  Scenario s = load_example("paper_map");
  s.hazards.push_back(regular_polygon({5.945, 7.852}, 0.614, 10000));
  Planner planner(s);
  SolveSettings sweep = with_limit(Method::kSweep);
  sweep.headings = 8;
  const SolveResult swept = planner.solve(*s.target, sweep);
  ASSERT_EQ(swept.counter("headings").value_or(0), 8);
  expect_verified(planner, swept);
}

// The certified search over the same map ends with a proof (82 intervals, about 2 s of CPU:
// docs/scale.md "Large polygons"), its pose through verify and never beaten by a sweep.
TEST(Termination, ExactOverATenThousandVertexHazardIsCertified) {
  Scenario s = load_example("paper_map");
  s.hazards.push_back(regular_polygon({5.945, 7.852}, 0.614, 10000));
  Planner planner(s);
  expect_certified_and_unbeaten(planner, 8);
}

// The grid map with a lander that is one regular 2,000-gon (the reproducer): its
// rotational symmetry of order 2,000 leaves one period of 2 pi / 2000, and the kind-1 bound with
// the support function's Lipschitz constant (docs/certificate.md section 3) is second order for
// such a round piece, so the proof takes a few intervals, not hundreds.
TEST(Termination, ExactWithATwoThousandVertexLanderIsCertified) {
  Scenario s = load_example("grid_map");
  s.lander = {regular_polygon({0.0, 0.0}, 0.9, 2000)};
  Planner planner(s);
  const SolveResult r = expect_certified_and_unbeaten(planner, 36);
  EXPECT_LE(r.counter("nodes").value_or(1e9), 50.0);
}

// The same lander stretched into an ellipse: order 2 only, but still a round piece for the bound.
TEST(Termination, ExactWithATwoThousandVertexEllipseIsCertified) {
  Scenario s = load_example("grid_map");
  std::vector<Vec2> pts;
  for (int i = 0; i < 2000; ++i) {
    const double a = 2.0 * kPi * i / 2000;
    pts.push_back({0.9 * std::cos(a), 0.6 * std::sin(a)});
  }
  s.lander = {*ConvexPolygon::from_points(pts)};
  Planner planner(s);
  expect_certified_and_unbeaten(planner, 36);
}

}  // namespace
}  // namespace landsite
