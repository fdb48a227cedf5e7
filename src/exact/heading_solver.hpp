#pragma once
// The exact solver at one heading (docs/certificate.md, section 2): lander piece h overlaps hazard
// k exactly when F lies in the interior of the configuration-space obstacle C_hk(theta) = hazard_k
// (+) (-R(theta) lander_h), a convex polygon; the nearest safe F is the nearest free point of the
// region outside every C_hk.
//
// The same machinery gives the lower bound of the branch and bound over headings
// (docs/certificate.md): for the interval |theta - theta_m| <= w it builds, per C_hk, a convex
// set contained in C_hk(theta) for every theta of the interval (relax_obstacle in the .cpp:
// C_hk(theta_m) eroded by r_h * 2 sin(w / 2), r_h = the largest vertex radius of piece h about
// F, joined with tighter per-vertex erosions of the hazard and points at the feet of the lander's
// edges); the nearest point outside those sets is no farther than the nearest safe F at any
// heading of the interval. The same with the turn taken about another point F + c
// (prepared_bound_about) bounds the interval too, second order where two contacts hold the
// optimum (docs/certificate.md section 3, kinds 2b and 3).

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/hazard_index.hpp"
#include "exact/free_point.hpp"
#include "exact/obstacle_set.hpp"
#include "exact/work_meter.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

class HeadingSolver {
 public:
  /// Both must outlive the solver. Sizes the workspaces for the scenario.
  HeadingSolver(const Scenario& scenario, const HazardIndex& index);

  /// The safe F closest to `target` (weighted norm) at heading theta_rad with W-distance
  /// < limit, or nullopt when there is none. With limit = kInf it searches outward in doubling
  /// radii until it finds one or has covered the whole region (then nullopt proves that no
  /// safe F exists at this heading).
  std::optional<FreePoint> solve(double theta_rad, Vec2 target, double limit = kInf);

  /// A lower bound for the heading interval [theta_m - half_width, theta_m + half_width]: the
  /// point nearest to `target` that lies in the region and outside every relaxed obstacle (a
  /// convex subset of C_hk(theta) for every theta of the interval), free by the same test as
  /// solve() so that the two meet as the interval shrinks (docs/certificate.md section 4). No
  /// pose whose F is W-closer to the target than the returned distance is safe at any heading
  /// of the interval. nullopt: no such point with
  /// W-distance < limit (with limit = kInf: none in the region, a proof that the interval holds
  /// no safe pose). Keep-outs are honoured (eroded by tol only).
  std::optional<FreePoint> interval_bound(double theta_m, double half_width, Vec2 target,
                                          double limit = kInf);

  /// Both bounds of one heading interval share the obstacles at its middle heading: prepare()
  /// lists the C_hk(theta_rad) that can hold points W-closer than `limit` (finite) to the
  /// target, built as the queries need them, then prepared_bound() and prepared_solve() answer
  /// as interval_bound() and solve() would with any limit up to the prepared one.
  void prepare(double theta_rad, Vec2 target, double limit);
  std::optional<FreePoint> prepared_bound(double half_width, double limit);
  std::optional<FreePoint> prepared_solve(double limit);

  /// The interval bound of prepared_bound() with the lander's turn taken about the point
  /// F + centre (surface frame; docs/certificate.md section 3, "Kind 3"): the same proven
  /// lower bound for every centre, second order in the half-width for the contacts whose
  /// normals pass through F + centre. centre = 0 is prepared_bound().
  std::optional<FreePoint> prepared_bound_about(Vec2 centre, double half_width, double limit);

  /// The instantaneous centre of rotation, relative to F, of the two contacts nearest to the
  /// position p among the prepared exact obstacles: the crossing of the two contact normals
  /// (hazard edge against lander vertex, or lander edge against hazard vertex). nullopt when
  /// fewer than two obstacles are near p or their normals are nearly parallel. A heuristic
  /// choice for prepared_bound_about(), which is a valid bound for any centre.
  [[nodiscard]] std::optional<Vec2> contact_centre(Vec2 p) const;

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
  void set_keep_outs(std::span<const ConvexPolygon> keep_outs) noexcept { keep_outs_ = keep_outs; }

