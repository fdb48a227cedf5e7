#pragma once
// Which solver answers which method (docs/design.md "Adding a method"): one factory per Method,
// in enumerator order, the table's size checked against Method::kCount at compile time.

#include "core/solver.hpp"
#include "landsite/result.hpp"

namespace landsite {

/// The factory of `method`'s solver.
SolverFactory solver_factory(Method method) noexcept;
/// The method whose solver answers `method`: itself, or the one it shares a solver with (fine
/// and coarse share the MIQP's set-up), so that a planner builds each solver once.
Method solver_slot(Method method) noexcept;

}  // namespace landsite
