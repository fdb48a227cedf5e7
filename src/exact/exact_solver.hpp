#pragma once
// Method "exact": the certified global optimum over every heading (docs/certificate.md).
//
//   minimise    |F - L|_W = sqrt(qx (Fx - Lx)^2 + qy (Fy - Ly)^2)
//   over        F in the region, theta in (-pi, pi]
//   subject to  no lander piece h, placed at (F, theta), overlaps a hazard k
//
// Branch and bound on heading intervals I = [theta_m - w, theta_m + w]:
//   U(I) = the exact nearest safe F at theta_m (PreparedHeading::solve): an upper bound
//          on the optimum and, when it improves, the incumbent `best`;
//   B(I) = the nearest F outside every C_hk(theta_m) eroded by r_h 2 sin(w / 2)
//          (PreparedHeading::bound, with the tighter per-vertex and per-edge sets of
//          docs/certificate.md section 3), and the larger of that and the same bound with the
//          turn taken about the two contacts' instantaneous centre (bound_about, kind 3):
//          no pose with theta in I is closer (the proof is in docs/certificate.md).
// Best first on B: the interval with the lowest bound is split in two halves until
// best - min B <= tolerance x D_sr (status optimal, `bound` = min B), or every interval is
// proven empty (infeasible), or the time limit stops the search (the incumbent as feasible,
// with the bound reached so far).
//
// The deadline is read between intervals and, through the heading solver's work meter, inside
// each interval's obstacle build, relaxation and nearest-point searches (docs/certificate.md
// section 4, "Time limit"): an interval that the deadline interrupts stays open with the bound
// proven before it (its parent's, or its own relaxed bound once that was complete). The search
// stops early by the time of the last final verify, which must follow it.
//
// Both bounds of an interval are searched only within a reach around the target that starts
// at about the lander's size and doubles when an interval's bound stops at it (such a bound,
// the reach itself, is valid but truncated: the interval is searched again, farther, when it
// comes first in the queue). So the work of a solve follows the hazards near the target, and
// the whole region is searched only to prove that an interval holds no safe pose.
//
// A lander invariant under rotation by 2 pi / m (exact/symmetry.hpp) is searched over one period
// of headings, [-pi / m, pi / m), its bounds eroded by m times the symmetry mismatch more.
//
// Keep-outs (SolveContext, the Planner's ranked alternatives) are more configuration-space
// obstacles for F at every heading, so the answer is the certified optimum among poses whose F
// lies outside them.

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/solver.hpp"
#include "exact/heading_solver.hpp"
#include "exact/symmetry.hpp"

namespace landsite {

class ExactSolver final : public Solver {
 public:
  /// The interval bound relaxes the base hazards of a grown map and adds the growth
  /// (`in.growth`, docs/certificate.md section 8.1; HeadingSolver::set_hazard_growth).
  explicit ExactSolver(const SolverInputs& in);

  /// The work that the last solve's per-interval loops counted (work_meter.hpp), for tests that
  /// count work instead of time.
  [[nodiscard]] std::int64_t last_work() const noexcept { return heading_.meter().work(); }

  /// The lander's rotational symmetry found at construction.
  [[nodiscard]] const LanderSymmetry& symmetry() const noexcept { return symmetry_; }

  /// Root intervals: the circle of headings is first cut into this many equal intervals (a
  /// symmetric lander's period into this many / m, at least 2).
  static constexpr int kRootIntervals = 16;

 private:
  using Clock = std::chrono::steady_clock;

  /// The certified nearest safe pose to `target` over every heading, F outside the keep-outs
  /// of `ctx`, within the tolerance of `settings` and by the deadline of `ctx`.
  SolveResult solve_target(Vec2 target, const SolveSettings& settings,
                           const SolveContext& ctx) override;

  struct Node {
    double lower;       // B(I), a proven lower bound for the interval
    double theta_m;     // middle heading, radians
    double half_width;  // w, radians
    int depth;
    bool truncated;  // `lower` is the search reach, not B(I): search farther before splitting
  };

  // What one branch and bound found.
  struct Outcome {
    SolveResult best;           // pose, offset (and, once verified, clearance) of the incumbent
    double bound = kInf;        // proven lower bound on the optimum
    bool timed_out = false;     // stopped by the time limit
    bool unresolved = false;    // intervals left at the resolution limit
    std::int64_t nodes = 0;     // interval evaluations
    std::int64_t rejected = 0;  // incumbent candidates that a safety check refused
    int depth = 0;              // deepest interval
  };

  // One certified search, its answer passed through the full verify; when verify refuses it
  // (never expected) the search is repeated with verify on every incumbent.
  void search(Vec2 target, const Deadline& deadline, Outcome& out);
  void branch_and_bound(Vec2 target, const Deadline& deadline, Outcome& out);
  // Bounds the interval (searching within a reach grown from parent_lower) and keeps it open
  // in the heap unless it is pruned. False when the deadline stopped it: the interval is then
  // left open in stopped_min_ with the bound proven before the stop.
  bool evaluate(const Node& node, double parent_lower, Vec2 target, Outcome& out);
  // Records an interval that the deadline interrupted, with a bound proven for it.
  bool leave_open(double lower) noexcept;
  // Makes (found, theta_m) the incumbent when it is closer and passes the safety check.
  void improve(const std::optional<FreePoint>& found, double theta_m, Outcome& out);
  // The safety check of an incumbent during the search: the separating-axis test of verify,
  // against the hazards that the index finds near the placed lander (verify itself scans the
  // whole map, too slow to run at every improvement on a large map). The final answer still
  // goes through the full, independent verify.
  bool locally_safe(const Pose2& pose);

  const Scenario& scenario_;
  const HazardIndex& index_;
  HeadingSolver heading_;
  LanderSymmetry symmetry_;
  double first_reach_;         // W-radius of the first search around a target
  bool full_verify_ = false;   // verify every incumbent (after the final verify refused one)
  double tol_abs_ = 0.0;       // tolerance x D_sr of the running search
  double cover_ = kInf;        // W-reach that covers the whole region from the target
  double pruned_min_ = kInf;   // smallest bound of a discarded interval
  double stopped_min_ = kInf;  // smallest bound of an interval that the deadline interrupted
  // What the recent final verifies took (updated_reserve): the search stops that much before
  // the deadline, so that the verify of its answer still ends by it (on a map of 12,000
  // hazards, about 0.35 ms).
  Clock::duration verify_cost_{};
  std::vector<Node> heap_;
  std::vector<ConvexPolygon> keep_outs_;   // the polygons of the running solve's keep-outs
  std::vector<std::uint32_t> near_;        // hazards near a placed lander
  std::vector<std::vector<Vec2>> placed_;  // lander piece h at the checked pose
  std::vector<std::vector<Vec2>> placed_normals_;
};

}  // namespace landsite
