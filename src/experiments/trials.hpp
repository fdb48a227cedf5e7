#pragma once
// Monte Carlo trials (paper Sec. IV.C): uniform random targets L in the region, each solved by
// every method through the one Planner interface. Trials are independent, so they run on several
// threads, one Planner per thread (a Planner is not thread-safe); every result goes into its own
// slot, so the results do not depend on the number of threads or on which thread ran a trial.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/frontend.hpp"
#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

/// Uniform doubles in [0, 1) from std::mt19937_64, with the mapping spelled out here: the top 53
/// bits of one 64-bit draw times 2^-53. std::uniform_real_distribution is not specified
/// bit-for-bit, so it could give other targets with another standard library; this mapping
/// gives the same sequence everywhere for the same seed (mt19937_64 itself is fully specified).
class UniformRng {
 public:
  /// Seeds the engine with `seed` (std::mt19937_64's own seeding).
  explicit UniformRng(std::uint64_t seed) : engine_(seed) {}
  /// The next value, in [0, 1), a multiple of 2^-53.
  double next() noexcept { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

/// `count` targets uniform in `region` (paper Sec. IV.C: "randomly generated from a uniform
/// distribution"): for each trial x then y, each `min + u (max - min)` with u from UniformRng.
std::vector<Vec2> uniform_targets(const Box2& region, std::size_t count, std::uint64_t seed);

/// Every trial's result for every method: `results[trial * methods.size() + m]`.
struct TrialGrid {
  std::vector<Vec2> targets;         ///< L of each trial, surface frame S
  std::vector<Method> methods;       ///< in the order asked for
  std::vector<SolveResult> results;  ///< targets.size() x methods.size(), trial-major

  /// The result of trial `trial` by method number `m` (an index into `methods`).
  [[nodiscard]] const SolveResult& at(std::size_t trial, std::size_t m) const {
    return results[trial * methods.size() + m];
  }
  /// The index of `method` in `methods`, or methods.size() when it was not run.
  [[nodiscard]] std::size_t index_of(Method method) const noexcept;
};

/// Called on the calling thread about ten times a second while trials run, and once at the end:
/// `done` trials of `total` are complete (every method solved).
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

/// Solves every target by every method in `methods`, with `settings` (its `method` field is
/// replaced by each method in turn), on `jobs` threads (at least 1; at most one per trial).
/// Each thread builds its own Planner from a copy of `scenario`. Results do not depend on
/// `jobs`, apart from time_ms, as long as each method is a function of (target, settings), which
/// every method without a finite time limit is. Fails (kUsage) on no methods or jobs == 0, and
/// (kIo) if a thread could not run (out of memory).
Expected<TrialGrid> run_trials(const Scenario& scenario, std::vector<Vec2> targets,
                               std::span<const Method> methods, const SolveSettings& settings,
                               unsigned jobs, const ProgressFn& progress = {});

/// The same on planners kept by the caller across calls (a campaign solves many chunks of
/// trials on one map): one thread per planner of the set (landsite/frontend.hpp). Fails (kUsage)
/// on no methods.
Expected<TrialGrid> run_trials(PlannerSet& planners, std::vector<Vec2> targets,
                               std::span<const Method> methods, const SolveSettings& settings,
                               const ProgressFn& progress = {});

/// "exact,fine" -> methods, in order; fails (kUsage, item = the bad name) on an unknown or
/// repeated name or an empty list.
Expected<std::vector<Method>> parse_method_list(std::string_view text);

/// A seed: a decimal integer in [0, 2^64 - 1]; fails (kUsage) on anything else, including a sign
/// (a negative seed would silently wrap around).
Expected<std::uint64_t> parse_seed(std::string_view text);

/// The default for --jobs: the cores this process may use (at least 1).
unsigned default_jobs() noexcept;

}  // namespace landsite::experiments
