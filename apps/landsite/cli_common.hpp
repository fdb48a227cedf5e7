#pragma once
// What every subcommand shares: loading a scenario with a message naming the file, the item and
// the reason; parsing points and poses; the exit codes of FORMATS.md.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"
#include "landsite/io.hpp"
#include "landsite/solve.hpp"

namespace landsite::cli {

inline constexpr int kExitOk = 0;        ///< every target got a safe pose / the pose is safe
inline constexpr int kExitNoPose = 1;    ///< some target got none / the pose overlaps
inline constexpr int kExitBadInput = 2;  ///< bad input or usage

/// "landsite: error: <file>: <item>: <reason>" on stderr.
void report_error(std::string_view file, const Error& error);
/// "landsite: error: <message>" on stderr.
void report_usage(std::string_view message);

/// Loads and validates a scenario, printing its warnings; on failure prints the error and
/// returns nullopt (the caller exits with kExitBadInput).
std::optional<Scenario> load_scenario_or_report(const std::string& path);

/// An option value that must not be empty: `--svg ""` is a usage error, not "not given".
CLI::Validator non_empty(std::string what);

/// The solver options shared by every command that solves (solve, montecarlo): the option
/// values CLI11 cannot store into SolveSettings directly are kept as text until finish().
struct SolverOptionText {
  std::string axes = "paper";
  std::string constraint_form = "paper";
  bool no_index = false;
};

/// Adds --time-limit, --tolerance, --margin, --footprint-radius, --no-index and the fine/coarse
/// options, bound to `settings` and `text` (both must outlive the app).
void add_solver_options(CLI::App* cmd, SolveSettings& settings, SolverOptionText& text,
                        const std::string& time_limit_help);

/// Moves the text options into `settings`; false after reporting a usage error.
bool finish_solver_options(const SolverOptionText& text, SolveSettings& settings);

/// "X,Y" -> point; nullopt unless exactly two finite numbers.
std::optional<Vec2> parse_point(std::string_view text);
/// Comma-separated finite numbers (surrounding spaces allowed); nullopt on anything else.
std::optional<std::vector<double>> parse_numbers(std::string_view text);
/// "X,Y,THETA" (theta in radians) -> pose; nullopt unless exactly three finite numbers.
std::optional<Pose2> parse_pose(std::string_view text);

}  // namespace landsite::cli
