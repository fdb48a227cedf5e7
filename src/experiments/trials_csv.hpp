#pragma once
// The trials table (trials.csv): one row per trial and method, every field of the result record
// (FORMATS.md "Result record") in a fixed order, numbers that read back to the same double.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/touchdowns.hpp"
#include "experiments/trials.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

/// Shortest text that reads back to the same double; "inf" / "-inf"; empty for NaN (missing).
std::string csv_number(double v);

/// The columns append_result_fields writes, comma-separated.
inline constexpr std::string_view kResultColumns =
    "method,status,x,y,theta,offset,offset_pct,clearance,time_ms,bound";

/// Appends the kResultColumns fields of `r` (no leading or trailing comma): the pose fields are
/// empty without a pose, time_ms has three decimals (the microsecond), a missing bound is empty.
void append_result_fields(std::string& out, const SolveResult& r);

/// The columns append_robust_fields writes, comma-separated: the record's `dispersion`
/// (semi-axes and angle in degrees), `heading_error` (degrees) and `safe_probability_bound`.
inline constexpr std::string_view kRobustColumns =
    "dispersion_a,dispersion_b,dispersion_angle_deg,heading_error_deg,safe_probability_bound";

/// Appends the kRobustColumns fields of `r` (no leading or trailing comma); empty for a result
/// without error bounds or without a guaranteed probability.
void append_robust_fields(std::string& out, const SolveResult& r);

/// The counter names of `results`, in order of first appearance.
std::vector<std::string> counter_names(std::span<const SolveResult> results);

/// trials.csv: a header, then one row per trial and method, in trial then method order:
/// trial, target_x, target_y, then kResultColumns, then one column per counter name (in order of
/// first appearance; empty where a method has no such counter), then kRobustColumns when any
/// result is a robust pose (--dispersion, --min-safe-probability). With `touchdowns`
/// (montecarlo --sigma), then kTouchdownColumns: the trial's error (the same on each of its
/// rows), and for a row with a pose whether the actual touchdown is safe (1 or 0) and its
/// clearance (empty without a pose).
std::string trials_csv(const TrialGrid& grid, const TouchdownRun* touchdowns = nullptr);

/// The columns trials_csv appends with touchdowns, comma-separated.
inline constexpr std::string_view kTouchdownColumns =
    "error_x,error_y,error_theta,touchdown_safe,touchdown_clearance";

}  // namespace landsite::experiments
