// The independent exact safety check (docs/design.md "Invariants"). It places the true, rotated
// lander pieces and tests them against every hazard with SAT; it deliberately uses no spatial index
// and no configuration-space obstacle, so that it shares no failure mode with the solvers.

#include "landsite/verify.hpp"

#include <algorithm>
#include <cmath>

namespace landsite {

VerifyReport verify(const Scenario& scenario, const Pose2& pose, double tol) {
  if (tol < 0.0) tol = scenario.tolerance();
  VerifyReport report;
  report.in_region = scenario.region.contains(pose.t, tol);
  // The test runs in the frame centred on F: far from the origin (a projected map in millions
  // of metres) the dot products of map coordinates would cancel by more than tol. Moving a
  // hazard vertex by -F is one correctly rounded subtraction (exact near F, by Sterbenz), and
  // the piece is rotated about the origin only (docs/certificate.md section 6).
  const Pose2 about_origin{{0.0, 0.0}, pose.theta};
  const Pose2 shift{-pose.t, 0.0};  // rotation by exactly the identity (cos 0 = 1, sin 0 = 0)
  // The placed piece's and the moved hazard's storage is kept per thread, so that the check
  // that ends every solve allocates nothing once warm (docs/design.md "Invariants").
  thread_local ConvexPolygon placed;
  thread_local ConvexPolygon hazard;
  for (std::size_t h = 0; h < scenario.lander.size(); ++h) {
    scenario.lander[h].transform_into(about_origin, placed);
    for (std::size_t k = 0; k < scenario.hazards.size(); ++k) {
      // A hazard whose box is farther than the clearance so far cannot lower it and cannot
      // overlap (the box gap is a lower bound on the distance).
      const Box2& a = placed.bbox();
      const Box2& map_box = scenario.hazards[k].bbox();
      const Box2 b{map_box.min - pose.t, map_box.max - pose.t};
      const double gap_x = std::max({0.0, b.min.x - a.max.x, a.min.x - b.max.x});
      const double gap_y = std::max({0.0, b.min.y - a.max.y, a.min.y - b.max.y});
      const double reach = std::max(report.clearance, 0.0);
      if (gap_x > reach || gap_y > reach || std::hypot(gap_x, gap_y) > reach) continue;
      scenario.hazards[k].transform_into(shift, hazard);
      const double d = signed_distance(placed, hazard);
      if (d < -tol) report.overlaps.push_back({h, k, -d});
      if (d < report.clearance) {
        report.clearance = d;
        report.nearest_piece = h;
        report.nearest_hazard = k;
      }
    }
  }
  report.safe = report.overlaps.empty();
  // Touching within the tolerance is contact, not overlap: report it as zero clearance.
  if (report.safe && report.clearance < 0.0) report.clearance = 0.0;
  return report;
}

}  // namespace landsite
