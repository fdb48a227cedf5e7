#pragma once
// The keys of a plan's option set and what they set in SolveSettings: the names of the solve
// options of `landsite solve` without their dashes, with values parsed as the command line does.

#include <optional>
#include <string>
#include <string_view>

#include "landsite/expected.hpp"
#include "landsite/solve.hpp"

namespace landsite::campaign {

/// Sets option `key` (e.g. "margin", "time-limit") to `text` in `settings`. Fails (kUsage) on an
/// unknown key (the detail lists the known ones) or a bad value; the item is empty, the caller
/// names it.
std::optional<Error> set_solve_option(SolveSettings& settings, std::string_view key,
                                      std::string_view text);

}  // namespace landsite::campaign
