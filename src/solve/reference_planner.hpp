#pragma once
// The reference that tests and benchmarks compare the spatial index against: a Planner that
// scans every hazard instead of querying the index (both give the same answers; slow on large
// maps). Not part of the public API: a user never needs it (`landsite solve --no-index` is the
// command line's way to it).

#include "landsite/solve.hpp"

namespace landsite {

/// A Planner of `scenario` whose every solver scans every hazard.
Planner make_scanning_planner(Scenario scenario);

}  // namespace landsite
