// Alg. 3: depth-first branch and bound (branch_and_bound.hpp has the scheme).

#include "miqp/branch_and_bound.hpp"

#include <algorithm>
#include <cmath>

namespace landsite {

void BranchAndBound::set_binary(const MiqpInstance& inst, std::uint32_t b, bool active) noexcept {
  // Eq. 14: eps_b in [-tau, tau] (inactive) or [1 - tau, 1 + tau] (active).
  const double e_lo = active ? 1.0 - inst.tau : -inst.tau;
  const double e_hi = active ? 1.0 + inst.tau : inst.tau;
  const MiqpBinary& bin = inst.binaries[b];
  for (std::uint32_t r = bin.row_begin; r < bin.row_end; ++r) {
    lo_[r] = inst.rows[r].l + inst.big_m * e_lo;
    hi_[r] = inst.rows[r].u + inst.big_m * e_hi;
  }
}

void BranchAndBound::push_level(const MiqpInstance& inst, std::uint32_t level, std::uint32_t b) {
  level_begin_[level] = static_cast<std::uint32_t>(live_.size());
  level_binary_[level] = b;
  active_levels_ = level + 1;
  set_binary(inst, b, true);
  const MiqpBinary& bin = inst.binaries[b];
  for (std::uint32_t r = bin.row_begin; r < bin.row_end; ++r) {
    if (!in_base_[r] && needed(r)) live_.push_back(r);
  }
}

void BranchAndBound::pop_level(const MiqpInstance& inst, std::uint32_t level) noexcept {
  set_binary(inst, level_binary_[level], false);
  live_.resize(level_begin_[level]);
  active_levels_ = level;
}

bool BranchAndBound::out_of_time(std::size_t r) const noexcept {
  return timed_ && r % kRowsPerClockRead == 0 && std::chrono::steady_clock::now() > deadline_;
}

bool BranchAndBound::size_workspace(std::size_t n_rows) {
  // Reserving maps memory without touching it; the pages are touched by the resizes, in steps.
  for (auto* v : {&lo_, &hi_, &v_min_, &v_max_}) v->reserve(n_rows);
  a_.reserve(n_rows);
  in_base_.reserve(n_rows);
  while (a_.size() < n_rows) {
    if (timed_ && std::chrono::steady_clock::now() > deadline_) return false;
    const std::size_t next = std::min(n_rows, a_.size() + kRowsPerGrowthStep);
    for (auto* v : {&lo_, &hi_, &v_min_, &v_max_}) v->resize(next);
    a_.resize(next);
    in_base_.resize(next);
  }
  for (auto* v : {&lo_, &hi_, &v_min_, &v_max_}) v->resize(n_rows);
  a_.resize(n_rows);
  in_base_.resize(n_rows);
  return true;
}

bool BranchAndBound::rebuild_rows(const MiqpInstance& inst) {
  const double lo_eps = -inst.tau;  // a binary at 0: eps in [-tau, tau] (Eq. 14)
  const double hi_eps = inst.tau;
  live_.clear();
  for (std::size_t r = 0; r < inst.rows.size(); ++r) {
    if (out_of_time(r)) return false;
    const Vec3 a = a_[r];
    // The row's range over the relevant box (interval arithmetic, exact up to rounding).
    const auto range = [](double coef, double lo, double hi) {
      return std::pair{std::min(coef * lo, coef * hi), std::max(coef * lo, coef * hi)};
    };
    const auto [x0, x1] = range(a.x, box_lo_.x, box_hi_.x);
    const auto [y0, y1] = range(a.y, box_lo_.y, box_hi_.y);
    const auto [t0, t1] = range(a.t, box_lo_.t, box_hi_.t);
    v_min_[r] = x0 + y0 + t0;
    v_max_[r] = x1 + y1 + t1;
    const MiqpRow& row = inst.rows[r];
    const bool base =
        v_min_[r] < row.l + inst.big_m * lo_eps || v_max_[r] > row.u + inst.big_m * hi_eps;
    in_base_[r] = base ? 1 : 0;
    if (base) live_.push_back(static_cast<std::uint32_t>(r));
  }
  for (std::uint32_t level = 0; level < active_levels_; ++level) {
    level_begin_[level] = static_cast<std::uint32_t>(live_.size());
    const MiqpBinary& bin = inst.binaries[level_binary_[level]];
    for (std::uint32_t r = bin.row_begin; r < bin.row_end; ++r) {
      if (!in_base_[r] && needed(r)) live_.push_back(r);
    }
  }
  return true;
}

BnbResult BranchAndBound::run(const MiqpInstance& inst, const BnbSettings& settings) {
  const std::size_t n_rows = inst.rows.size();
  const auto depth = static_cast<std::uint32_t>(inst.levels.size());
  deadline_ = settings.deadline;
  timed_ = deadline_ != std::chrono::steady_clock::time_point::max();
  BnbResult res;
  res.depth = static_cast<int>(depth);
  if (!size_workspace(n_rows)) return res;
  live_.clear();
  live_.reserve(n_rows);
  level_begin_.resize(depth);
  level_binary_.resize(depth);
  stack_.clear();
  stack_.reserve(depth + 2);

  // The set-up is O(rows) like a node QP and reads the clock as often (a set-up cut short
  // leaves nothing behind: the next run starts with this same set-up).
  // Alg. 2 line 4 / Eq. 14: every binary starts deactivated.
  for (std::uint32_t b = 0; b < inst.binaries.size(); ++b) {
    if (out_of_time(b)) return res;
    set_binary(inst, b, false);
  }
  for (std::size_t r = 0; r < n_rows; ++r) a_[r] = inst.rows[r].a;
  active_levels_ = 0;
  box_lo_ = inst.lo;
  box_hi_ = inst.hi;
  if (!rebuild_rows(inst)) return res;

  QpView view;
  view.weights = inst.weights;
  view.target = inst.target;
  view.lo_box = inst.lo;
  view.hi_box = inst.hi;
  view.a = a_.data();
  view.lo = lo_.data();
  view.hi = hi_.data();
  view.tol = settings.tol;
  view.tol_theta = settings.tol_theta;
  view.deadline = settings.deadline;

  double best_cost = kInf;  // V
  double budget = std::isinf(settings.iteration_factor)
                      ? kInf
                      : settings.iteration_factor * static_cast<double>(depth);  // Lambda
  long lambda = 0;
  const bool timed = settings.deadline != std::chrono::steady_clock::time_point::max();

  // Alg. 2 line 7 / Alg. 3 line 2: the root, warm-started at z0 = (L, 0).
  stack_.push_back(Node{0, 0, Vec3{inst.target.x, inst.target.y, 0.0}, QpWorkingSet{}});

  // Alg. 3 lines 17-24: replace the top node by its next sibling, or pop to its parent and
  // try the parent's next sibling. False when the tree is exhausted.
  const auto backtrack = [&]() {
    while (!stack_.empty()) {
      const Node node = stack_.back();
      stack_.pop_back();
      if (node.level == 0) return false;
      const std::uint32_t lvl = node.level - 1;
      pop_level(inst, lvl);  // line 22: deactivate the direction tried at this level
      const MiqpPair& pair = inst.pairs[inst.levels[lvl]];
      if (node.nu + 1 < pair.binary_end - pair.binary_begin) {
        Node sibling = node;  // same warm start: the parent's solution (line 24)
        sibling.nu = node.nu + 1;
        push_level(inst, lvl, inst.lateral[pair.binary_begin + sibling.nu]);  // line 23
        stack_.push_back(sibling);
        return true;
      }
    }
    return false;
  };

  bool exhausted = false;
  while (!stack_.empty()) {
    if (static_cast<double>(lambda) > budget) break;  // line 4
    // Every node: one node QP can take tens of microseconds on a large map, so reading the
    // clock (tens of nanoseconds) only every few nodes let --time-limit overshoot.
    if (timed && std::chrono::steady_clock::now() > settings.deadline) {
      break;
    }
    ++lambda;                         // line 5
    const Node node = stack_.back();  // line 6
    // Lines 7-8: the node QP, warm-started from the parent.
    bool feasible = false;
    Vec3 z;
    QpWorkingSet working;
    bool settled = false;
    if (node.level > 0) {
      const MiqpBinary& bin = inst.binaries[level_binary_[node.level - 1]];
      bool warm_ok = true;
      bool impossible = false;
      for (std::uint32_t r = bin.row_begin; r < bin.row_end; ++r) {
        const double v = dot(a_[r], node.z_warm);
        if (lo_[r] - v > settings.tol || v - hi_[r] > settings.tol) warm_ok = false;
        if (v_max_[r] < lo_[r] - settings.tol || v_min_[r] > hi_[r] + settings.tol) {
          impossible = true;  // the row cannot hold anywhere in the relevant box
        }
      }
      if (impossible) {
        settled = true;
      } else if (warm_ok) {
        settled = true;
        feasible = true;
        z = node.z_warm;
        working = node.w_warm;
      }
    }
    if (!settled) {
      view.rows = live_;
      const QpSolution sol = solve_node_qp(view, node.z_warm, node.w_warm);
      // One QP over the many live rows of a large map can outlast a short limit: it reads the
      // clock itself and stops, and so does the search (the node is neither pruned nor taken).
      if (sol.status == QpStatus::kTimeLimit) break;
      ++res.qp_solves;
      if (sol.status == QpStatus::kIterationLimit) ++res.qp_limits;
      feasible = sol.status == QpStatus::kOptimal;
      z = sol.z;
      working = sol.working;
    }
    const double cost = feasible ? node_cost(view, z) : kInf;
    if (feasible && cost < best_cost) {  // line 9
      if (node.level == depth) {         // line 10: a full-depth leaf
        best_cost = cost;                // line 11
        res.z = z;
        res.found = true;
        budget *= settings.zeta;
        // Only the box about {f < V} matters from now on (branch_and_bound.hpp).
        const double reach = std::sqrt(2.0 * cost);
        const double hx = reach / std::sqrt(inst.weights.x) + settings.tol;
        const double hy = reach / std::sqrt(inst.weights.y) + settings.tol;
        box_lo_ = {std::max(inst.lo.x, inst.target.x - hx), std::max(inst.lo.y, inst.target.y - hy),
                   inst.lo.t};
        box_hi_ = {std::min(inst.hi.x, inst.target.x + hx), std::min(inst.hi.y, inst.target.y + hy),
                   inst.hi.t};
        if (!rebuild_rows(inst)) break;  // the deadline: the leaf is kept
        if (!backtrack()) {              // line 12: goto 17
          exhausted = true;
          break;
        }
      } else {
        // Lines 13-15: activate the first direction (lateral order) of the next level's pair.
        const std::uint32_t lvl = node.level;
        const MiqpPair& pair = inst.pairs[inst.levels[lvl]];
        push_level(inst, lvl, inst.lateral[pair.binary_begin]);
        stack_.push_back(Node{lvl + 1, 0, z, working});
      }
    } else if (!backtrack()) {  // line 16: goto 17
      exhausted = true;
      break;
    }
  }
  // No level is undone one by one: every run starts by deactivating every binary, and popping
  // a search stopped thousands of levels deep took a millisecond past the deadline.
  stack_.clear();
  active_levels_ = 0;
  res.cost = best_cost;
  res.nodes = lambda;
  res.exhausted = exhausted;
  return res;
}

}  // namespace landsite
