#pragma once
// The exact solver at one heading (docs/certificate.md, section 2): lander piece h overlaps hazard
// k exactly when F lies in the interior of the configuration-space obstacle C_hk(theta) = hazard_k
// (+) (-R(theta) lander_h), a convex polygon; the nearest safe F is the nearest free point of the
// region outside every C_hk.
//
// The same machinery gives the lower bound of the branch and bound over headings
// (docs/certificate.md sections 3 and 4): for the interval |theta - theta_m| <= w it relaxes each
// C_hk into a convex set contained in C_hk(theta) for every theta of the interval
// (exact/interval_relaxation.hpp); the nearest point outside those sets is no farther than the
// nearest safe F at any heading of the interval. The same with the turn taken about another
// point F + c (exact/contact_centre.hpp) bounds the interval too, second order where two contacts
// hold the optimum (section 3, kinds 2b and 3).
//
// HeadingSolver is the front of those parts: the obstacles at one heading, built lazily
// (exact/obstacle_cache.hpp), their relaxation, the hazard growth of robust and margin solves
// (exact/hazard_growth.hpp) and the nearest-free-point queries. Both bounds and the exact solve
// of one interval share the obstacles at its middle heading: prepare() returns them as a
// PreparedHeading, whose methods answer from them.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/hazard_index.hpp"
#include "exact/contact_centre.hpp"
#include "exact/free_point.hpp"
#include "exact/hazard_growth.hpp"
#include "exact/interval_relaxation.hpp"
#include "exact/obstacle_cache.hpp"
#include "exact/obstacle_set.hpp"
#include "exact/work_meter.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

class HeadingSolver;

/// The obstacles at one heading, listed for the points W-closer than a limit to a target (the
/// arguments of HeadingSolver::prepare()), and the queries that share them. Valid until the next
/// prepare(), solve(), interval_bound() or build_obstacles() of its solver; each query answers
/// as HeadingSolver::interval_bound() or solve() would with any limit up to the prepared one.
class PreparedHeading {
 public:
  /// The lower bound of the interval of that half-width about the prepared heading: the point
  /// nearest to the target that lies in the region and outside every relaxed obstacle, free by
  /// the same test as solve() so that the two meet as the interval shrinks (docs/certificate.md
  /// section 4). No pose whose F is W-closer to the target is safe at any heading of the
  /// interval. nullopt: no such point with W-distance < limit.
  std::optional<FreePoint> bound(double half_width, double limit);
  /// The same bound with the lander's turn taken about the point F + centre (docs/certificate.md
  /// section 3, "Kind 3"): proven for every centre, second order in the half-width for the
  /// contacts whose normals pass through F + centre. centre = 0 is bound().
  std::optional<FreePoint> bound_about(Vec2 centre, double half_width, double limit);
  /// The safe F nearest to the target at the prepared heading with W-distance < limit.
  std::optional<FreePoint> solve(double limit);
  /// A centre for bound_about(): the instantaneous centre of rotation, relative to F, of the two
  /// contacts nearest to p among the exact obstacles built so far (contact_centre()).
  [[nodiscard]] std::optional<Vec2> contact_centre(Vec2 p) const;

  /// The exact obstacles built so far: only those whose box holds a point that a query asked
  /// about (docs/certificate.md section 4, "Lazy relaxation").
  [[nodiscard]] const ObstacleSet& obstacles() const noexcept;
  /// The relaxed obstacles of the last bound (for tests): only those the bound needed, or all of
  /// them after relax_all().
  [[nodiscard]] const ObstacleSet& bound_obstacles() const noexcept;
  /// Builds and relaxes every listed obstacle for the interval of that half-width, the lander
  /// turning about F + centre, into bound_obstacles() (for tests and pictures).
  void relax_all(double half_width, Vec2 centre);

 private:
  friend class HeadingSolver;
  PreparedHeading(HeadingSolver& solver, Vec2 target) noexcept
      : solver_(&solver), target_(target) {}
  // The nearest point outside the relaxed obstacles of the interval, relaxing only those that
  // can hold it (docs/certificate.md section 4, "Lazy relaxation").
  std::optional<FreePoint> relaxed_free_point(double half_width, const TurnAboutCentre& turn,
                                              double limit);
  // Relaxes obstacle i; true when its relaxation holds p deeper than `depth`.
  bool relax_holding(std::size_t i, Vec2 p, double depth);

  HeadingSolver* solver_;
  Vec2 target_;
};

class HeadingSolver {
 public:
  /// Both must outlive the solver. Sizes the workspaces for the scenario.
  HeadingSolver(const Scenario& scenario, const HazardIndex& index);
  // Its parts refer to its meter and to each other.
  HeadingSolver(const HeadingSolver&) = delete;
  HeadingSolver& operator=(const HeadingSolver&) = delete;

