// The exact active-set solver of the node QP (node_qp.hpp has the problem and the method).

#include "miqp/node_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace landsite {
namespace {

// Directions shorter than this fraction of the objective's gradient are zero: below it the
// LP objective could still grow by at most 1e-13 |c| times the box diameter, far below `tol`.
constexpr double kDirectionRel = 1e-13;
// A constraint blocks a step only when the step decreases it by more than this fraction of the
// step's length (smaller decreases stay within the tolerance over the box).
constexpr double kBlockRel = 1e-13;
// Multipliers below -this fraction of the gradient's size are negative; above it they are
// rounding of zero (dropping them would move z by rounding only).
constexpr double kMultiplierRel = 1e-12;

class Solver {
 public:
  explicit Solver(const QpView& qp) noexcept
      : qp_(qp),
        max_iterations_(64 + 8 * static_cast<int>(qp.rows.size())),
        timed_(qp.deadline != std::chrono::steady_clock::time_point::max()) {}

  Vec3 z;
  QpWorkingSet w;
  int iterations = 0;
  bool out_of_time = false;  // stopped at the deadline

  // Counts one iteration's work (a scan of the rows) and reads the clock once kRowsPerClockRead
  // rows have been scanned since the last reading. True once the deadline has passed.
  bool deadline_passed() noexcept {
    if (!timed_) return false;
    work_ += qp_.rows.size() + 1;
    if (work_ < kRowsPerClockRead) return false;
    work_ = 0;
    out_of_time = std::chrono::steady_clock::now() > qp_.deadline;
    return out_of_time;
  }

  Vec3 normal(QpConstraint c) const noexcept {
    Vec3 n;
    if (c.id >= kBoxId) {
      const std::uint32_t j = c.id - kBoxId;
      n = {j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0};
    } else {
      n = qp_.a[c.id];
    }
    return c.side > 0 ? n : -n;
  }
  double rhs(QpConstraint c) const noexcept {
    if (c.id >= kBoxId) {
      const std::uint32_t j = c.id - kBoxId;
      const double lo = j == 0 ? qp_.lo_box.x : j == 1 ? qp_.lo_box.y : qp_.lo_box.t;
      const double hi = j == 0 ? qp_.hi_box.x : j == 1 ? qp_.hi_box.y : qp_.hi_box.t;
      return c.side > 0 ? lo : -hi;
    }
    return c.side > 0 ? qp_.lo[c.id] : -qp_.hi[c.id];
  }
  double tol_of(QpConstraint c) const noexcept {
    return c.id == kBoxId + 2 ? qp_.tol_theta : qp_.tol;
  }
  double slack(QpConstraint c) const noexcept { return dot(normal(c), z) - rhs(c); }

  bool in_working(QpConstraint c) const noexcept {
    for (int i = 0; i < w.size; ++i) {
      if (w.c[static_cast<std::size_t>(i)] == c) return true;
    }
    return false;
  }
  void add(QpConstraint c) noexcept { w.c[static_cast<std::size_t>(w.size++)] = c; }
  void remove(int i) noexcept {
    for (int j = i; j + 1 < w.size; ++j) {
      w.c[static_cast<std::size_t>(j)] = w.c[static_cast<std::size_t>(j + 1)];
    }
    --w.size;
  }

  void clamp_and_filter(Vec3 z_warm, const QpWorkingSet& warm) noexcept {
    z = {std::clamp(z_warm.x, qp_.lo_box.x, qp_.hi_box.x),
         std::clamp(z_warm.y, qp_.lo_box.y, qp_.hi_box.y),
         std::clamp(z_warm.t, qp_.lo_box.t, qp_.hi_box.t)};
    w.size = 0;
    // A subset of an independent set is independent; entries whose bounds changed (the node's
    // new rows) or that the clamp moved off are no longer active and go.
    for (int i = 0; i < warm.size; ++i) {
      const QpConstraint c = warm.c[static_cast<std::size_t>(i)];
      if (std::abs(slack(c)) <= tol_of(c)) add(c);
    }
  }

