#pragma once
/// \file solve.hpp
/// One interface for every method: a `Planner` is set up once per scenario (it allocates and
/// indexes), then `solve(target, settings)` returns a `SolveResult` for each target, whatever
/// the method, so callers never branch on it. Every returned pose has passed `verify`.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"
#include "landsite/touchdown_errors.hpp"

namespace landsite {

/// How a solve ended (FORMATS.md "status"). Infeasible is an answer, not an error.
enum class Status : std::uint8_t {
  kOptimal,     ///< proven optimal within the stated tolerance
  kFeasible,    ///< a safe pose, not proven optimal
  kInfeasible,  ///< proven: no safe pose exists in the region
  kNoSolution,  ///< the search stopped (limit, time) with no safe pose and no proof
};

/// The solution methods.
enum class Method : std::uint8_t {
  kSweep,   ///< exact nearest safe point at each heading of an even sweep
  kExact,   ///< certified branch and bound over heading intervals
  kFine,    ///< the paper's MIQP, fine search set (hazard face normals)
  kCoarse,  ///< the paper's MIQP, coarse search set (+/- the S axes)
  kCircle,  ///< non-conforming baseline: the lander's enclosing circle
};

std::string_view to_string(Status s) noexcept;
std::string_view to_string(Method m) noexcept;
/// "sweep", "exact", "fine", "coarse", "circle"; nullopt otherwise.
std::optional<Method> parse_method(std::string_view name) noexcept;

/// Settings of the paper's MIQP (Sec. III-IV); defaults are the paper's.
struct MiqpSettings {
  int reference_angles = 18;  ///< theta_R/S = 0, 360/N, ... degrees (paper: 18 x 20 deg)
  std::optional<double> reference_angle_deg;  ///< solve this one reference angle only
  double iteration_factor = 20.0;             ///< Lambda = iteration_factor x tree depth
  double zeta = 0.5;                     ///< Alg. 3 line 11: Lambda <- zeta Lambda per incumbent
  double tau = 1.11e-13;                 ///< feasibility tolerance of the relaxed binaries
  double big_m = 0.0;                    ///< D_i; 0 means D_sr
  double upper_bound = 0.0;              ///< D_sr of Eq. 10c; 0 means the region's longest side
  double attitude_half_range_rad = 0.0;  ///< Eq. 10b bound; 0 means half the reference step
  bool complete_axes = false;            ///< add the lander's normals (beyond the paper)
  bool prune = false;                    ///< drop hazard pairs that cannot touch near L
  bool vertex_form = false;              ///< one row per lander vertex (DESIGN.md)
};

/// Read, never written, during a solve.
struct SolveSettings {
  /// The certified optimum over every heading unless another method is asked for.
  Method method = Method::kExact;
  int headings = 360;             ///< sweep: headings 0, 2 pi / N, ...
  double time_limit_s = kInf;     ///< wall-clock limit per target
  double tolerance = 1e-6;        ///< optimality tolerance, a fraction of D_sr
  double margin = 0.0;            ///< hazards grown by this distance (scenario units)
  double footprint_radius = 0.0;  ///< circle: radius; 0 means the lander's enclosing radius
  int alternatives = 0;           ///< extra ranked poses to report
  double separation = 0.0;        ///< minimum distance between ranked poses
  bool use_index = true;          ///< query hazards through the spatial index (tests: off)
  MiqpSettings miqp;
  /// Robust poses (--dispersion, --heading-error): safe for every touchdown within the bounds
  /// (docs/certificate.md "Robust poses"); unset: the aim point and heading are exact.
  std::optional<ErrorBounds> error_bounds;
  /// Gaussian touchdown errors (--sigma, --sigma-heading); with min_safe_probability the
  /// solve returns the closest pose whose P(safe touchdown) is proven at least that.
  std::optional<ErrorModel> error_model;
  std::optional<double> min_safe_probability;  ///< in (0, 1); needs error_model
};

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

/// The same for every method (FORMATS.md "Result record").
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

/// Set up once per scenario; solve many targets. Not thread-safe: use one Planner per thread.
class Planner {
 public:
  /// Preconditions: validate(scenario) holds (the loader guarantees it).
  explicit Planner(Scenario scenario);
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  [[nodiscard]] const Scenario& scenario() const noexcept;

  /// The safe pose closest to `target` by the chosen method; the pose (if any) has passed
  /// verify, and `clearance` comes from it.
  SolveResult solve(Vec2 target, const SolveSettings& settings);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace landsite
