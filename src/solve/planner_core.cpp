// The Planner's engine (planner_core.hpp): the deadline, the margin and the ranked alternatives
// applied once for every method (docs/design.md "The option layer"), and the dispatch through
// the factory table.

#include "solve/planner_core.hpp"

#include <algorithm>
#include <chrono>

#include "core/grown_scenario.hpp"
#include "geometry/polygon_offset.hpp"
#include "solve/solver_factories.hpp"

namespace landsite {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

KeepOut keep_out_about(Vec2 centre, double radius) {
  return KeepOut{centre, radius, circumscribed_polygon(centre, radius, KeepOut::kKeepOutSides)};
}

// The growth moved to the local frame as the map's hazards were (local_frame.hpp); its shape is
// about the origin and does not move.
std::optional<GrownHazards> growth_to_local(std::optional<GrownHazards> growth,
                                            const LocalFrame& frame) {
  if (growth) {
    for (ConvexPolygon& h : growth->base) h = frame.to_local(h);
  }
  return growth;
}

}  // namespace

PlannerCore::PlannerCore(Scenario map, HazardIndex::Mode mode, std::optional<GrownHazards> growth)
    : map_(std::move(map)),
      frame_(map_),
      scenario_(frame_.to_local(map_)),
      mode_(mode),
      index_(scenario_.hazards, mode),
      growth_(growth_to_local(std::move(growth), frame_)) {}

void PlannerCore::prepare(Method method) {
  std::unique_ptr<Solver>& slot = solvers_[static_cast<std::size_t>(solver_slot(method))];
  if (!slot) {
    slot = solver_factory(method)(SolverInputs{scenario_, index_, growth_ ? &*growth_ : nullptr});
  }
}

SolveResult PlannerCore::dispatch(Vec2 target, const SolveSettings& settings,
                                  const SolveContext& ctx) {
  prepare(settings.method);  // a no-op after solve's: no path reaches a solver unbuilt
  return solvers_[static_cast<std::size_t>(solver_slot(settings.method))]->solve(target, settings,
                                                                                 ctx);
}

SolveResult PlannerCore::solve(Vec2 target, const SolveSettings& settings) {
  LocalAnswer local = solve_local(frame_.to_local(target), settings);
  return frame_.to_map(std::move(local.result), *local.verified, target, settings);
}

// Ranked alternatives, the same for every method: each is the method's answer with keep-outs
// about every pose found so far, so its F keeps `separation` from each of them; the promise is
// checked directly rather than trusted to the construction, and every pose has passed verify
// in its solver.
void PlannerCore::add_alternatives(Vec2 target, const SolveSettings& settings,
                                   const Deadline& deadline, SolveResult& result) {
  const double separation = settings.separation.value_or(2.0 * scenario_.lander_radius());
  const double tol = scenario_.tolerance();
  keep_outs_.clear();
  keep_outs_.push_back(keep_out_about(result.pose->t, separation));
  double alternative_nodes = 0.0;
  double reached_by_repair = 0.0;
  for (int k = 0; k < settings.alternatives && !deadline.passed(); ++k) {
    const SolveResult alt = dispatch(target, settings, SolveContext{deadline, keep_outs_});
    alternative_nodes += alt.counter("nodes").value_or(0.0);
    reached_by_repair += alt.counter("reference_repair").value_or(0.0);
    result.time_limit_reached = result.time_limit_reached || alt.time_limit_reached;
    if (!alt.pose) break;
    const Pose2 p = *alt.pose;
    bool separated = true;
    for (const KeepOut& ko : keep_outs_) {
      separated = separated && norm(p.t - ko.centre) >= separation - tol;
    }
    if (!separated) break;
    // Ranked: fine, coarse and circle may find a closer pose in a later round (FORMATS.md
    // "Alternatives"), so each goes in at its place by offset (after equal ones: stable); every
    // pair stays separated whatever the order.
    const auto at =
        std::upper_bound(result.alternatives.begin(), result.alternatives.end(), alt.offset,
                         [](double offset, const Alternative& a) { return offset < a.offset; });
    result.alternatives.insert(at, Alternative{p, alt.offset, alt.clearance});
    keep_outs_.push_back(keep_out_about(p.t, separation));
  }
  if (alternative_nodes > 0.0) result.set_counter("alternative_nodes", alternative_nodes);
  if (reached_by_repair > 0.0) result.set_counter("alternatives_repaired", reached_by_repair);
}

PlannerCore& PlannerCore::grown_core(double margin) {
  if (!grown_ || grown_margin_ != margin) {
    // Every grown hazard holds the hazard (+) one polygon: the exact method's bound relaxes
    // the hazards themselves and adds it (docs/certificate.md section 8.1, "Relaxing grown
    // hazards"), so both are given the same polygon.
    std::vector<Vec2> growth = margin_polygon(margin, margin_pad(scenario_.hazards, margin));
    Scenario grown = grow_hazards_by(scenario_, growth);
    grown_ = std::make_unique<PlannerCore>(std::move(grown), mode_,
                                           GrownHazards{scenario_.hazards, std::move(growth)});
    grown_margin_ = margin;
  }
  return *grown_;
}

// Safety margin: every method solves, and verifies against, the hazards grown by it
// (grow_hazards: the grown polygons contain hazard (+) disc(margin)).
PlannerCore::LocalAnswer PlannerCore::solve_with_margin(Vec2 target,
                                                        const SolveSettings& settings) {
  const auto start = Clock::now();
  PlannerCore& grown = grown_core(settings.margin);
  // Also when the grown core is kept but the method is new to it: building the solver then
  // counts against the limit as the growing does, not after the inner clock starts.
  grown.prepare(settings.method);
  SolveSettings inner = settings;
  inner.margin = 0.0;
  // The time spent growing counts against the limit too.
  const double spent = std::chrono::duration<double>(Clock::now() - start).count();
  inner.time_limit_s = std::max(settings.time_limit_or_default() - spent, 0.0);
  SolveResult result = grown.solve(target, inner);
  result.set_counter("margin", settings.margin);
  result.time_ms = ms_since(start);
  return {std::move(result), &grown.map()};
}

PlannerCore::LocalAnswer PlannerCore::solve_local(Vec2 target, const SolveSettings& settings) {
  if (settings.margin > 0.0) return solve_with_margin(target, settings);
  prepare(settings.method);
  const auto start = Clock::now();
  const Deadline deadline = Deadline::after(settings.time_limit_or_default(), start);
  SolveResult result = dispatch(target, settings, SolveContext{deadline, {}});
  if (result.pose && settings.alternatives > 0) {
    add_alternatives(target, settings, deadline, result);
  }
  result.time_ms = ms_since(start);
  return {std::move(result), &scenario_};
}

}  // namespace landsite
