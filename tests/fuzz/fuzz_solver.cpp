// libFuzzer harness: every method on small random maps built from the input bytes. Invariants
// (the contract of solve.hpp and README "Methods"):
// - a status is one of those the method documents;
// - every returned pose passes verify (true rotation) and lies in the region, and its record's
//   offset is the pose's weighted distance to the target;
// - optimal (exact): bound <= offset <= bound + tolerance;
// - a sweep never beats an optimal bound, and finds no pose where exact proved infeasibility;
// - with a margin, every placed piece keeps the margin from every hazard (Euclidean distance of
//   the polygons, computed here from their edges);
// - with error bounds, every sampled touchdown (positions on the dispersion ellipse and at its
//   centre, headings at both ends of the heading error and at 0) passes verify.

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzz_check.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"

namespace landsite::fuzz {
namespace {

constexpr double kSide = 10.0;

// A convex polygon: the hull of 3..7 points in a disc of radius r about c; nullopt when the
// points are degenerate (the hull has no area).
std::optional<ConvexPolygon> polygon(FuzzedDataProvider& in, Vec2 c, double r) {
  const int n = in.ConsumeIntegralInRange(3, 7);
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    pts.push_back(
        c + Vec2{in.ConsumeFloatingPointInRange(-r, r), in.ConsumeFloatingPointInRange(-r, r)});
  }
  Expected<ConvexPolygon> p = ConvexPolygon::from_points(convex_hull(pts));
  if (!p) return std::nullopt;
  return std::move(*p);
}

Scenario random_map(FuzzedDataProvider& in) {
  Scenario s;
  s.region = {{0.0, 0.0}, {kSide, kSide}};
  const int pieces = in.ConsumeIntegralInRange(1, 2);
  for (int i = 0; i < pieces; ++i) {
    const Vec2 c{in.ConsumeFloatingPointInRange(-0.5, 0.5),
                 in.ConsumeFloatingPointInRange(-0.5, 0.5)};
    if (auto p = polygon(in, c, in.ConsumeFloatingPointInRange(0.05, 1.0))) {
      s.lander.push_back(std::move(*p));
    }
  }
  const int hazards = in.ConsumeIntegralInRange(0, 8);
  for (int k = 0; k < hazards; ++k) {
    // Hazards may cross the region's boundary or cover it.
    const Vec2 c{in.ConsumeFloatingPointInRange(-1.0, kSide + 1.0),
                 in.ConsumeFloatingPointInRange(-1.0, kSide + 1.0)};
    if (auto p = polygon(in, c, in.ConsumeFloatingPointInRange(0.05, 4.0))) {
      s.hazards.push_back(std::move(*p));
    }
  }
  s.weights = {in.ConsumeFloatingPointInRange(0.25, 4.0),
               in.ConsumeFloatingPointInRange(0.25, 4.0)};
  return s;
}

// Distance between two convex polygons that do not overlap: the smallest distance from a
// vertex of one to an edge of the other (0 when they overlap, which verify rules out first).
double polygon_distance(std::span<const Vec2> a, std::span<const Vec2> b) {
  double best = kInf;
  const auto one_way = [&best](std::span<const Vec2> from, std::span<const Vec2> to) {
    for (const Vec2 p : from) {
      for (std::size_t i = 0; i < to.size(); ++i) {
        best = std::min(best, distance_to_segment(to[i], to[(i + 1) % to.size()], p));
      }
    }
  };
  one_way(a, b);
  one_way(b, a);
  return best;
}

void check_margin(const Scenario& s, const Pose2& pose, double margin) {
  for (const ConvexPolygon& piece : s.lander) {
    const ConvexPolygon placed = piece.transformed(pose);
    for (const ConvexPolygon& h : s.hazards) {
      FUZZ_CHECK(polygon_distance(placed.vertices(), h.vertices()) >= margin - s.tolerance());
    }
  }
}

void check_touchdowns(const Scenario& s, const Pose2& pose, const ErrorBounds& bounds) {
  const Dispersion& d = bounds.dispersion;
  const Vec2 u{std::cos(d.angle_rad), std::sin(d.angle_rad)};
  const Vec2 w{-u.y, u.x};
  std::vector<Vec2> offsets{{0.0, 0.0}};
  for (int k = 0; k < 32; ++k) {
    const double t = 2.0 * kPi * k / 32;
    offsets.push_back(u * (d.a * std::cos(t)) + w * (d.b * std::sin(t)));
  }
  for (const Vec2 e : offsets) {
    for (const double turn : {-bounds.heading_error_rad, 0.0, bounds.heading_error_rad}) {
      FUZZ_CHECK(verify(s, Pose2{pose.t + e, pose.theta + turn}).safe);
    }
  }
}

bool documented(Method m, Status st) {
  // README "Methods", column "status it can return".
  switch (m) {
    case Method::kExact:
      return true;  // optimal, feasible, infeasible, no_solution
    case Method::kSweep:
    case Method::kFine:
    case Method::kCoarse:
      return st == Status::kFeasible || st == Status::kNoSolution;
    case Method::kCircle:
      return st == Status::kOptimal || st == Status::kInfeasible || st == Status::kNoSolution;
    case Method::kCount:  // not a method
      return false;
  }
  return false;
}

void check_result(const Scenario& s, Vec2 target, const SolveSettings& settings,
                  const SolveResult& r) {
  FUZZ_CHECK(r.method == settings.method);
  FUZZ_CHECK(documented(r.method, r.status));
  FUZZ_CHECK(r.pose.has_value() == (r.status == Status::kOptimal || r.status == Status::kFeasible));
  const double tol = s.tolerance();
  if (r.pose) {
    const VerifyReport v = verify(s, *r.pose);
    FUZZ_CHECK(v.safe);
    FUZZ_CHECK(v.in_region);
    FUZZ_CHECK(r.clearance >= 0.0);
    FUZZ_CHECK(std::abs(r.offset - weighted_offset(s.weights, r.pose->t, target)) <= tol);
  }
  if (r.status == Status::kOptimal && r.method == Method::kExact) {
    FUZZ_CHECK(r.bound <= r.offset + tol);
    FUZZ_CHECK(r.offset <= r.bound + settings.tolerance_or_default() * s.d_sr() + tol);
  }
}

}  // namespace
}  // namespace landsite::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace landsite;
  FuzzedDataProvider in(data, size);
  Scenario s = fuzz::random_map(in);
  if (!validate(s)) return 0;  // no lander piece survived: not a scenario
  const Vec2 target{in.ConsumeFloatingPointInRange(0.0, fuzz::kSide),
                    in.ConsumeFloatingPointInRange(0.0, fuzz::kSide)};
  constexpr Method kSolved[] = {Method::kExact, Method::kSweep, Method::kFine, Method::kCoarse,
                                Method::kCircle};
  SolveSettings settings;
  settings.method = kSolved[in.ConsumeIntegralInRange(0, 4)];
  constexpr double kMargins[] = {0.0, 0.0, 1e-9, 1e-3, 0.1};
  settings.margin = kMargins[in.ConsumeIntegralInRange(0, 4)];
  // Error bounds on a third of the inputs, from tiny (below the polygon clean-up's tolerance)
  // to large, as with the margins.
  constexpr double kAxes[] = {0.0, 1e-9, 1e-3, 0.1, 0.3};
  constexpr double kTurns[] = {0.0, 1e-6, 0.02, 0.05};
  if (in.ConsumeIntegralInRange(0, 2) == 0) {
    ErrorBounds bounds;
    bounds.dispersion.a = kAxes[in.ConsumeIntegralInRange(0, 4)];
    bounds.dispersion.b = kAxes[in.ConsumeIntegralInRange(0, 4)];
    bounds.dispersion.angle_rad = in.ConsumeFloatingPointInRange(-kPi, kPi);
    bounds.heading_error_rad = kTurns[in.ConsumeIntegralInRange(0, 3)];
    if (bounds.any()) settings.error_bounds = bounds;
  }
  settings.headings = 36;
  settings.miqp_settings().reference_angles = 6;
  // Every run ends: a degenerate map found by the fuzzer must not stall it.
  settings.time_limit_s = 2.0;

  Planner planner(s);
  // Each method gets the options it honours (the option layer refuses the others).
  const SolveResult r = planner.solve(target, settings_for(settings, settings.method));
  fuzz::check_result(s, target, settings, r);
  if (r.pose && settings.margin > 0.0) fuzz::check_margin(s, *r.pose, settings.margin);
  if (r.pose && settings.error_bounds) {
    fuzz::check_touchdowns(s, *r.pose, *settings.error_bounds);
  }
  if (settings.method == Method::kExact &&
      (r.status == Status::kOptimal || r.status == Status::kInfeasible)) {
    const SolveSettings sweep = settings_for(settings, Method::kSweep);
    const SolveResult w = planner.solve(target, sweep);
    fuzz::check_result(s, target, sweep, w);
    if (r.status == Status::kInfeasible) FUZZ_CHECK(!w.pose.has_value());
    if (w.pose) FUZZ_CHECK(w.offset >= r.bound - s.tolerance());
  }
  return 0;
}
