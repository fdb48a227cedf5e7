#pragma once
// The node QP of the MIQP branch and bound. Every binary of a node is fixed by its bounds, so
// the node is a QP in z = (x, y, theta) alone (docs/miqp.md "The node QP solver"):
//
//   minimise   f(z) = 1/2 qx (x - Lx)^2 + 1/2 qy (y - Ly)^2        (Q = diag(qx, qy, 0))
//   and, among the minimisers of f, |theta|                          (ties toward theta = 0)
//   subject to lo_box <= z <= hi_box
//              lo_i <= a_i . z <= hi_i        for i in rows
//
// f has no curvature in theta, so the minimiser of f alone is unique in (x, y) but may be a
// whole interval in theta; the tie-break makes the answer unique (lexicographic objective).
//
// Method: an exact dense primal active-set method on the three variables.
// - Phase 1 (feasibility): while some row is violated, raise the most violated one by the
//   active-set simplex method on the LP  max s a_r . z  over the rows satisfied so far (which
//   stay satisfied); when its maximum stays short of its bound the node is infeasible, and the
//   LP's nonnegative multipliers are the certificate (an honest verdict, never a guess).
// - Phase 2: primal active set on f. The equality-constrained step on a working set W is in
//   closed form in 3D: W = {} moves (x, y) to L; one row with a theta coefficient lets theta
//   absorb any move in (x, y), so (x, y) again goes to L; a row without one restricts (x, y)
//   to a line; two rows leave the line along their cross product. No matrix factorisation,
//   no singular reduced Hessian: where f is flat (theta alone) the step does not move.
// - Tie-break: with (x*, y*) fixed, the feasible theta form an interval (each row gives one);
//   theta goes to the point of it nearest 0.
// Warm start: the parent's solution and working set (Alg. 3 line 7). Allocation-free: all state
// is a few fixed-size arrays on the stack. Tolerances are lengths (rows, x, y) and radians
// (theta bound), given by the caller relative to the scenario's scale.

#include <array>
#include <chrono>
#include <cstdint>
#include <span>

#include "landsite/geometry.hpp"
#include "miqp/vec3.hpp"

namespace landsite {

/// Constraint ids: a row index, or kBoxId + j for the bound on variable j (0 x, 1 y, 2 theta).
inline constexpr std::uint32_t kBoxId = 0xFFFFFFF0u;

/// One side of a constraint: side +1 is `a . z >= lo`, side -1 is `a . z <= hi`.
struct QpConstraint {
  std::uint32_t id = 0;
  std::int8_t side = 1;
  constexpr bool operator==(const QpConstraint&) const = default;
};

/// Linearly independent constraints held active (at most 3 in 3D).
struct QpWorkingSet {
  std::array<QpConstraint, 3> c{};
  int size = 0;
};

/// The data of one node QP; the arrays are owned by the caller and indexed by row id.
struct QpView {
  Vec2 weights{1.0, 1.0};  ///< qx, qy > 0
  Vec2 target;             ///< L
  Vec3 lo_box;             ///< bounds on z; lo_box <= hi_box
  Vec3 hi_box;
  const Vec3* a = nullptr;              ///< row coefficients
  const double* lo = nullptr;           ///< row lower bounds (may be -inf)
  const double* hi = nullptr;           ///< row upper bounds (may be +inf)
  std::span<const std::uint32_t> rows;  ///< the rows of this node
  double tol = 1e-10;        ///< feasibility tolerance of rows and of the x, y bounds (a length)
  double tol_theta = 1e-12;  ///< feasibility tolerance of the theta bounds (radians)
  /// Stop with kTimeLimit once this time has passed. Read after every kRowsPerClockRead rows
  /// of work (each iteration scans every row once), so a long QP on a large map ends within
  /// microseconds of it while a small one reads the clock rarely (docs/miqp.md "Time limit").
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Rows scanned between two readings of the clock by the node QP: at a few nanoseconds a row,
/// about 10-40 microseconds of work, against some 25 ns a reading.
inline constexpr std::size_t kRowsPerClockRead = 8192;

enum class QpStatus : std::uint8_t {
  kOptimal,         ///< z is optimal (within the tolerances)
  kInfeasible,      ///< proven: no z satisfies every constraint within the tolerances
  kIterationLimit,  ///< stopped (cycling guard); z is feasible for phase 2, otherwise meaningless
  kTimeLimit,       ///< stopped at QpView::deadline; z is meaningless
};

struct QpSolution {
  QpStatus status = QpStatus::kInfeasible;
  Vec3 z;
  QpWorkingSet working;  ///< active at z; warm start for the children
  double cost = 0.0;     ///< f(z)
  int iterations = 0;
};

/// Solves the node QP from `z_warm` (clamped into the box) and `warm` (entries that are not
/// active at z_warm are dropped). noexcept and allocation-free.
QpSolution solve_node_qp(const QpView& qp, Vec3 z_warm, const QpWorkingSet& warm) noexcept;

/// f(z) of the view.
inline double node_cost(const QpView& qp, Vec3 z) noexcept {
  const double dx = z.x - qp.target.x;
  const double dy = z.y - qp.target.y;
  return 0.5 * (qp.weights.x * dx * dx + qp.weights.y * dy * dy);
}

/// The largest violation at z over the rows and the box (0 when every constraint holds), each
/// in its own units (lengths; radians for the theta bounds); for tests and checks.
double max_violation(const QpView& qp, Vec3 z) noexcept;

}  // namespace landsite