  // The most violated row side (slack < -tol) and how many sides are violated (0: every row
  // holds). Sets `empty` when a row's interval is empty (lo > hi beyond the tolerance): then
  // nothing can satisfy it.
  int most_violated(QpConstraint& out, bool& empty) const noexcept {
    double worst = 0.0;
    int count = 0;
    empty = false;
    for (std::uint32_t i : qp_.rows) {
      const double v = dot(qp_.a[i], z);
      const double lo = qp_.lo[i];
      const double hi = qp_.hi[i];
      if (lo > hi + qp_.tol) {
        empty = true;
        out = {i, 1};
        return 1;
      }
      const double below = lo - v;  // > 0: the lower side is violated by this much
      const double above = v - hi;
      if (below > qp_.tol) {
        ++count;
        if (below > worst) {
          worst = below;
          out = {i, 1};
        }
      } else if (above > qp_.tol) {
        ++count;
        if (above > worst) {
          worst = above;
          out = {i, -1};
        }
      }
    }
    return count;
  }

  // The largest step along p (up to `limit`) that keeps every enforced constraint satisfied,
  // and the constraint that blocks it (ties: the smallest id, Bland's rule against cycling).
  // In phase 1 a row side that is violated at the start of the step is not enforced.
  double ratio_test(Vec3 p, bool phase1, double limit, QpConstraint& blocker,
                    bool& blocked) const noexcept {
    double best = limit;
    blocked = false;
    const double p_len = norm(p);
    const auto consider = [&](QpConstraint c, double s, double nd, double tol) {
      // s: slack, nd: rate of change of the slack along p.
      if (!(nd < 0.0)) return;
      if (phase1 && s < -tol) return;
      const double alpha = std::max(s, 0.0) / -nd;
      if (alpha < best || (blocked && alpha == best && key(c) < key(blocker))) {
        if (in_working(c)) return;
        best = alpha;
        blocker = c;
        blocked = true;
      }
    };
    for (std::uint32_t i : qp_.rows) {
      const Vec3 a = qp_.a[i];
      const double nd = dot(a, p);
      const double thresh = kBlockRel * p_len * (1.0 + std::abs(a.t));
      if (std::abs(nd) <= thresh) continue;
      const double v = dot(a, z);
      if (nd < 0.0 && std::isfinite(qp_.lo[i])) consider({i, 1}, v - qp_.lo[i], nd, qp_.tol);
      if (nd > 0.0 && std::isfinite(qp_.hi[i])) consider({i, -1}, qp_.hi[i] - v, -nd, qp_.tol);
    }
    const double zv[3] = {z.x, z.y, z.t};
    const double pv[3] = {p.x, p.y, p.t};
    const double lo[3] = {qp_.lo_box.x, qp_.lo_box.y, qp_.lo_box.t};
    const double hi[3] = {qp_.hi_box.x, qp_.hi_box.y, qp_.hi_box.t};
    for (std::uint32_t j = 0; j < 3; ++j) {
      if (std::abs(pv[j]) <= kBlockRel * p_len) continue;
      const double tol = j == 2 ? qp_.tol_theta : qp_.tol;
      if (pv[j] < 0.0) consider({kBoxId + j, 1}, zv[j] - lo[j], pv[j], tol);
      if (pv[j] > 0.0) consider({kBoxId + j, -1}, hi[j] - zv[j], -pv[j], tol);
    }
    return best;
  }

  static std::uint64_t key(QpConstraint c) noexcept {
    return 2 * static_cast<std::uint64_t>(c.id) + (c.side > 0 ? 0 : 1);
  }