  /// The exact obstacles built at the prepared heading so far: only those whose box holds a
  /// point that a query asked about (docs/certificate.md section 4, "Lazy relaxation").
  [[nodiscard]] const ObstacleSet& obstacles() const noexcept { return obstacles_; }
  /// The relaxed obstacles of the last interval bound (for tests): only those the bound needed
  /// (docs/certificate.md section 4, "Lazy relaxation"), or all of them after relax_prepared().
  [[nodiscard]] const ObstacleSet& bound_obstacles() const noexcept { return eroded_; }
  /// Relaxes every prepared obstacle for the interval of that half-width, the lander turning
  /// about F + centre, into bound_obstacles() (for tests and pictures).
  void relax_prepared(double half_width, Vec2 centre);

  /// Builds C_hk(theta) for the hazards whose boxes meet `query_box` into `out`, all of them at
  /// once (for tests and pictures; the solves build theirs lazily); the tag of C_hk is
  /// h * hazard_count + k. Obstacles whose box is at W-distance >= limit from target are
  /// skipped. Keep-outs come first, tagged kKeepOutTag + their index. Once stopped(), `out` is
  /// incomplete. What was prepared is lost: prepare() again before the prepared calls.
  void build_obstacles(double theta_rad, const Box2& query_box, Vec2 target, double limit,
                       ObstacleSet& out);

  /// The box around target that holds every hazard able to block a point within W-distance
  /// `limit`: target +/- (limit / sqrt(q) + lander radius).
  [[nodiscard]] Box2 reach_box(Vec2 target, double limit) const noexcept;

  /// Largest vertex radius of lander piece h about F (the r_h of the interval bound).
  [[nodiscard]] double piece_radius(std::size_t h) const noexcept { return piece_radius_[h]; }

  /// Hazards with more vertices skip the per-point membership test of the interval bound's
  /// per-vertex erosion (kind 2, docs/certificate.md section 3), which is quadratic in them.
  static constexpr std::size_t kMaxTestedVertices = 64;

  /// Declares every hazard k of the scenario to be base[k] (+) growth (a convex CCW polygon
  /// about the origin, the same for every hazard), as the conservative hazards of a dispersion
  /// ellipse are (docs/certificate.md section 8.1). The interval bound then relaxes
  /// base[k] (+) A(theta), whose few vertices keep its per-vertex points complete, and adds the
  /// growth to the result; the exact obstacles stay those of the scenario's hazards.
  void set_hazard_growth(std::vector<ConvexPolygon> base, std::vector<Vec2> growth);

  /// Tags of keep-out obstacles start here (hazard tags are below piece_count * hazard_count).
  static constexpr std::uint32_t kKeepOutTag = 0xF0000000u;

 private:
  // A (piece, hazard) pair within the limit whose obstacle is not built yet, and its box.
  struct PendingPair {
    std::uint32_t h, k;
    Box2 box;
  };
  void reserve_workspaces(std::size_t largest_obstacle);
  // Rotates the pieces to theta_rad and lists in pending_ the pairs of build_obstacles(); the
  // keep-outs go to `out` at once.
  void collect_pairs(double theta_rad, const Box2& query_box, Vec2 target, double limit,
                     ObstacleSet& out);
  void append_obstacle(const PendingPair& pair, ObstacleSet& out);
  // Builds into obstacles_ every pending pair whose box holds p deeper than `depth`; true when
  // one of them holds p deeper than `depth`.
  bool build_holding(Vec2 p, double depth);
  // The relaxation of the prepared obstacles (built at the heading of rotated_) for the
  // interval bound of half-width w, in two steps: what one bound shares (the kind-2b points,
  // the growth to add), then obstacle i of obstacles_, appended to eroded_ (keep-outs eroded by
  // `extra`, C_hk as in relax_obstacle).
  void begin_relaxation(double half_width, double extra, Vec2 centre);
  void relax_one(std::size_t i, double half_width, double extra, Vec2 centre);
  // The nearest free point outside the relaxations of the prepared obstacles, relaxing only
  // those that can hold it (the .cpp file; docs/certificate.md section 4).
  std::optional<FreePoint> relaxed_free_point(double half_width, Vec2 centre, double limit,
                                              Vec2 sweep, double grow);
  // Fills foot_ with the kind-2b point of every lander edge for the interval bound about to
  // relax the obstacles (edge_foot_point in the .cpp; nullopt where there is none).
  void find_foot_points(double half_width, double margin, Vec2 centre);
  // Appends to `to` a convex subset of every C_hk(theta), |theta - theta_m| <= w (see the
  // comment in the .cpp file); `exact` is C_hk(theta_m), A = rotated_[h]. The lander turns
  // about F + centre, and the set is a subset of C_hk(theta) + R(theta - theta_m) centre - centre.
  void relax_obstacle(std::span<const Vec2> exact, std::span<const Vec2> exact_normals,
                      std::size_t h, std::size_t k, std::uint32_t tag, double half_width,
                      double extra, Vec2 centre, ObstacleSet& to);
  // Appends base_hazards_[k] (+) rotated_[h] to `out` (set_hazard_growth).
  void add_base_obstacle(std::size_t h, std::size_t k, ObstacleSet& out);
  // Appends the convex hull of `points` (reordered) as a relaxed obstacle, unless it has (near)
  // zero area.
  void commit_hull(std::span<Vec2> points, std::uint32_t tag, ObstacleSet& to);
  // Appends the relaxed obstacle `relaxed` (convex, CCW), plus the hazard growth if any.
  void commit_relaxed(std::span<const Vec2> relaxed, std::uint32_t tag, ObstacleSet& to);
  // Room for every hazard's vertex gaps, none found yet; vertex_gaps(k) finds hazard k's the
  // first time it is asked (the .cpp file).
  void reset_vertex_gaps(std::span<const ConvexPolygon> hazards);
  const double* vertex_gaps(std::size_t k);
  void set_coarse_growth();
  // half_width < 0: the exact per-heading solve; >= 0: the interval bound.
  std::optional<FreePoint> solve_within(double theta_rad, double half_width, Vec2 target,
                                        double limit);
  std::optional<FreePoint> search(double theta_rad, double half_width, Vec2 target, double limit);
  // The nearest free point to the target (or to the segment target +/- sweep), in the region
  // grown by `grow` in each axis.
  std::optional<FreePoint> free_point(const ObstacleSet& obstacles, Vec2 target, double limit,
                                      Vec2 sweep = {0.0, 0.0}, double grow = 0.0);

