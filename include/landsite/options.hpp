#pragma once
/// \file options.hpp
/// The option layer: one table of every solve option with its name (the command-line name
/// without dashes, also the key of a server request or a campaign plan), its help text and a
/// parser that stores a value into SolveSettings; and the rule that a method never silently
/// ignores an option (check_settings). Front ends (CLI, server, plans, Python) read options
/// only through this table (docs/design.md "The option layer").

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/methods.hpp"
#include "landsite/settings.hpp"

namespace landsite {

/// One solve option.
struct OptionInfo {
  std::string_view name;        ///< "time-limit": `--time-limit` on the command line
  SolveOption group;            ///< the method table's option this one belongs to
  std::string_view value_name;  ///< "SECONDS"; empty for a flag (no value)
  std::string_view help;        ///< one line
  /// Parses `text` (for a flag: "true" or "false") into `settings`; an error names the
  /// option (item "--name") and says what was expected.
  Expected<void> (*set)(SolveSettings& settings, std::string_view text);

  [[nodiscard]] bool is_flag() const noexcept { return value_name.empty(); }
  /// A list of numbers ("A,B[,ANGLE_DEG]"): a request or plan may give it as a JSON array.
  [[nodiscard]] bool takes_list() const noexcept {
    return value_name.find(',') != std::string_view::npos;
  }
};

/// A finite number, the whole text (a leading '+' and surrounding spaces allowed); nullopt
/// otherwise. How every front end reads a number given as text.
std::optional<double> parse_number(std::string_view text);
/// Comma-separated finite numbers, each read as parse_number reads it; nullopt when any field
/// is not one (an empty field included).
std::optional<std::vector<double>> parse_numbers(std::string_view text);

/// Every solve option except `method`, which selects the row of the method table.
std::span<const OptionInfo> solve_options() noexcept;
/// The option of that name (without dashes); nullptr otherwise.
const OptionInfo* find_solve_option(std::string_view name) noexcept;

/// The options of the method table that `settings` sets (given, not left to their default).
OptionSet options_set(const SolveSettings& settings) noexcept;

/// A usage error naming the method and the option when `settings` sets an option that
/// settings.method does not honour (method table), or when values contradict each other.
Expected<void> check_settings(const SolveSettings& settings);

/// `settings` without the options that `method` does not honour, for harnesses that run one
/// set of options through several methods (each option must be honoured by one of them:
/// check_settings_for_any).
SolveSettings settings_for(const SolveSettings& settings, Method method);
/// A usage error when an option set in `settings` is honoured by none of `methods`.
Expected<void> check_settings_for_any(const SolveSettings& settings,
                                      std::span<const Method> methods);

}  // namespace landsite