  // mu with sum_k mu_k n_k = v over the working normals (least squares when |W| < 3).
  std::array<double, 3> multipliers(Vec3 v) const noexcept {
    std::array<double, 3> mu{0.0, 0.0, 0.0};
    if (w.size == 1) {
      const Vec3 n = normal(w.c[0]);
      mu[0] = dot(n, v) / dot(n, n);
    } else if (w.size == 2) {
      const Vec3 n1 = normal(w.c[0]);
      const Vec3 n2 = normal(w.c[1]);
      const double g11 = dot(n1, n1);
      const double g12 = dot(n1, n2);
      const double g22 = dot(n2, n2);
      const double r1 = dot(n1, v);
      const double r2 = dot(n2, v);
      const double det = g11 * g22 - g12 * g12;
      mu[0] = (r1 * g22 - r2 * g12) / det;
      mu[1] = (g11 * r2 - g12 * r1) / det;
    } else if (w.size == 3) {
      const Vec3 n1 = normal(w.c[0]);
      const Vec3 n2 = normal(w.c[1]);
      const Vec3 n3 = normal(w.c[2]);
      const double det = dot(n1, cross(n2, n3));
      mu[0] = dot(v, cross(n2, n3)) / det;
      mu[1] = dot(n1, cross(v, n3)) / det;
      mu[2] = dot(n1, cross(n2, v)) / det;
    }
    return mu;
  }

  // Constraints that must not be dropped again at this point: dropping one made the very next
  // step block on it at zero length. In exact arithmetic a constraint with a negative multiplier
  // cannot block the step taken once it is dropped (that step moves into its interior), so its
  // multiplier is rounding of zero; without this, such a pair can cycle forever.
  struct Kept {
    std::array<QpConstraint, 3> c{};
    int size = 0;
    bool has(QpConstraint x) const noexcept {
      for (int i = 0; i < size; ++i) {
        if (c[static_cast<std::size_t>(i)] == x) return true;
      }
      return false;
    }
    void add(QpConstraint x) noexcept {
      if (size < 3 && !has(x)) c[static_cast<std::size_t>(size++)] = x;
    }
  };

  // The working entry to drop: the most negative multiplier below -threshold, or after a
  // degenerate (zero-length) step the negative one with the smallest id (Bland); never one in
  // `kept`. -1: none.
  int pick_drop(const std::array<double, 3>& mu, double threshold, bool degenerate,
                const Kept& kept) const noexcept {
    int pick = -1;
    for (int i = 0; i < w.size; ++i) {
      const double m = mu[static_cast<std::size_t>(i)];
      if (!(m < -threshold) || kept.has(w.c[static_cast<std::size_t>(i)])) continue;
      if (pick < 0) {
        pick = i;
      } else if (degenerate) {
        if (key(w.c[static_cast<std::size_t>(i)]) < key(w.c[static_cast<std::size_t>(pick)])) {
          pick = i;
        }
      } else if (m < mu[static_cast<std::size_t>(pick)]) {
        pick = i;
      }
    }
    return pick;
  }

  // After the step alpha p, blocked by `blocker` or not: remember a drop that was undone at once;
  // forget everything once z really moves (re-adding the constraint leaves a step of rounding
  // size only, which must not reset the memory).
  void note_step(Kept& kept, bool& just_dropped, QpConstraint dropped, bool blocked,
                 QpConstraint blocker, double alpha, Vec3 p) const noexcept {
    if (alpha * norm(p) > kBlockRel * (1.0 + norm(z))) {
      kept.size = 0;
    } else if (just_dropped && blocked && blocker == dropped) {
      kept.add(dropped);
    }
    just_dropped = false;
  }

  // c projected onto the null space of the working normals.
  Vec3 project(Vec3 c) const noexcept {
    if (w.size == 0) return c;
    if (w.size == 1) {
      const Vec3 n = normal(w.c[0]);
      return c - n * (dot(c, n) / dot(n, n));
    }
    if (w.size == 2) {
      const Vec3 d = cross(normal(w.c[0]), normal(w.c[1]));
      return d * (dot(c, d) / dot(d, d));
    }
    return {};
  }

