// The Planner: one scenario, its spatial index and every method's workspace. It applies the
// options that mean the same for every method (docs/design.md "The option layer") once, here:
// the deadline, the margin and the ranked alternatives; and dispatches to the method's solver.

#include <algorithm>
#include <chrono>
#include <optional>

#include "circle/circle_solver.hpp"
#include "core/grown_scenario.hpp"
#include "core/hazard_index.hpp"
#include "core/solve_context.hpp"
#include "exact/exact_solver.hpp"
#include "exact/sweep_solver.hpp"
#include "geometry/polygon_offset.hpp"
#include "landsite/options.hpp"
#include "landsite/solve.hpp"
#include "miqp/miqp_solver.hpp"
#include "solve/local_frame.hpp"
#include "solve/robust_planning.hpp"

namespace landsite {

struct Planner::Impl {
  Impl(Scenario s, const PlannerOptions& o)
      : map(std::move(s)),
        frame(map),
        scenario(frame.to_local(map)),
        options(o),
        index(scenario.hazards,
              o.scan_every_hazard ? HazardIndex::Mode::kScan : HazardIndex::Mode::kTree) {}

  // Builds the method's solver unless it is built already. A solver sizes its workspaces when it
  // is built, so solve runs this before its clock starts (docs/certificate.md section 4, "Time
  // limit"); a margin solve runs it for the grown planner inside its own clock, with the growing.
  // A planner that only ever solves with one method builds only that method's solver.
  void prepare(Method method) {
    switch (method) {
      case Method::kExact:
        exact_solver();
        return;
      case Method::kSweep:
        if (!sweep) sweep.emplace(scenario, index);
        return;
      case Method::kCircle:
        if (!circle) circle.emplace(scenario, index);
        return;
      case Method::kFine:
      case Method::kCoarse:
        if (!miqp) miqp.emplace(scenario, index);
        return;
    }
  }

  ExactSolver& exact_solver() {
    if (!exact) exact.emplace(scenario, index);
    return *exact;
  }

  // The method's own answer (docs/design.md "Adding a method": the one switch over methods;
  // -Werror=switch makes a method without a solver a compile error).
  SolveResult dispatch(Vec2 target, const SolveSettings& settings, const SolveContext& ctx) {
    prepare(settings.method);  // a no-op after solve's: no path reaches a solver unbuilt
    switch (settings.method) {
      case Method::kExact:
        return exact->solve(target, settings, ctx);
      case Method::kSweep:
        return sweep->solve(target, settings, ctx);
      case Method::kCircle:
        return circle->solve(target, settings, ctx);
      case Method::kFine:
      case Method::kCoarse:
        return miqp->solve(target, settings, ctx);
    }
    return SolveResult{};  // unreachable: every enumerator has a case
  }

  // A solve in the local frame.
  SolveResult solve(Vec2 target, const SolveSettings& settings);
  void add_alternatives(Vec2 target, const SolveSettings& settings, const Deadline& deadline,
                        SolveResult& result);