  /// The safe F closest to `target` (weighted norm) at heading theta_rad with W-distance
  /// < limit, or nullopt when there is none. With limit = kInf it searches outward in doubling
  /// radii until it finds one or has covered the whole region (then nullopt proves that no
  /// safe F exists at this heading).
  std::optional<FreePoint> solve(double theta_rad, Vec2 target, double limit = kInf);

  /// PreparedHeading::bound() for the interval [theta_m - half_width, theta_m + half_width];
  /// with limit = kInf it searches outward as solve() does, and nullopt proves that the interval
  /// holds no safe pose. Keep-outs are honoured (eroded by tol only).
  std::optional<FreePoint> interval_bound(double theta_m, double half_width, Vec2 target,
                                          double limit = kInf);

  /// Lists the C_hk(theta_rad) that can hold points W-closer than `limit` (finite) to the
  /// target, to be built as the queries of the returned PreparedHeading need them.
  [[nodiscard]] PreparedHeading prepare(double theta_rad, Vec2 target, double limit);

  /// Every later call stops at `deadline` (docs/certificate.md section 4, "Time limit"): the
  /// loops that build, relax and search the obstacles count their work and read the clock once
  /// per WorkMeter::kWorkPerClockRead units. Once stopped() the answers of the stopped call and
  /// of every later one (nullopt at once) prove nothing, until the next set_deadline(). By
  /// default there is no deadline.
  void set_deadline(const Deadline& deadline) noexcept { meter_.start(deadline); }
  /// True once the deadline of set_deadline() stopped a call.
  [[nodiscard]] bool stopped() const noexcept { return meter_.expired(); }
  /// The work counted since set_deadline() (for tests that count work instead of time).
  [[nodiscard]] const WorkMeter& meter() const noexcept { return meter_; }

  /// Extra erosion of the interval bound's obstacles (a length >= 0; default 0), for callers
  /// whose relaxation needs it (the symmetry mismatch of the lander).
  void set_bound_slack(double slack) noexcept { bound_slack_ = slack; }
  /// Extra convex regions that F must stay out of (the keep-out polygons of ranked
  /// alternatives), in the surface frame; the span must outlive its use. Empty by default.
  void set_keep_outs(std::span<const ConvexPolygon> keep_outs) noexcept {
    cache_.set_keep_outs(keep_outs);
  }
  /// Declares every hazard k of the scenario to be base[k] (+) growth (exact/hazard_growth.hpp,
  /// docs/certificate.md section 8.1).
  void set_hazard_growth(std::vector<ConvexPolygon> base, std::vector<Vec2> growth);

  /// Builds C_hk(theta) for the hazards whose boxes meet `query_box` into `out`, all of them at
  /// once (for tests and pictures; the solves build theirs lazily); the tag of C_hk is
  /// h * hazard_count + k. Obstacles whose box is at W-distance >= limit from target are
  /// skipped. Keep-outs come first, tagged ObstacleCache::kKeepOutTag + their index. Once
  /// stopped(), `out` is incomplete.
  void build_obstacles(double theta_rad, const Box2& query_box, Vec2 target, double limit,
                       ObstacleSet& out) {
    cache_.build_into(theta_rad, query_box, target, limit, out);
  }
  /// The box around target that holds every hazard able to block a point within W-distance
  /// `limit`: target +/- (limit / sqrt(q) + lander radius).
  [[nodiscard]] Box2 reach_box(Vec2 target, double limit) const noexcept {
    return cache_.reach_box(target, limit);
  }

 private:
  friend class PreparedHeading;
  void reserve_workspaces(std::size_t largest_obstacle);
  // half_width < 0: the exact per-heading solve; >= 0: the interval bound.
  std::optional<FreePoint> search(double theta_rad, double half_width, Vec2 target, double limit);
  std::optional<FreePoint> solve_within(double theta_rad, double half_width, Vec2 target,
                                        double limit);
  // The nearest free point to the target (or to the segment target +/- sweep), in the region
  // grown by `grow` in each axis.
  std::optional<FreePoint> free_point(const ObstacleSet& obstacles, Vec2 target, double limit,
                                      Vec2 sweep = {0.0, 0.0}, double grow = 0.0);

  const Scenario& scenario_;
  WorkMeter meter_;  // before the parts that count their work with it
  ObstacleCache cache_;
  HazardGrowth growth_;
  IntervalRelaxation relaxation_;
  std::vector<unsigned char> relaxed_mark_;  // relaxed_free_point: obstacle i relaxed already
  double bound_slack_ = 0.0;
  FreePointWorkspace free_ws_;
};

}  // namespace landsite
