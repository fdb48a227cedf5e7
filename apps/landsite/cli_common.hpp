#pragma once
// What every subcommand shares: loading a scenario with a message naming the file, the item and
// the reason; parsing points and poses; the exit codes of FORMATS.md.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"
#include "landsite/io.hpp"
#include "landsite/options.hpp"  // parse_numbers
#include "landsite/solve.hpp"

namespace landsite::cli {

inline constexpr int kExitOk = 0;        ///< every target got a safe pose / the pose is safe
inline constexpr int kExitNoPose = 1;    ///< some target got none / the pose overlaps
inline constexpr int kExitBadInput = 2;  ///< bad input or usage

/// "landsite: error: <file>: <item>: <reason>" on stderr.
void report_error(std::string_view file, const Error& error);
/// "landsite: error: <message>" on stderr.
void report_usage(std::string_view message);

/// Loads and validates a scenario and the extra GIS layers of hazards (read_scenario,
/// landsite/frontend.hpp), printing its warnings; on failure prints the error and returns
/// nullopt (the caller exits with kExitBadInput).
std::optional<Scenario> load_scenario_or_report(
    const std::string& path, std::span<const std::filesystem::path> hazard_layers = {});

/// The path of a bundled example scenario (`paper_map.json`): the installed copy,
/// <prefix>/share/landsite/examples/NAME found from the executable's own place, else the source
/// tree's examples/ (the executable in the build tree). docs/install.md.
std::string bundled_example(std::string_view name);

/// An option value that must not be empty: `--svg ""` is a usage error, not "not given".
CLI::Validator non_empty(std::string what);

/// A number > 0 and finite, refused with a short message ("must be a positive finite number,
/// not '0'") where CLI::PositiveNumber prints its range, a 300-digit DBL_MAX.
CLI::Validator positive_number();

/// Adds every solve option of the option table (landsite/options.hpp) to `cmd`, storing into
/// `settings` (which must outlive the app). A bad value is a usage error naming the option.
void add_solver_options(CLI::App* cmd, SolveSettings& settings);
/// Only the named rows of the option table (verify's --dispersion and --heading-error).
void add_solver_options(CLI::App* cmd, SolveSettings& settings,
                        std::initializer_list<std::string_view> names);

/// `--method`: the method table's names in the help text.
CLI::Option* add_method_option(CLI::App* cmd, std::string& method);
/// `--methods M,...` for commands that run several methods.
CLI::Option* add_methods_option(CLI::App* cmd, std::string& methods);

/// Parses `name` into settings.method and checks the settings against the method table
/// (check_settings); false after reporting a usage error.
bool finish_solver_options(std::string_view name, SolveSettings& settings);
/// The same for several methods: every option set must be used by one of them.
bool finish_solver_options(std::span<const Method> methods, const SolveSettings& settings);

/// "X,Y" -> point; nullopt unless exactly two finite numbers.
std::optional<Vec2> parse_point(std::string_view text);
/// "X,Y,THETA" (theta in radians) -> pose; nullopt unless exactly three finite numbers.
std::optional<Pose2> parse_pose(std::string_view text);

}  // namespace landsite::cli
