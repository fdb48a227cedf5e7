#pragma once
/// \file solve.hpp
/// One interface for every method: a `Planner` is set up once per scenario (it indexes the
/// hazards; each method's solver, with its workspaces, is built on the first solve that uses
/// the method, before that solve's clock starts), then `solve(target, settings)` returns a
/// `SolveResult` for each target, whatever the method, so callers never branch on it. Every
/// returned pose has passed `verify`.

#include <memory>
#include <span>

#include "landsite/geometry.hpp"
#include "landsite/methods.hpp"
#include "landsite/options.hpp"
#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"

namespace landsite {

/// How a Planner is built (not per solve).
struct PlannerOptions {
  /// Scan every hazard instead of querying the spatial index: the reference that tests
  /// compare the index against (both give the same answers); slow on large maps.
  bool scan_every_hazard = false;
};

/// Set up once per scenario; solve many targets. Not thread-safe: use one Planner per thread.
class Planner {
 public:
  /// Preconditions: validate(scenario) holds (the loader guarantees it).
  explicit Planner(Scenario scenario, PlannerOptions options = {});
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  [[nodiscard]] const Scenario& scenario() const noexcept;

  /// The safe pose closest to `target` by the chosen method; the pose (if any) has passed
  /// verify, and `clearance` comes from it. The options that mean the same for every method
  /// (time limit, margin, alternatives; landsite/methods.hpp kCommonOptions) are applied here.
  /// Preconditions: check_settings(settings) found nothing (front ends check it and report a
  /// usage error: an option that the method would ignore is never silently dropped).
  SolveResult solve(Vec2 target, const SolveSettings& settings);

 private:
  friend class RobustPlanning;
  // Robust poses (docs/certificate.md section 8.1): every hazard of the scenario is
  // base_hazards[k] (+) growth, in map coordinates; the exact method's interval bound uses it.
  void set_hazard_growth(std::span<const ConvexPolygon> base_hazards, std::span<const Vec2> growth);
  // Builds the method's solver now rather than in the first solve that uses it (a robust solve
  // builds its model's planner inside its own time limit).
  void prepare(Method method);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace landsite
