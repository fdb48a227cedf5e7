#pragma once
// The price of safety (docs/certificate.md section 8.5, `landsite experiment dispersion`): on
// random targets, solve for a guaranteed probability of a safe touchdown P (--min-safe-
// probability) from 0.5 to 0.999 with the conforming footprint (method exact) and with the
// circle baseline, and measure how far from the target the poses move, how many targets keep
// an answer, and the probability of a safe touchdown: the proven bound and an `assess`
// estimate of each pose.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/summary.hpp"
#include "experiments/trials.hpp"
#include "landsite/expected.hpp"
#include "landsite/robust.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

/// The error model of the experiment unless another is given: sigma 0.1 in x and y
/// (uncorrelated) and 2 degrees of heading on the paper map (20 x 20, a lander 1.75 across).
inline constexpr ErrorModel kDispersionModel{0.1, 0.1, 0.0, 2.0 * kPi / 180.0};

/// What to run.
struct DispersionConfig {
  std::string scenario_path;  ///< shown in the report only
  std::size_t targets = 60;
  std::uint64_t seed = 1;  ///< of the targets (UniformRng) and of the assess samples
  std::vector<double> probabilities = {0.5, 0.8, 0.9, 0.95, 0.99, 0.999};
  std::vector<Method> methods = {Method::kExact, Method::kCircle};
  ErrorModel model = kDispersionModel;
  std::uint64_t samples = 10000;  ///< assess samples per pose
  SolveSettings settings;         ///< min_safe_probability and error_model are set per P
  unsigned jobs = 1;
};

/// One method at one P, over every target.
struct DispersionRow {
  double p = 0.0;
  Method method = Method::kExact;
  std::size_t answered = 0;  ///< targets with a pose
  double fraction_answered = kNaN;
  Stats offset_pct;                      ///< over the answered targets
  double common_mean_offset_pct = kNaN;  ///< over the targets every method answers at every P
  double min_bound = kNaN;               ///< smallest proven lower bound on P(safe) of a pose
  double mean_p_safe = kNaN;             ///< mean of the poses' assess estimates
  double min_p_safe = kNaN;
  double min_ci_high = kNaN;  ///< smallest upper end of a pose's 95 % interval
  Assessment pooled;          ///< every assess sample of every pose, pooled (Wilson)
  double mean_time_ms = kNaN;
};

/// What a run produced.
struct DispersionRun {
  std::vector<Vec2> targets;
  std::vector<TrialGrid> grids;  ///< one per P, in config order; methods in config order
  /// assessments[k][trial * methods + m]: the assess estimate of that pose (none without one).
  std::vector<std::vector<std::optional<Assessment>>> assessments;
  std::vector<std::size_t> common;  ///< targets that every method answers at every P
  std::vector<DispersionRow> rows;  ///< P-major, then method
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< processor time of the process, every thread (std::clock)
  std::string load_average;
};

/// Checks the configuration (kUsage): at least one target, method and P, every P in (0, 1) and
/// increasing, a valid model with some error, at least one sample and one job.
Expected<void> check_dispersion_config(const DispersionConfig& config);

/// Runs every P: run_trials on the targets with --min-safe-probability P, then assess on each
/// pose with `samples` samples and seed `seed`.
Expected<DispersionRun> run_dispersion(const Scenario& scenario, const DispersionConfig& config,
                                       const ProgressFn& progress = {});

/// dispersion.csv: one row per P, method and target.
std::string dispersion_csv(const DispersionConfig& config, const DispersionRun& run);
/// summary.json.
std::string dispersion_json(const Scenario& scenario, const DispersionConfig& config,
                            const DispersionRun& run);
/// The section of a results document (Markdown, between kDispersionBegin and kDispersionEnd),
/// the figure linked as `figure_prefix` + "dispersion.svg".
std::string dispersion_markdown(const Scenario& scenario, const DispersionConfig& config,
                                const DispersionRun& run, const std::string& figure_prefix);

inline constexpr const char* kDispersionBegin = "<!-- landsite experiment dispersion: begin -->";
inline constexpr const char* kDispersionEnd = "<!-- landsite experiment dispersion: end -->";

/// `document` with its dispersion section (between the markers) replaced by `section`, or with
/// `section` appended when it has none.
std::string splice_dispersion_section(const std::string& document, const std::string& section);

/// Writes dispersion.csv, summary.json, dispersion.svg and report.md into `folder`.
Expected<void> write_dispersion_files(const Scenario& scenario, const DispersionConfig& config,
                                      const DispersionRun& run,
                                      const std::filesystem::path& folder);

}  // namespace landsite::experiments