  Scenario map;  // as given
  // Every method solves the map moved to its region's centre (local_frame.hpp); only the
  // answer goes back to map coordinates.
  LocalFrame frame;
  Scenario scenario;  // the map in the local frame
  PlannerOptions options;
  // The scenario that the last solve verified its poses against (the grown one with --margin).
  const Scenario* verified = nullptr;
  HazardIndex index;
  // Each built by prepare, on the first solve with its method.
  std::optional<SweepSolver> sweep;
  std::optional<ExactSolver> exact;
  std::optional<CircleSolver> circle;
  std::optional<MiqpSolver> miqp;
  // The same scenario with every hazard grown by `grown_margin`, built on the first solve with
  // that margin and kept for the next ones (--margin).
  std::unique_ptr<Planner> grown;
  double grown_margin = 0.0;
  std::vector<KeepOut> keep_outs;
  // Robust poses and guaranteed probabilities, set up on the first solve that asks for them.
  std::unique_ptr<RobustPlanning> robust;
};

namespace {

KeepOut keep_out_about(Vec2 centre, double radius) {
  return KeepOut{centre, radius, circumscribed_polygon(centre, radius, KeepOut::kKeepOutSides)};
}

}  // namespace

// Ranked alternatives, the same for every method: each is the method's answer with keep-outs
// about every pose found so far, so its F keeps `separation` from each of them; the promise is
// checked directly rather than trusted to the construction, and every pose has passed verify
// in its solver.
void Planner::Impl::add_alternatives(Vec2 target, const SolveSettings& settings,
                                     const Deadline& deadline, SolveResult& result) {
  const double separation = settings.separation.value_or(2.0 * scenario.lander_radius());
  const double tol = scenario.tolerance();
  keep_outs.clear();
  keep_outs.push_back(keep_out_about(result.pose->t, separation));
  double alternative_nodes = 0.0;
  double reached_by_repair = 0.0;
  for (int k = 0; k < settings.alternatives && !deadline.passed(); ++k) {
    const SolveResult alt = dispatch(target, settings, SolveContext{deadline, keep_outs});
    alternative_nodes += alt.counter("nodes").value_or(0.0);
    reached_by_repair += alt.counter("reference_repair").value_or(0.0);
    result.time_limit_reached = result.time_limit_reached || alt.time_limit_reached;
    if (!alt.pose) break;
    const Pose2 p = *alt.pose;
    bool separated = true;
    for (const KeepOut& ko : keep_outs) {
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
    keep_outs.push_back(keep_out_about(p.t, separation));
  }
  if (alternative_nodes > 0.0) result.set_counter("alternative_nodes", alternative_nodes);
  if (reached_by_repair > 0.0) result.set_counter("alternatives_repaired", reached_by_repair);
}

Planner::Planner(Scenario scenario, PlannerOptions options)
    : impl_(std::make_unique<Impl>(std::move(scenario), options)) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

const Scenario& Planner::scenario() const noexcept { return impl_->map; }

void Planner::set_hazard_growth(std::span<const ConvexPolygon> base_hazards,
                                std::span<const Vec2> growth) {
  // Moved to the local frame as the scenario's hazards were (local_frame.hpp); the growth is a
  // shape about the origin and does not move.
  std::vector<ConvexPolygon> base;
  base.reserve(base_hazards.size());
  for (const ConvexPolygon& h : base_hazards) base.push_back(impl_->frame.to_local(h));
  impl_->exact_solver().set_hazard_growth(std::move(base), {growth.begin(), growth.end()});
}

void Planner::prepare(Method method) { impl_->prepare(method); }

SolveResult Planner::solve(Vec2 target, const SolveSettings& settings) {
  if (settings.error_bounds || settings.min_safe_probability) {
    // Robust poses (docs/certificate.md section 8): solved on the conservative scenario by
    // planners of their own, each in its own local frame.
    if (!impl_->robust) impl_->robust = std::make_unique<RobustPlanning>(impl_->map);
    return impl_->robust->solve(target, settings);
  }
  // Solved first: the solve sets `verified` (arguments have no evaluation order).
  SolveResult local = impl_->solve(impl_->frame.to_local(target), settings);
  return impl_->frame.to_map(std::move(local), *impl_->verified, target, settings);
}

// In the local frame.
SolveResult Planner::Impl::solve(Vec2 target, const SolveSettings& settings) {
  if (settings.margin == 0.0) prepare(settings.method);
  const auto start = std::chrono::steady_clock::now();
  verified = &scenario;
  if (settings.margin > 0.0) {
    // Safety margin: every method solves, and verifies against, the hazards grown by it
    // (grow_hazards: the grown polygons contain hazard (+) disc(margin)).
    if (!grown || grown_margin != settings.margin) {
      // Every grown hazard holds the hazard (+) one polygon: the exact method's bound relaxes
      // the hazards themselves and adds it (docs/certificate.md section 8.1, "Relaxing grown
      // hazards"), so both are given the same polygon.
      const std::vector<Vec2> growth =
          margin_polygon(settings.margin, margin_pad(scenario.hazards, settings.margin));
      grown = std::make_unique<Planner>(grow_hazards_by(scenario, growth), options);
      grown->set_hazard_growth(scenario.hazards, growth);
      grown_margin = settings.margin;
    }
    // Also when the grown planner is kept but the method is new to it: building the solver
    // then counts against the limit as the growing does, not after the inner clock starts.
    grown->prepare(settings.method);
    SolveSettings inner = settings;
    inner.margin = 0.0;
    // The time spent growing counts against the limit too.
    const double spent =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    inner.time_limit_s = std::max(settings.time_limit_or_default() - spent, 0.0);
    SolveResult result = grown->solve(target, inner);
    verified = &grown->scenario();
    result.set_counter("margin", settings.margin);
    result.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
  const Deadline deadline = Deadline::after(settings.time_limit_or_default(), start);
  SolveResult result = dispatch(target, settings, SolveContext{deadline, {}});
  if (result.pose && settings.alternatives > 0) {
    add_alternatives(target, settings, deadline, result);
  }
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace landsite
