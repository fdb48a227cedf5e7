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

std::unique_ptr<Solver> make_sweep(const SolverInputs& in) {
  return std::make_unique<SweepSolver>(in.scenario, in.index);
}

// The exact method's interval bound uses the growth of a grown map (docs/certificate.md 8.1).
std::unique_ptr<Solver> make_exact(const SolverInputs& in) {
  auto solver = std::make_unique<ExactSolver>(in.scenario, in.index);
  if (in.growth != nullptr) solver->set_hazard_growth(in.growth->base, in.growth->shape);
  return solver;
}

// Fine and coarse are one solver, which reads the search set from the settings' method.
std::unique_ptr<Solver> make_miqp(const SolverInputs& in) {
  return std::make_unique<MiqpSolver>(in.scenario, in.index);
}

std::unique_ptr<Solver> make_circle(const SolverInputs& in) {
  return std::make_unique<CircleSolver>(in.scenario, in.index);
}

struct FactoryRow {
  Method method;
  SolverFactory make;
  Method built_as;  // the method whose solver serves this one (itself, unless shared)
};

constexpr auto kFactories = std::to_array<FactoryRow>({
    {Method::kSweep, make_sweep, Method::kSweep},
    {Method::kExact, make_exact, Method::kExact},
    {Method::kFine, make_miqp, Method::kFine},
    {Method::kCoarse, make_miqp, Method::kFine},  // one MIQP set-up (Alg. 1) for both
    {Method::kCircle, make_circle, Method::kCircle},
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
