#pragma once
// Touchdown errors in a Monte Carlo run (docs/certificate.md section 8.5): each trial draws one
// Gaussian touchdown error, every method's returned pose is moved by it, and the actual
// touchdown is checked exactly (verify, true rotation). Per method, the fraction of safe
// touchdowns with its 95 % Wilson interval, as `landsite assess` reports it.

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/trials.hpp"
#include "landsite/robust.hpp"
#include "landsite/scenario.hpp"
#include "robust/probability.hpp"

namespace landsite::experiments {

/// The actual touchdown of one result.
struct Touchdown {
  bool has_pose = false;   ///< the method returned a pose (otherwise nothing touched down)
  bool safe = false;       ///< verify of the touchdown: no overlap deeper than the tolerance
  double clearance = 0.0;  ///< verify's clearance of the touchdown (negative: overlapping)
};

/// Every trial's error and every result's touchdown.
struct TouchdownRun {
  ErrorModel model;
  std::uint64_t seed = 0;
  std::vector<Pose2> errors;          ///< one per trial: sample_error(model, seed, trial)
  std::vector<Touchdown> touchdowns;  ///< like TrialGrid::results, trial-major
};

/// Draws trial i's error as sample_error(model, seed, i) (the sampler of `assess`, a pure
/// function of (seed, i), so the errors do not depend on the number of threads), applies it to
/// every pose of the trial, (x + ex, y + ey, theta + etheta), and verifies the touchdown in
/// `scenario`. The same error for every method of a trial: the methods are compared on the same
/// draws.
TouchdownRun sample_touchdowns(const Scenario& scenario, const TrialGrid& grid,
                               const ErrorModel& model, std::uint64_t seed);

/// One method's touchdowns.
struct TouchdownSummary {
  Method method = Method::kExact;
  std::size_t trials = 0;
  /// safe / samples over the trials with a pose, and its Wilson interval (wilson_interval).
  Assessment given_pose;
  double safe_of_trials = 0.0;  ///< safe / trials: a trial without a pose lands nowhere safe
};

/// Per method of `grid`, in its order.
std::vector<TouchdownSummary> summarize_touchdowns(const TrialGrid& grid, const TouchdownRun& run);

/// The touchdown table of report.md and of the command's output (Markdown).
std::string touchdown_table_markdown(const TouchdownRun& run,
                                     const std::vector<TouchdownSummary>& summary);

}  // namespace landsite::experiments
