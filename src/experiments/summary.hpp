#pragma once
// Summary statistics of a Monte Carlo run: per method (the paper's Fig. 9 and Sec. IV.D),
// paired per trial between two methods (Fig. 10: offset difference and time increase), and each
// method's gap to the certified optimum of method `exact` (what the paper could not measure).
//
// Definitions, fixed so that the numbers can be checked by hand:
// - mean: the sum in trial order divided by the count;
// - median and p95: linear interpolation between closest ranks, x[h] with h = (n - 1) p
//   (Hyndman & Fan type 7, the default of R and NumPy);
// - offsets are offset_pct (% of D_sr), over the trials where the method returned a pose;
// - time increase of a over b: 100 (t_a / t_b - 1) per trial, as in Fig. 10a.

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "experiments/trials.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Descriptive statistics of a sample; every value is NaN when the sample is empty.
struct Stats {
  std::size_t count = 0;
  double mean = kNaN;
  double median = kNaN;
  double p95 = kNaN;
  double min = kNaN;
  double max = kNaN;
};

/// The p-quantile (p in [0, 1]) of an ascending sample by linear interpolation (type 7);
/// NaN when the sample is empty.
double quantile_sorted(std::span<const double> sorted, double p) noexcept;

/// Stats of `values` (any order; copied and sorted).
Stats describe(std::span<const double> values);

/// A two-sided confidence interval; both ends NaN when it is not defined.
struct Interval {
  double lo = kNaN;
  double hi = kNaN;
};

/// The normal quantile of a two-sided 95% interval.
inline constexpr double kZ95 = 1.959963984540054;

/// Wilson's score interval of a proportion `k` of `n` (Wilson 1927): for z = kZ95, it covers
/// the true rate in about 95% of samples even for k near 0 or n, where the plain
/// p +- z sqrt(p (1 - p) / n) collapses to a point. Undefined for n = 0.
Interval proportion_interval(std::size_t k, std::size_t n, double z = kZ95);

/// The interval of a mean by the central limit theorem: mean +- z s / sqrt(n), s the sample
/// standard deviation (divisor n - 1). Undefined for fewer than two values. Both intervals take
/// the trials as independent draws.
Interval mean_interval(std::span<const double> values, double z = kZ95);

/// One method over all trials.
struct MethodSummary {
  Method method = Method::kSweep;
  std::size_t trials = 0;
  std::size_t with_pose = 0;    ///< status optimal or feasible
  std::size_t optimal = 0;      ///< proven optimal within the tolerance
  std::size_t infeasible = 0;   ///< proven: no safe pose
  std::size_t no_solution = 0;  ///< the paper's "failures to return a solution"
  Stats offset_pct;             ///< over trials with a pose
  Stats time_ms;                ///< over all trials
};

/// Method a against method b, trial by trial (paper Fig. 10, with a = fine and b = coarse).
struct PairedSummary {
  Method a = Method::kFine;
  Method b = Method::kCoarse;
  std::size_t both = 0;      ///< trials where both returned a pose
  std::size_t only_a = 0;    ///< a returned a pose, b did not
  std::size_t only_b = 0;    ///< b returned a pose, a did not
  std::size_t a_closer = 0;  ///< of `both`: a's offset smaller by more than the tie tolerance
  std::size_t b_closer = 0;
  std::size_t ties = 0;
  Stats offset_diff_pct;    ///< a minus b, % of D_sr, over `both` (Fig. 10b: < 0 means a closer)
  Stats time_increase_pct;  ///< 100 (t_a / t_b - 1) over `both` (Fig. 10a)
};

/// A method against the certified optimum (method exact with status optimal).
struct GapSummary {
  Method method = Method::kFine;
  std::size_t certified = 0;    ///< trials where exact proved an optimum
  std::size_t compared = 0;     ///< of those, trials where the method returned a pose
  std::size_t at_optimum = 0;   ///< of `compared`: gap within the tie tolerance
  std::size_t missed = 0;       ///< exact found a pose, the method none
  std::size_t proven_none = 0;  ///< exact proved infeasible (nobody can land)
  std::size_t below_bound = 0;  ///< offset below exact's proven bound: would be a bug
  Stats gap_pct;                ///< method minus exact offset, % of D_sr, over `compared`
};

/// Everything summary.json and report.md show.
struct Summary {
  std::vector<MethodSummary> methods;  ///< in the run's order
  std::vector<PairedSummary> paired;   ///< every pair (i < j) of methods other than exact
  std::vector<GapSummary> gaps;        ///< every method other than exact, when exact ran
  double tie_tolerance_pct = 0.0;      ///< offsets closer than this count as equal
};

/// Summarises a run on a scenario whose D_sr is `d_sr`. `tie_tolerance_pct` (% of D_sr) decides
/// ties and "at the optimum"; pass the optimality tolerance of the run in percent
/// (100 x SolveSettings::tolerance).
Summary summarize(const TrialGrid& grid, double d_sr, double tie_tolerance_pct);

/// True for a status that carries a pose.
constexpr bool has_pose(Status s) noexcept {
  return s == Status::kOptimal || s == Status::kFeasible;
}

}  // namespace landsite::experiments
