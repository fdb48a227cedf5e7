#pragma once
// Alg. 3 of the paper: depth-first branch and bound over the binaries of one MIQP instance.
//
// Level d of the tree decides pair levels[d] (Gamma order, farthest hazard first); the children
// of a node activate that pair's directions one at a time in the lateral (gamma) order. All
// binaries start at [-tau, tau]; activating one sets it to [1 - tau, 1 + tau] (Eq. 14). A node
// is explored only if its QP is feasible and cheaper than the incumbent V (line 9); a leaf is
// accepted only at full depth (line 10); each accepted leaf shrinks the budget Lambda by zeta
// (line 11); the search stops when more than Lambda node QPs were solved (line 4) or the tree
// is exhausted. With an unlimited budget the search is exact for the tree: it returns the
// cheapest leaf (one direction per pair), which tests check against enumeration.
//
// Departures from the print, to implement its intent: line 10 tests mu = size(l_bar), the
// number of binaries; full depth is the number of pairs. Lines 17-18 read the Gamma entry of
// the level below the popped node's own; we take the level the popped node decided.
//
// Node QPs in compressed form: a binary b enters only its own rows, so with eps_b fixed to
// [e_lo, e_hi] a row l <= a . x - D eps <= u becomes l + D e_lo <= a . x <= u + D e_hi (exact
// for the paper form; for the vertex form, whose rows share eps, a relaxation by at most
// 2 D tau).
//
// Exact shortcuts (they change the work, never the answer):
// - Rows that cannot bind inside the relevant box are left out of the node QPs. The relevant
//   box is the pose bounds, and once an incumbent V exists their intersection with the box
//   around the sublevel set {f < V}: a node whose QP without those rows costs >= V is pruned
//   as it would be with them, and one that costs < V has its solution inside the box, where
//   the rows left out hold. A new row that cannot hold anywhere in the box prunes its node
//   without a QP.
// - A child whose warm start (the parent's solution) satisfies its new rows has that solution
//   as its optimum (the parent's optimum is feasible for the smaller set): no QP is solved.

#include <chrono>
#include <cstdint>
#include <vector>

#include "miqp/formulation.hpp"
#include "miqp/node_qp.hpp"

namespace landsite {

struct BnbSettings {
  double iteration_factor = 20.0;  ///< Lambda = iteration_factor x depth (Sec. IV); inf: exact
  double zeta = 0.5;               ///< Alg. 3 line 11
  double tol = 1e-10;              ///< node QP feasibility tolerance (a length)
  double tol_theta = 1e-12;        ///< node QP theta-bound tolerance (radians)
  /// Stop at this time (checked every few nodes); max() means never.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

struct BnbResult {
  bool found = false;      ///< a full-depth leaf was accepted
  Vec3 z;                  ///< its (F_x, F_y, theta_F/R)
  double cost = 0.0;       ///< f(z) = 1/2 offset^2 (weighted)
  long nodes = 0;          ///< node QPs visited (the paper's lambda)
  long qp_solves = 0;      ///< of those, the ones the warm start did not settle
  long qp_limits = 0;      ///< node QPs stopped by the solver's cycling guard (treated as pruned)
  int depth = 0;           ///< number of levels (pairs)
  bool exhausted = false;  ///< the whole tree was searched (not stopped by Lambda or time)
};

/// Reusable workspace of Alg. 3: sized by the first instances, then allocation-free.
class BranchAndBound {
 public:
  BnbResult run(const MiqpInstance& instance, const BnbSettings& settings);

 private:
  struct Node {
    std::uint32_t level = 0;  ///< pairs levels[0 .. level) are decided
    std::uint32_t nu = 0;     ///< lateral position of the direction chosen at level - 1
    Vec3 z_warm;              ///< the parent's solution (Alg. 3 line 15)
    QpWorkingSet w_warm;
  };

  void set_binary(const MiqpInstance& inst, std::uint32_t b, bool active) noexcept;
  void push_level(const MiqpInstance& inst, std::uint32_t level, std::uint32_t b);
  void pop_level(const MiqpInstance& inst, std::uint32_t level) noexcept;
  // Row ranges over the relevant box [box_lo_, box_hi_], then the node QP rows rebuilt for the
  // levels now active.
  // Sizes the per-row arrays for n_rows rows. The first growth on a large map touches
  // megabytes of fresh pages (tens of milliseconds of page faults; a fault costs microseconds
  // on a virtual machine), so it grows in steps of kRowsPerGrowthStep rows (57 bytes each,
  // some 14 pages a step) with a clock reading between. False when the deadline passed first.
  static constexpr std::size_t kRowsPerGrowthStep = 1024;
  bool size_workspace(std::size_t n_rows);
  // False (live_ incomplete) when the deadline passed first.
  bool rebuild_rows(const MiqpInstance& inst);
  // The deadline has passed, read at every kRowsPerClockRead-th step r of a loop over rows.
  [[nodiscard]] bool out_of_time(std::size_t r) const noexcept;
  // The row can bind inside the relevant box with its current bounds.
  [[nodiscard]] bool needed(std::size_t r) const noexcept {
    return v_min_[r] < lo_[r] || v_max_[r] > hi_[r];
  }

  std::vector<Vec3> a_;
  std::vector<double> lo_, hi_;
  std::vector<double> v_min_, v_max_;       // row value range over the relevant box
  std::vector<std::uint8_t> in_base_;       // row is in the node QPs even with its binary at 0
  std::vector<std::uint32_t> live_;         // rows of the current node QP: base, then per level
  std::vector<std::uint32_t> level_begin_;  // live_ size before each level's rows
  std::vector<std::uint32_t> level_binary_;
  std::uint32_t active_levels_ = 0;  // levels 0 .. active_levels_ - 1 have a binary set
  Vec3 box_lo_, box_hi_;             // the relevant box
  std::vector<Node> stack_;
  std::chrono::steady_clock::time_point deadline_;
  bool timed_ = false;
};

}  // namespace landsite