  // Phase 1 for one violated side r: the LP max n_r . z over the enforced constraints, stopped
  // as soon as r holds (then r joins the working set). Returns false with `infeasible` set when
  // the LP's optimum stays short of r's bound, or on the iteration guard.
  bool raise(QpConstraint r, bool& infeasible) noexcept {
    infeasible = false;
    const Vec3 c = normal(r);
    const double c_len = norm(c);
    bool degenerate = false;
    Kept kept;
    bool just_dropped = false;
    QpConstraint dropped;
    while (iterations < max_iterations_ && !deadline_passed()) {
      ++iterations;
      const double s_r = slack(r);
      if (s_r >= -tol_of(r)) return true;
      const Vec3 d = project(c);
      if (norm(d) <= kDirectionRel * c_len) {
        // Stationary on W: optimal for the LP unless a multiplier of max c . z is negative
        // (c = -sum mu_k n_k with mu >= 0 at the optimum).
        const auto mu = multipliers(-c);
        const int drop = pick_drop(mu, kMultiplierRel * c_len, degenerate, kept);
        if (drop < 0) {
          infeasible = true;  // the multipliers certify max n_r . z < bound - tol
          return false;
        }
        dropped = w.c[static_cast<std::size_t>(drop)];
        just_dropped = true;
        remove(drop);
        continue;
      }
      const double alpha_r = -s_r / dot(c, d);
      QpConstraint blocker;
      bool blocked = false;
      const double alpha_b = ratio_test(d, true, alpha_r, blocker, blocked);
      if (!blocked) {
        z = z + d * alpha_r;
        if (w.size < 3) add(r);
        return true;
      }
      note_step(kept, just_dropped, dropped, blocked, blocker, alpha_b, d);
      z = z + d * alpha_b;
      add(blocker);
      degenerate = alpha_b == 0.0;
    }
    return false;
  }

  // The step to the minimiser of f on {z + p : n_k . p = 0, k in W} (node_qp.hpp, Phase 2).
  Vec3 eqp_step() const noexcept {
    const Vec2 q = qp_.weights;
    const Vec3 to_target{qp_.target.x - z.x, qp_.target.y - z.y, 0.0};
    if (w.size == 0) return to_target;
    if (w.size == 1) {
      const Vec3 n = normal(w.c[0]);
      if (n.t != 0.0) {
        // theta takes up the row: (x, y) free.
        return {to_target.x, to_target.y, -(n.x * to_target.x + n.y * to_target.y) / n.t};
      }
      // (x, y) on a line, theta unchanged (f does not depend on it).
      const Vec3 b{-n.y, n.x, 0.0};
      const double curv = q.x * b.x * b.x + q.y * b.y * b.y;
      const double t = (q.x * to_target.x * b.x + q.y * to_target.y * b.y) / curv;
      return b * t;
    }
    if (w.size == 2) {
      const Vec3 d = cross(normal(w.c[0]), normal(w.c[1]));
      const double curv = q.x * d.x * d.x + q.y * d.y * d.y;
      if (curv == 0.0) return {};  // the line is theta alone: f is flat along it
      const double t = (q.x * to_target.x * d.x + q.y * to_target.y * d.y) / curv;
      return d * t;
    }
    return {};
  }

  Vec3 gradient() const noexcept {
    return {qp_.weights.x * (z.x - qp_.target.x), qp_.weights.y * (z.y - qp_.target.y), 0.0};
  }

  // Phase 2: primal active set on f from a feasible z. False on the iteration guard.
  bool minimise() noexcept {
    bool at_minimum = false;
    bool degenerate = false;
    Kept kept;
    bool just_dropped = false;
    QpConstraint dropped;
    while (iterations < max_iterations_ && !deadline_passed()) {
      ++iterations;
      if (at_minimum) {
        const Vec3 g = gradient();
        const double g_size = std::max({std::abs(g.x), std::abs(g.y), 1e-300});
        const auto mu = multipliers(g);
        const int drop = pick_drop(mu, kMultiplierRel * g_size, degenerate, kept);
        if (drop < 0) return true;
        dropped = w.c[static_cast<std::size_t>(drop)];
        just_dropped = true;
        remove(drop);
        at_minimum = false;
        continue;
      }
      const Vec3 p = eqp_step();
      QpConstraint blocker;
      bool blocked = false;
      const double alpha = ratio_test(p, false, 1.0, blocker, blocked);
      note_step(kept, just_dropped, dropped, blocked, blocker, alpha, p);
      z = z + p * alpha;
      if (blocked) {
        add(blocker);
        degenerate = alpha == 0.0;
      } else {
        at_minimum = true;
      }
    }
    return false;
  }

