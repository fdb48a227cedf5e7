#pragma once
// The interval bound with the lander's turn taken about another point F + c (docs/certificate.md
// section 3, "Kind 3"): the same proven lower bound for every c, second order in the half-width
// for the two contacts whose normals pass through F + c. contact_centre() chooses c, a heuristic
// on which no part of the proof depends; TurnAboutCentre is what the bound then searches with.

#include <optional>

#include "exact/obstacle_cache.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

/// With the lander turning about F + c, the pose (F, theta_m + delta) places every piece where
/// (G, theta_m + delta) turned about G + c does, G = F + u(delta), u(delta) = R(delta) c - c.
/// So the bound searches for G: outside the relaxed obstacles about c, in the region grown by
/// `grow` (|u| <= |c| 2 sin(w / 2)), nearest to the segment target +/- `sweep` (the points
/// L + u(delta) lie on an arc within |c| (1 - cos w) of it), and takes `sag`
/// (sqrt(max q) |c| (1 - cos w)) off the distance it finds.
struct TurnAboutCentre {
  Vec2 centre;  ///< c, relative to F (0: the plain bound about F, no sweep, growth or sag)
  Vec2 sweep;   ///< half of the target segment: sin(w) perp(c)
  double grow = 0.0;
  double sag = 0.0;

  /// The search about F + centre for the interval of half-width w (at most pi).
  static TurnAboutCentre about(Vec2 centre, double w, Vec2 weights) noexcept;
};

/// The instantaneous centre of rotation, relative to F, of the two contacts nearest to the
/// position p among the cache's built exact obstacles: the crossing of the two contact normals
/// (hazard edge against lander vertex, or lander edge against hazard vertex). nullopt when fewer
/// than two obstacles are near p or their normals are nearly parallel.
std::optional<Vec2> contact_centre(const Scenario& scenario, const ObstacleCache& cache, Vec2 p);

}  // namespace landsite
