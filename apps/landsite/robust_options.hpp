#pragma once
// The command-line options of landing errors (docs/FORMATS.md "Landing errors"): error bounds
// (--dispersion, --heading-error) and the Gaussian model (--sigma, --sigma-heading), parsed and
// checked into the library's structs; a bad value is a usage error (exit 2).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "landsite/solve.hpp"
#include "landsite/touchdown_errors.hpp"

namespace landsite::cli {

struct ErrorOptionText {
  std::string dispersion;  ///< A,B[,ANGLE_DEG]
  std::optional<double> heading_error_deg;
  std::string sigma;  ///< SX,SY[,RHO]
  std::optional<double> sigma_heading_deg;
  std::optional<double> min_safe_probability;
};

/// --dispersion and --heading-error.
void add_error_bound_options(CLI::App* cmd, ErrorOptionText& text);
/// --sigma and --sigma-heading.
void add_error_model_options(CLI::App* cmd, ErrorOptionText& text);

/// The bounds given (nullopt when neither option is); false after a usage error.
bool finish_error_bounds(const ErrorOptionText& text, std::optional<ErrorBounds>& out);
/// The model given (nullopt when neither option is); false after a usage error.
bool finish_error_model(const ErrorOptionText& text, std::optional<ErrorModel>& out);

/// --min-safe-probability P (if given) with the model: P in (0, 1), the model given, no
/// explicit bounds; stores both into `settings`. False after a usage error.
bool finish_safe_probability(const ErrorOptionText& text, const std::optional<ErrorModel>& model,
                             SolveSettings& settings);

}  // namespace landsite::cli
