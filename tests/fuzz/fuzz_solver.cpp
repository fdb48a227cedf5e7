// libFuzzer harness: every method on small random maps built from the input bytes. Invariants
// (the contract of solve.hpp and README "Methods"):
// - a status is one of those the method documents;
// - every returned pose passes verify (true rotation) and lies in the region, and its record's
//   offset is the pose's weighted distance to the target;
// - optimal (exact): bound <= offset <= bound + tolerance;
// - a sweep never beats an optimal bound, and finds no pose where exact proved infeasibility.

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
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
  if (validate(s)) return 0;  // no lander piece survived: not a scenario
  const Vec2 target{in.ConsumeFloatingPointInRange(0.0, fuzz::kSide),
                    in.ConsumeFloatingPointInRange(0.0, fuzz::kSide)};
  constexpr Method kSolved[] = {Method::kExact, Method::kSweep, Method::kFine, Method::kCoarse,
                                Method::kCircle};
  SolveSettings settings;
  settings.method = kSolved[in.ConsumeIntegralInRange(0, 4)];
  constexpr double kMargins[] = {0.0, 0.0, 1e-9, 1e-3, 0.1};
  settings.margin = kMargins[in.ConsumeIntegralInRange(0, 4)];
  settings.headings = 36;
  settings.miqp_settings().reference_angles = 6;
  // Every run ends: a degenerate map found by the fuzzer must not stall it.
  settings.time_limit_s = 2.0;

  Planner planner(s);
  // Each method gets the options it honours (the option layer refuses the others).
  const SolveResult r = planner.solve(target, settings_for(settings, settings.method));
  fuzz::check_result(s, target, settings, r);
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
