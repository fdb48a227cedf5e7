#pragma once
// The Planner's engine (docs/design.md "From a scenario file to a verified record"): one
// scenario moved to its local frame, its spatial index and each method's solver, built from the
// factory table on the first solve with that method. It applies the options that mean the same
// for every method once: the deadline, the margin (a grown PlannerCore of its own) and the ranked
// alternatives. Landing errors are the public Planner's (robust_planning.hpp), which solves
// their conservative scenario on PlannerCores too.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/hazard_index.hpp"
#include "core/solve_context.hpp"
#include "core/solver.hpp"
#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"
#include "solve/local_frame.hpp"

namespace landsite {

class PlannerCore {
 public:
  /// `growth`, when the map's hazards are grown ones, in map coordinates (GrownHazards).
  /// Preconditions: validate(map) holds.
  explicit PlannerCore(Scenario map, HazardIndex::Mode mode = HazardIndex::Mode::kTree,
                       std::optional<GrownHazards> growth = std::nullopt);
  PlannerCore(const PlannerCore&) = delete;
  PlannerCore& operator=(const PlannerCore&) = delete;

  /// The map as given.
  [[nodiscard]] const Scenario& map() const noexcept { return map_; }

  /// Builds the method's solver unless it is built already. A solver sizes its workspaces when
  /// it is built, so solve() runs this before its clock starts (docs/certificate.md section 4,
  /// "Time limit"); a margin solve runs it for the grown core inside its own clock, with the
  /// growing, and a robust solve for its model's core inside the robust solve's clock.
  void prepare(Method method);

  /// The method's answer in map coordinates, with the margin and alternatives of `settings`
  /// applied. Preconditions: check_settings(settings) found nothing, and settings has no
  /// landing-error options.
  SolveResult solve(Vec2 target, const SolveSettings& settings);

 private:
  // A solve in the local frame, and the scenario (local, or the grown core's map) that its
  // poses were verified against.
  struct LocalAnswer {
    SolveResult result;
    const Scenario* verified = nullptr;
  };
  LocalAnswer solve_local(Vec2 target, const SolveSettings& settings);
  LocalAnswer solve_with_margin(Vec2 target, const SolveSettings& settings);
  // The method's own answer, through its solver (built already by prepare).
  SolveResult dispatch(Vec2 target, const SolveSettings& settings, const SolveContext& ctx);
  void add_alternatives(Vec2 target, const SolveSettings& settings, const Deadline& deadline,
                        SolveResult& result);
  // The core of the map with every hazard grown by `margin`, built on the first solve with that
  // margin and kept for the next ones.
  PlannerCore& grown_core(double margin);

  Scenario map_;
  // Every method solves the map moved to its region's centre (local_frame.hpp); only the
  // answer goes back to map coordinates.
  LocalFrame frame_;
  Scenario scenario_;  // the map in the local frame
  HazardIndex::Mode mode_;
  HazardIndex index_;
  std::optional<GrownHazards> growth_;  // in the local frame
  std::array<std::unique_ptr<Solver>, kMethodCount> solvers_;
  std::unique_ptr<PlannerCore> grown_;
  double grown_margin_ = 0.0;
  std::vector<KeepOut> keep_outs_;
};

}  // namespace landsite
