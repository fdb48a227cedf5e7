#pragma once
// The Markdown pieces of every report: the summary tables and the settings list.

#include <string>

#include "experiments/summary.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

/// `v` with `digits` decimals, or "-" when it is not finite (an empty sample).
std::string format_fixed(double v, int digits = 3);

/// Markdown tables of the summary: per method, paired, gap to the optimum (when exact ran).
std::string summary_tables_markdown(const Summary& summary);

/// The settings as a Markdown bullet list.
std::string settings_markdown(const SolveSettings& settings);

}  // namespace landsite::experiments