  // With (x, y) fixed, move theta to the point of its feasible interval nearest 0. A row that
  // is violated within the tolerance keeps its current value as its bound, so that nothing gets
  // worse; the interval then always contains the current theta.
  void tie_break() noexcept {
    if (z.t == 0.0) return;  // nothing is nearer 0
    double t_lo = qp_.lo_box.t;
    double t_hi = qp_.hi_box.t;
    for (std::uint32_t i : qp_.rows) {
      const Vec3 a = qp_.a[i];
      if (a.t == 0.0) continue;
      const double v_xy = a.x * z.x + a.y * z.y;
      const double v = v_xy + a.t * z.t;
      const double lo = std::min(qp_.lo[i], v);
      const double hi = std::max(qp_.hi[i], v);
      double r_lo = (lo - v_xy) / a.t;
      double r_hi = (hi - v_xy) / a.t;
      if (a.t < 0.0) std::swap(r_lo, r_hi);
      t_lo = std::max(t_lo, r_lo);
      t_hi = std::min(t_hi, r_hi);
    }
    t_lo = std::min(t_lo, z.t);  // rounding of the divisions above
    t_hi = std::max(t_hi, z.t);
    const double t = std::clamp(0.0, t_lo, t_hi);
    if (t == z.t) return;
    z.t = t;
    // Keep the working entries that are still active (those without theta always are).
    QpWorkingSet kept;
    for (int i = 0; i < w.size; ++i) {
      const QpConstraint c = w.c[static_cast<std::size_t>(i)];
      if (std::abs(slack(c)) <= tol_of(c)) kept.c[static_cast<std::size_t>(kept.size++)] = c;
    }
    w = kept;
  }

 private:
  const QpView& qp_;
  int max_iterations_;
  bool timed_;
  std::size_t work_ = 0;  // rows scanned since the clock was last read
};

}  // namespace

QpSolution solve_node_qp(const QpView& qp, Vec3 z_warm, const QpWorkingSet& warm) noexcept {
  Solver s(qp);
  s.clamp_and_filter(z_warm, warm);
  QpSolution out;
  // Phase 1: each round satisfies one more row side and keeps the satisfied ones, so at most
  // 2 |rows| rounds.
  for (;;) {
    QpConstraint r;
    bool empty = false;
    const int violated = s.most_violated(r, empty);
    if (violated == 0) break;
    bool infeasible = false;
    if (empty || !s.raise(r, infeasible)) {
      out.status = (empty || infeasible) ? QpStatus::kInfeasible
                   : s.out_of_time       ? QpStatus::kTimeLimit
                                         : QpStatus::kIterationLimit;
      out.z = s.z;
      out.iterations = s.iterations;
      return out;
    }
    // The others held and were enforced while r was raised: nothing left to scan for (the
    // usual case of a child, whose warm start violates only its new row).
    if (violated == 1) break;
  }
  const bool done = s.minimise();
  if (done) s.tie_break();
  out.status = done            ? QpStatus::kOptimal
               : s.out_of_time ? QpStatus::kTimeLimit
                               : QpStatus::kIterationLimit;
  out.z = s.z;
  out.working = s.w;
  out.cost = node_cost(qp, s.z);
  out.iterations = s.iterations;
  return out;
}

double max_violation(const QpView& qp, Vec3 z) noexcept {
  double worst = 0.0;
  for (std::uint32_t i : qp.rows) {
    const double v = dot(qp.a[i], z);
    worst = std::max({worst, qp.lo[i] - v, v - qp.hi[i]});
  }
  worst = std::max({worst, qp.lo_box.x - z.x, z.x - qp.hi_box.x, qp.lo_box.y - z.y,
                    z.y - qp.hi_box.y, qp.lo_box.t - z.t, z.t - qp.hi_box.t});
  return worst;
}

}  // namespace landsite
