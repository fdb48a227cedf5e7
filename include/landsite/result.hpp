#pragma once
/// \file result.hpp
/// What every solve returns, whatever the method (docs/FORMATS.md "Result record"): the status,
/// the verified pose, its offset, the proven bound, method counters and ranked alternatives.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "landsite/geometry.hpp"
#include "landsite/touchdown_errors.hpp"

namespace landsite {

/// How a solve ended (docs/FORMATS.md "status"). Infeasible is an answer, not an error.
enum class Status : std::uint8_t {
  kOptimal,     ///< proven optimal within the stated tolerance
  kFeasible,    ///< a safe pose, not proven optimal
  kInfeasible,  ///< proven: no safe pose exists in the region
  kNoSolution,  ///< the search stopped (limit, time) with no safe pose and no proof
};

/// The solution methods; each has one row in the method table (landsite/methods.hpp) and one
/// solver factory (src/solve/solver_factories.cpp), both checked against kCount at compile time.
enum class Method : std::uint8_t {
  kSweep,   ///< exact nearest safe point at each heading of an even sweep
  kExact,   ///< certified branch and bound over heading intervals
  kFine,    ///< the paper's MIQP, fine search set (hazard face normals)
  kCoarse,  ///< the paper's MIQP, coarse search set (+/- the S axes)
  kCircle,  ///< non-conforming baseline: the lander's enclosing circle
  kCount,   ///< not a method: the number of methods (a new method goes before it)
};

/// How many methods there are.
inline constexpr std::size_t kMethodCount = static_cast<std::size_t>(Method::kCount);

/// Every status, in enumerator order.
inline constexpr std::array<Status, 4> kStatuses{Status::kOptimal, Status::kFeasible,
                                                 Status::kInfeasible, Status::kNoSolution};

/// "optimal", "feasible", "infeasible", "no_solution".
std::string_view to_string(Status s) noexcept;

/// A named method-specific counter (nodes, qp_solves, ...), kept in a fixed array so that
/// filling a result does not allocate.
struct Counter {
  const char* name = nullptr;
  double value = 0.0;
};

/// One more ranked safe pose (the alternatives list).
struct Alternative {
  Pose2 pose;
  double offset = 0.0;
  double clearance = 0.0;
};

/// The same for every method (docs/FORMATS.md "Result record").
struct SolveResult {
  static constexpr std::size_t kMaxCounters = 12;

  Method method = Method::kSweep;
  Status status = Status::kNoSolution;
  Vec2 target;
  std::optional<Pose2> pose;                                ///< a verified safe pose, or none
  double offset = kInf;                                     ///< weighted distance F - L
  double offset_pct = kInf;                                 ///< 100 offset / D_sr
  double bound = std::numeric_limits<double>::quiet_NaN();  ///< proven lower bound, NaN if none
  double clearance = kInf;  ///< from verify, never negative for a returned pose
  double time_ms = 0.0;
  /// The solve's time limit stopped a search (the answer is the best found by then).
  bool time_limit_reached = false;
  std::array<Counter, kMaxCounters> counters{};
  std::size_t counter_count = 0;
  std::vector<Alternative> alternatives;
  /// The error bounds the pose absorbs (robust poses; FORMATS.md "dispersion", "heading_error").
  std::optional<ErrorBounds> error_bounds;
  /// Proven lower bound on P(safe touchdown) (--min-safe-probability); NaN if none.
  double safe_probability_bound = std::numeric_limits<double>::quiet_NaN();

  /// Adds or overwrites a counter (`name` must outlive the result: use a string literal).
  void set_counter(const char* name, double value) noexcept;
  [[nodiscard]] std::optional<double> counter(std::string_view name) const noexcept;
};

}  // namespace landsite
