// The certificate in map coordinates far from the origin (docs/certificate.md section 6): the
// paper map moved by +-1e6 to +-1e9, as a projected planetary map would place it, must give
// the optimum of the unmoved map moved back, a bound that does not exceed it, and poses that
// verify accepts on the moved map's own coordinates; and the same with ranked alternatives, a
// safety margin and touchdown error bounds, whose every pose comes back in map coordinates.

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

// Alternatives, a margin and error bounds far away: the solve's main pose and every
// alternative are the unmoved map's, moved (within the tolerance of the certificate), each is
// safe on the moved map's own coordinates at every touchdown within the bounds (checked by
// verify at the ellipse's boundary and at the ends of the heading error) with the margin's
// clearance, and the alternatives are separated as asked.
TEST_P(FarFromOrigin, AlternativesMarginAndErrorBoundsComeBackInMapCoordinates) {
  const double shift = GetParam();
  const Scenario base = load_example("paper_map");
  const Scenario far = moved(base, shift);
  Planner near_planner(base);
  Planner far_planner(far);
  SolveSettings s;
  s.alternatives = 3;
  s.margin = 0.15;
  s.separation = 2.0;
  s.error_bounds = ErrorBounds{Dispersion{0.25, 0.1, 0.6}, 0.02};
  const double rounding = 4.0 * std::abs(shift) * 0x1p-52;
  const double gap = s.tolerance_or_default() * base.d_sr();
  const Vec2 d{shift, shift};
  int alternatives_checked = 0;
  for (const Vec2 t : std::vector<Vec2>{*base.target, {18.2144183, 13.5938095}, {6.0, 22.0}}) {
    SCOPED_TRACE("target " + std::to_string(t.x) + ", " + std::to_string(t.y));
    const SolveResult ref = near_planner.solve(t, s);
    const SolveResult got = far_planner.solve(t + d, s);
    ASSERT_TRUE(ref.pose && got.pose);
    EXPECT_EQ(got.status, ref.status);
    EXPECT_NEAR(got.offset, ref.offset, gap + 2.0 * rounding);
    ASSERT_EQ(got.alternatives.size(), ref.alternatives.size());
    std::vector<Pose2> poses{*got.pose};
    for (std::size_t k = 0; k < got.alternatives.size(); ++k) {
      const Alternative& a = got.alternatives[k];
      const Alternative& r = ref.alternatives[k];
      // The unmoved map's alternative, moved: the same ranked pose (the searches differ only
      // by the rounding of the move, far below the separation).
      EXPECT_NEAR(a.pose.t.x, r.pose.t.x + shift, 1e-3 * base.d_sr()) << "alternative " << k;
      EXPECT_NEAR(a.pose.t.y, r.pose.t.y + shift, 1e-3 * base.d_sr()) << "alternative " << k;
      EXPECT_NEAR(a.offset, weighted_offset(far.weights, a.pose.t, t + d), 1e-9);
      EXPECT_NEAR(a.offset, r.offset, 1e-3 * base.d_sr());
      poses.push_back(a.pose);
      ++alternatives_checked;
    }
    for (std::size_t i = 0; i < poses.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_GE(norm(poses[i].t - poses[j].t), *s.separation - 1e-9);
      }
    }
    const ErrorBounds& b = *s.error_bounds;
    for (const Pose2& p : poses) {
      EXPECT_TRUE(far.region.contains(p.t, far.tolerance() + rounding));
      for (int k = 0; k < 16; ++k) {
        const double phi = 2.0 * kPi * k / 16;
        const Vec2 e = rotate(Vec2{b.dispersion.a * std::cos(phi), b.dispersion.b * std::sin(phi)},
                              b.dispersion.angle_rad);
        for (const double dh : {-b.heading_error_rad, 0.0, b.heading_error_rad}) {
          const VerifyReport touchdown =
              verify(far, Pose2{p.t + e, p.theta + dh}, far.tolerance() + 2.0 * rounding);
          EXPECT_TRUE(touchdown.safe) << "touchdown " << k << " heading " << dh;
          EXPECT_GE(touchdown.clearance, s.margin - far.tolerance() - 2.0 * rounding);
        }
      }
    }
  }
  EXPECT_GE(alternatives_checked, 6);
}

INSTANTIATE_TEST_SUITE_P(Shifts, FarFromOrigin, ::testing::Values(1e6, -1e6, 1e8, -1e8, 1e9, -1e9));

// verify alone (the CLI's `verify` command): the same pose gives the same answer at the origin
// and at 1e9, to far better than its tolerance.
TEST(FarFromOrigin, VerifyMeasuresTheSameClearanceFarAway) {
  const Scenario base = load_example("paper_map");
  Planner planner(base);
  const SolveResult ref = planner.solve(*base.target, SolveSettings{});
  ASSERT_TRUE(ref.pose.has_value());
  for (const double shift : {1e6, -1e6, 1e8, -1e8, 1e9, -1e9}) {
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
