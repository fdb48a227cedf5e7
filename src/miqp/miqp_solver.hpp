#pragma once
// Methods "fine" and "coarse": the paper's MIQP (formulation.hpp) solved by Alg. 3
// (branch_and_bound.hpp) at each reference angle theta_R/S = 0, 360/N, ... degrees; the lowest
// cost wins (Sec. II.C, Sec. IV: 18 x 20 degrees).
//
// Never an unsafe answer: the linearised rotation of Eq. 6 can leave an overlap at the true
// rotation, so the winning pose goes through verify; if it overlaps it is repaired, re-solved
// with the exact geometry at the heading found (HeadingSolver: the nearest safe F at that
// heading), and the next-cheapest reference angle is tried while it could still be closer.
// Status `feasible` for a safe pose (a limited B&B proves nothing), `no_solution` when no
// reference angle reached a full-depth leaf within the budget (the paper's "failure to return a
// solution").
//
// Record fields (SolveResult counters): reference_angle (degrees, of the returned pose), nodes
// (node QPs visited, all reference angles), qp_solves (those that needed the active-set solver:
// the others were settled by the warm start), depth (levels of the tree = lander pieces x
// hazards in the MIQP), repaired (1 when the returned pose came from the repair), and
// linearised_clearance (clearance of the MIQP's own pose at the true rotation; negative when it
// overlapped).

#include <cstdint>
#include <span>
#include <vector>

#include "core/solver.hpp"
#include "exact/heading_solver.hpp"
#include "miqp/branch_and_bound.hpp"
#include "miqp/formulation.hpp"

namespace landsite {

/// Set up once per scenario (Alg. 1 and the workspaces); solve many targets. Not thread-safe.
class MiqpSolver final : public Solver {
 public:
  /// Runs Alg. 1 once.
  explicit MiqpSolver(const SolverInputs& in);

  /// The Alg. 2 options that `solve` uses at one reference angle over `position_box`.
  [[nodiscard]] FormulationOptions formulation_options(Vec2 target, const SolveSettings& settings,
                                                       double theta_ref_rad,
                                                       const Box2& position_box) const;

  /// The whole-region instance at one reference angle over `hazards` (indices into the
  /// scenario's hazards): what `landsite export-miqp` writes.
  void build(Vec2 target, const SolveSettings& settings, double theta_ref_rad,
             std::span<const std::uint32_t> hazards, MiqpInstance& out) const;

  /// Every hazard, ascending (the faithful mode's pairs).
  [[nodiscard]] std::span<const std::uint32_t> all_hazards() const noexcept { return all_hazards_; }

  /// The hazards that can touch the lander for F anywhere in the region, at any heading: those
  /// whose bounding box meets the region grown by the lander's radius (docs/miqp.md "Export":
  /// any other lies farther than that radius from every F). Ascending.
  [[nodiscard]] std::vector<std::uint32_t> hazards_within_reach() const;

  /// Alg. 3's settings for this scenario: the budget of `settings`, and node QP tolerances
  /// relative to the scenario's scale (no deadline).
  [[nodiscard]] BnbSettings bnb_settings(const MiqpSettings& settings) const;

  /// How many reference angles `solve` tries: N = settings.reference_angles, or 1 when
  /// settings.reference_angle_deg is set.
  static int reference_count(const MiqpSettings& settings) noexcept;
  /// The j-th reference angle theta_R/S in radians: 2 pi j / N, or the one given.
  static double reference_angle(const MiqpSettings& settings, int j) noexcept;

  /// Sides of the polygon that stands for a keep-out disc in the MIQP: it excludes at most
  /// 1 / cos(pi / 8) - 1 < 8.3 % of the radius beyond the disc.
  static constexpr int kKeepOutSides = 8;

  /// Alg. 1's output for the scenario.
  [[nodiscard]] const MiqpGeometry& geometry() const noexcept { return geometry_; }

 private:
  /// Preconditions: settings.method is kFine or kCoarse (anything else gives no_solution).
  /// Keep-outs of `ctx` are more pairs: the point F outside each keep-out polygon
  /// (formulation.hpp keep_out_geometry); the repair honours them too.
  SolveResult solve_target(Vec2 target, const SolveSettings& settings,
                           const SolveContext& ctx) override;

  struct Candidate {
    double cost;
    Vec3 z;
    double theta_ref;
    int order;
  };
  struct Totals {
    long nodes = 0;
    long qp_solves = 0;
    long qp_limits = 0;
    int depth = 0;
  };

  void solve_angles(Vec2 target, const SolveSettings& settings, const Box2& box,
                    std::span<const std::uint32_t> hazards, const BnbSettings& bnb, Totals& totals);
  /// The closest verified pose among the exact nearest safe F at each reference heading (the
  /// repair of a failed candidate, applied to every reference heading); false if none.
  bool repair_reference_headings(Vec2 target, const MiqpSettings& settings,
                                 std::chrono::steady_clock::time_point deadline,
                                 SolveResult& result);

  const Scenario& scenario_;
  const HazardIndex& index_;
  MiqpGeometry geometry_;
  HeadingSolver heading_;
  MiqpInstance instance_;
  BranchAndBound bnb_;
  std::vector<std::uint32_t> all_hazards_;
  std::vector<std::uint32_t> near_;
  std::vector<Candidate> candidates_;
  MiqpGeometry keep_out_geometry_;             // of the running solve's keep-outs
  std::vector<std::uint32_t> keep_out_index_;  // 0, 1, ... over them
  std::vector<ConvexPolygon> keep_out_polygons_;
};

/// What `landsite export-miqp` writes (docs/miqp.md "Export"): the whole-region instance of
/// `scenario` at one reference angle, over every hazard (`all_hazards`) or over those within the
/// lander's reach of the region, built as MiqpSolver::solve builds it.
struct MiqpExport {
  MiqpInstance instance;
  std::size_t hazards = 0;  ///< how many of the scenario's hazards it holds
};
MiqpExport export_instance(const Scenario& scenario, Vec2 target, const SolveSettings& settings,
                           double theta_ref_rad, bool all_hazards);

}  // namespace landsite
