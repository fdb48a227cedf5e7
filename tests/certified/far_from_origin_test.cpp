// The certificate in map coordinates far from the origin (docs/certificate.md section 6): the
// paper map moved by +-1e8 and +-1e9, as a projected planetary map would place it, must give
// the optimum of the unmoved map moved back, a bound that does not exceed it, and poses that
// verify accepts on the moved map's own coordinates.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::load_example;

// The map as a user far from the origin has it: every coordinate moved by `shift` and rounded
// to the nearest double there.
Scenario moved(const Scenario& s, double shift) {
  Scenario m = s;
  const Vec2 d{shift, shift};
  m.region = {s.region.min + d, s.region.max + d};
  m.hazards.clear();
  for (const ConvexPolygon& h : s.hazards) {
    std::vector<Vec2> pts;
    for (Vec2 v : h.vertices()) pts.push_back(v + d);
    m.hazards.push_back(*ConvexPolygon::from_points(pts));
  }
  if (s.target) m.target = *s.target + d;
  return m;
}

// The map's own target, the reproducer (18.2144183, 13.5938095) and random targets.
std::vector<Vec2> targets(const Scenario& s) {
  std::vector<Vec2> t{*s.target, {18.2144183, 13.5938095}};
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> x(s.region.min.x, s.region.max.x);
  std::uniform_real_distribution<double> y(s.region.min.y, s.region.max.y);
  for (int i = 0; i < 14; ++i) t.push_back({x(rng), y(rng)});
  return t;
}

class FarFromOrigin : public ::testing::TestWithParam<double> {};

TEST_P(FarFromOrigin, MovedMapHasTheMovedOptimum) {
  const double shift = GetParam();
  const Scenario base = load_example("paper_map");
  const Scenario far = moved(base, shift);
  Planner near_planner(base);
  Planner far_planner(far);
  SolveSettings exact;
  SolveSettings sweep;
  sweep.method = Method::kSweep;
  sweep.headings = 72;
  const double gap = exact.tolerance_or_default() * base.d_sr();
  // The moved map's vertices differ from the unmoved ones by their rounding (half an ulp of
  // 1e9 is 6e-8): the two optima may differ by about as much.
  const double rounding = 4.0 * std::abs(shift) * 0x1p-52;
  for (Vec2 t : targets(base)) {
    SCOPED_TRACE("target " + std::to_string(t.x) + ", " + std::to_string(t.y));
    const SolveResult ref = near_planner.solve(t, exact);
    ASSERT_EQ(ref.status, Status::kOptimal);
    const Vec2 t_far = t + Vec2{shift, shift};
    const SolveResult got = far_planner.solve(t_far, exact);
    ASSERT_EQ(got.status, Status::kOptimal);
    ASSERT_TRUE(got.pose.has_value());
    // The unmoved optimum, moved, is a safe pose of the moved map (verify on map coordinates,
    // within the rounding of the move): no bound may exceed its offset.
    const Pose2 ref_far{ref.pose->t + Vec2{shift, shift}, ref.pose->theta};
    EXPECT_TRUE(verify(far, ref_far, far.tolerance() + 2.0 * rounding).safe);
    EXPECT_LE(got.bound, weighted_offset(far.weights, ref_far.t, t_far) + rounding);
    EXPECT_LE(got.bound, got.offset);
    EXPECT_NEAR(got.offset, ref.offset, gap + 2.0 * rounding);
    // The returned pose passes verify on the moved map itself, at the tolerance the record
    // states (widened by the pose's rounding when that exceeds verify's own).
    const double tol = got.counter("verify_tolerance").value_or(far.tolerance());
    EXPECT_LE(tol, far.tolerance() + 2.0 * rounding);
    const VerifyReport check = verify(far, *got.pose, tol);
    EXPECT_TRUE(check.safe && check.in_region);
    EXPECT_NEAR(weighted_offset(far.weights, got.pose->t, t_far), got.offset, 1e-12);
    // No sweep beats a certified bound.
    const SolveResult swept = far_planner.solve(t_far, sweep);
    ASSERT_TRUE(swept.pose.has_value());
    EXPECT_GE(swept.offset, got.bound - rounding);
  }
}

INSTANTIATE_TEST_SUITE_P(Shifts, FarFromOrigin, ::testing::Values(1e8, -1e8, 1e9, -1e9));

// verify alone (the CLI's `verify` command): the same pose gives the same answer at the origin
// and at 1e9, to far better than its tolerance.
TEST(FarFromOrigin, VerifyMeasuresTheSameClearanceFarAway) {
  const Scenario base = load_example("paper_map");
  Planner planner(base);
  const SolveResult ref = planner.solve(*base.target, SolveSettings{});
  ASSERT_TRUE(ref.pose.has_value());
  for (const double shift : {1e9, -1e9}) {
    const Scenario far = moved(base, shift);
    // The map's and the pose's coordinates round by up to half an ulp there (6e-8 at 1e9):
    // a touching pose may overlap by that much.
    const double rounding = 4.0 * std::abs(shift) * 0x1p-52;
    for (const double push : {0.0, 0.01, -0.01, 0.3, -0.3}) {
      // The optimum touches a hazard; pushed diagonally it overlaps or clears.
      const Pose2 p{ref.pose->t + Vec2{push, push}, ref.pose->theta};
      const VerifyReport a = verify(base, p);
      const VerifyReport b =
          verify(far, Pose2{p.t + Vec2{shift, shift}, p.theta}, far.tolerance() + rounding);
      EXPECT_EQ(a.safe, b.safe);
      EXPECT_EQ(a.overlaps.size(), b.overlaps.size());
      EXPECT_NEAR(a.clearance, b.clearance, rounding);
    }
  }
}

}  // namespace
}  // namespace landsite