  const Scenario& scenario_;
  const HazardIndex& index_;
  double lander_radius_;
  std::vector<double> piece_radius_;
  std::vector<double> piece_lipschitz_;     // per piece: Lipschitz constant of its support function
  std::vector<std::vector<Vec2>> rotated_;  // -R(theta) lander_h, per piece
  std::vector<std::vector<Vec2>> rotated_normals_;  // its outward unit normals
  std::vector<Box2> piece_box_;                     // bounding box of rotated_[h]
  std::vector<std::uint32_t> near_;
  std::vector<Vec2> clip_;                   // erosion scratch
  std::vector<double> vertex_gap_;           // per hazard vertex: room to its non-adjacent edges
  std::vector<std::size_t> gap_begin_;       // hazard k's first entry in vertex_gap_
  std::vector<unsigned char> gap_ready_;     // hazard k's entries found (vertex_gaps)
  std::vector<Vec2> points_;                 // of the relaxed obstacle, before the hull
  std::vector<std::optional<Vec2>> foot_;    // kind-2b point per lander edge (find_foot_points)
  std::vector<std::size_t> foot_begin_;      // piece h's first entry in foot_
  std::vector<double> foot_offset_;          // find_foot_points' scratch: one piece's edge offsets
  std::vector<ConvexPolygon> base_hazards_;  // set_hazard_growth: hazard k is base (+) growth
  std::vector<Vec2> growth_;
  std::vector<Vec2> growth_normals_;
  // Every other vertex of growth_, inside it, for the bounds of wide intervals (set_hazard_growth,
  // docs/certificate.md 8.1): used when the interval is at least coarse_min_width_ wide.
  std::vector<Vec2> coarse_growth_;
  std::vector<Vec2> coarse_growth_normals_;
  double coarse_min_width_ = kInf;
  bool coarse_now_ = false;     // begin_relaxation: this bound adds coarse_growth_
  ObstacleSet base_obstacles_;  // base hazard (+) A(theta_m), built as obstacles_ are relaxed
  static constexpr std::uint32_t kNoBase = 0xFFFFFFFFu;
  std::vector<std::uint32_t> base_slot_;     // per obstacle of obstacles_: its base, or kNoBase
  std::vector<unsigned char> relaxed_mark_;  // relaxed_free_point: obstacle i relaxed already
  std::vector<Vec2> relaxed_;                // hull of the relaxed base obstacle
  std::vector<Vec2> relaxed_normals_;        // commit_relaxed's scratch
  std::span<const ConvexPolygon> keep_outs_;
  ObstacleSet obstacles_;             // exact, at the prepared heading: those built so far
  std::vector<PendingPair> pending_;  // the rest
  ObstacleSet eroded_;                // the interval bound's
  Vec2 prepared_target_;
  double bound_slack_ = 0.0;
  FreePointWorkspace free_ws_;
  WorkMeter meter_;
};

}  // namespace landsite
