// The factory table (solver_factories.hpp). A new method adds its row here, after its row in
// the method table (landsite/methods.hpp): the static_assert below fails until it has one.

#include "solve/solver_factories.hpp"

#include <array>
#include <memory>

#include "circle/circle_solver.hpp"
#include "exact/exact_solver.hpp"
#include "exact/sweep_solver.hpp"
#include "miqp/miqp_solver.hpp"

namespace landsite {
namespace {

template <class MethodSolver>
std::unique_ptr<Solver> make(const SolverInputs& in) {
  return std::make_unique<MethodSolver>(in);
}

struct FactoryRow {
  Method method;
  SolverFactory make;
  Method built_as;  // the method whose solver serves this one (itself, unless shared)
};

constexpr auto kFactories = std::to_array<FactoryRow>({
    {Method::kSweep, make<SweepSolver>, Method::kSweep},
    {Method::kExact, make<ExactSolver>, Method::kExact},
    // Fine and coarse are one solver, which reads the search set from the settings' method.
    {Method::kFine, make<MiqpSolver>, Method::kFine},
    {Method::kCoarse, make<MiqpSolver>, Method::kFine},  // one MIQP set-up (Alg. 1) for both
    {Method::kCircle, make<CircleSolver>, Method::kCircle},
});
static_assert(kFactories.size() == kMethodCount, "every Method needs its solver factory");

constexpr bool rows_follow_enum() {
  for (std::size_t i = 0; i < kFactories.size(); ++i) {
    if (static_cast<std::size_t>(kFactories[i].method) != i) return false;
  }
  return true;
}
static_assert(rows_follow_enum(), "solver factories must follow the Method enumerators");

}  // namespace

SolverFactory solver_factory(Method method) noexcept {
  return kFactories[static_cast<std::size_t>(method)].make;
}

Method solver_slot(Method method) noexcept {
  return kFactories[static_cast<std::size_t>(method)].built_as;
}

}  // namespace landsite
