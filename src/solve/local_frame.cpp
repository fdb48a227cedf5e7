#include "solve/local_frame.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "landsite/verify.hpp"

namespace landsite {
namespace {

double half_ulp(double x) noexcept {
  const double a = std::abs(x);
  return 0.5 * (std::nextafter(a, std::numeric_limits<double>::infinity()) - a);
}

// verify at the local image of a map pose; with the tolerance widened by the pose's own
// rounding when the plain tolerance refuses it. Returns the tolerance that passed, or NaN.
double verified_tolerance(const Scenario& local, const Pose2& local_pose, double rounding,
                          VerifyReport& report) {
  const double tol = local.tolerance();
  for (const double t : {tol, tol + 2.0 * rounding}) {
    report = verify(local, local_pose, t);
    if (report.safe && report.in_region) return t;
    if (!(rounding > 0.0)) break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double coordinate_rounding(Vec2 p) noexcept { return std::hypot(half_ulp(p.x), half_ulp(p.y)); }

LocalFrame::LocalFrame(const Scenario& map) {
  const Vec2 centre = (map.region.min + map.region.max) * 0.5;
  // Within D_sr of the origin the map's coordinates are no larger than the region's own
  // size: moving would not make them smaller, and keeping the frame keeps every answer there
  // bit for bit.
  if (norm(centre) > map.d_sr()) origin_ = centre;
}

Scenario LocalFrame::to_local(const Scenario& map) const {
  Scenario local = map;
  if (!moved()) return local;
  local.region = {map.region.min - origin_, map.region.max - origin_};
  // A translation at heading 0 rotates by the exact identity (cos 0 = 1, sin 0 = 0): each
  // coordinate changes by one correctly rounded subtraction, exact near the origin (Sterbenz)
  // and otherwise within half an ulp of the local coordinate.
  for (ConvexPolygon& hazard : local.hazards) hazard = to_local(hazard);
  if (map.target) local.target = *map.target - origin_;
  return local;
}

ConvexPolygon LocalFrame::to_local(const ConvexPolygon& polygon) const {
  if (!moved()) return polygon;
  return polygon.transformed(Pose2{-origin_, 0.0});
}

SolveResult LocalFrame::to_map(SolveResult r, const Scenario& local, Vec2 target,
                               const SolveSettings& settings) const {
  r.target = target;
  if (!moved()) return r;
  const double d_sr = local.d_sr();
  double widest = local.tolerance();
  // Back in map coordinates each pose rounds to the map's grid; its local image F - origin is
  // then the exact pose that the map coordinates describe (Sterbenz, or within half an ulp of
  // the local coordinate), and verify on the local scenario checks it without the cancellation
  // that large coordinates cause.
  const auto to_map_pose = [&](const Pose2& p, double& offset, double& clearance) {
    const Pose2 moved{p.t + origin_, p.theta};
    VerifyReport report;
    const double tol = verified_tolerance(local, Pose2{moved.t - origin_, moved.theta},
                                          coordinate_rounding(moved.t), report);
    if (std::isnan(tol)) return std::optional<Pose2>{};
    widest = std::max(widest, tol);
    offset = weighted_offset(local.weights, moved.t, target);
    clearance = report.clearance;
    return std::optional<Pose2>{moved};
  };
  if (r.pose) {
    r.pose = to_map_pose(*r.pose, r.offset, r.clearance);
    if (!r.pose) {
      // Rounding to the map's coordinates broke a verified pose (never expected): no claim.
      r.status = Status::kNoSolution;
      r.offset = r.offset_pct = r.clearance = kInf;
      r.alternatives.clear();
    } else {
      r.offset_pct = 100.0 * r.offset / d_sr;
    }
  }
  std::vector<Alternative> kept;
  for (Alternative& a : r.alternatives) {
    if (auto p = to_map_pose(a.pose, a.offset, a.clearance)) {
      a.pose = *p;
      kept.push_back(a);
    }
  }
  r.alternatives = std::move(kept);
  if (widest > local.tolerance()) r.set_counter("verify_tolerance", widest);
  // The bound is the local one (offsets do not change under translation); the rounding of the
  // pose may widen the gap beyond the requested tolerance: say by how much.
  if (r.status == Status::kOptimal && r.offset > r.bound + settings.tolerance_or_default() * d_sr) {
    r.set_counter("gap_tolerance", (r.offset - r.bound) / d_sr);
  }
  return r;
}

}  // namespace landsite
