#pragma once
/// \file solve.hpp
/// One interface for every method: a `Planner` is set up once per scenario (it indexes the
/// hazards; each method's solver, with its workspaces, is built on the first solve that uses
/// the method, before that solve's clock starts), then `solve(target, settings)` returns a
/// `SolveResult` for each target, whatever the method, so callers never branch on it. Every
/// returned pose has passed `verify`.

#include <memory>

#include "landsite/geometry.hpp"
#include "landsite/methods.hpp"
#include "landsite/options.hpp"
#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"

namespace landsite {

/// Set up once per scenario; solve many targets. Not thread-safe: use one Planner per thread.
class Planner {
 public:
  /// Preconditions: validate(scenario) holds (the loader guarantees it).
  explicit Planner(Scenario scenario);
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

  /// The library's own way to build a Planner of another kind (src/solve/reference_planner.hpp);
  /// Impl is not defined outside the library.
  struct Impl;
  explicit Planner(std::unique_ptr<Impl> impl) noexcept;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace landsite
