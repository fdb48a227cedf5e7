#pragma once
// Node QP instances whose answer is known by construction (as DAQP's generator does: choose the
// optimum, the active set and the multipliers first, then derive the data), and random ones for
// the cross-check against an independent solver.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "miqp/node_qp.hpp"

namespace landsite::test {

/// A node QP that owns its arrays.
struct OwnedQp {
  Vec2 weights{1.0, 1.0};
  Vec2 target;
  Vec3 lo_box{0.0, 0.0, -0.3};
  Vec3 hi_box{20.0, 20.0, 0.3};
  std::vector<Vec3> a;
  std::vector<double> lo, hi;
  std::vector<std::uint32_t> rows;
  double tol = 1e-10;
  double tol_theta = 1e-12;

  void add(Vec3 coef, double l, double u) {
    rows.push_back(static_cast<std::uint32_t>(a.size()));
    a.push_back(coef);
    lo.push_back(l);
    hi.push_back(u);
  }
  [[nodiscard]] QpView view() const {
    QpView v;
    v.weights = weights;
    v.target = target;
    v.lo_box = lo_box;
    v.hi_box = hi_box;
    v.a = a.data();
    v.lo = lo.data();
    v.hi = hi.data();
    v.rows = rows;
    v.tol = tol;
    v.tol_theta = tol_theta;
    return v;
  }
};

/// An instance and its known optimum.
struct KnownQp {
  OwnedQp qp;
  Vec3 optimum;
};

/// A node QP saved from a solve (tests/miqp/data/*.txt; format in the file's header), with the
/// node's warm start. Rows keep their ids, so that the file reads back bit for bit.
struct SavedQp {
  OwnedQp qp;
  Vec3 z_warm;
  bool ok = false;
};

inline SavedQp load_saved_qp(const std::string& name) {
  const char* dir = std::getenv("LANDSITE_SOURCE_DIR");
  std::ifstream in(std::string(dir ? dir : ".") + "/tests/miqp/data/" + name);
  std::stringstream text;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') text << line << '\n';
  }
  SavedQp s;
  OwnedQp& qp = s.qp;
  int warm = 0;
  std::size_t rows = 0;
  text >> qp.weights.x >> qp.weights.y >> qp.target.x >> qp.target.y;
  text >> qp.lo_box.x >> qp.lo_box.y >> qp.lo_box.t >> qp.hi_box.x >> qp.hi_box.y >> qp.hi_box.t;
  text >> s.z_warm.x >> s.z_warm.y >> s.z_warm.t >> warm >> rows;
  if (!text || warm != 0) return s;
  for (std::size_t i = 0; i < rows; ++i) {
    std::uint32_t id = 0;
    Vec3 a;
    double lo = 0.0;
    double hi = 0.0;
    text >> id >> a.x >> a.y >> a.t >> lo >> hi;
    if (!text) return s;
    if (qp.a.size() <= id) {
      qp.a.resize(id + 1);
      qp.lo.resize(id + 1);
      qp.hi.resize(id + 1);
    }
    qp.a[id] = a;
    qp.lo[id] = lo;
    qp.hi[id] = hi;
    qp.rows.push_back(id);
  }
  qp.tol = 1e-11 * 20.0 + 1e-14 * 20.0;  // what method fine uses on paper_map
  qp.tol_theta = 1e-11;
  s.ok = true;
  return s;
}

class QpGenerator {
 public:
  explicit QpGenerator(std::uint32_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<>(lo, hi)(rng_); }

  /// A row (cos phi, sin phi, a3), the shape of the MIQP's rows.
  Vec3 random_row(double a3_max) {
    const double phi = uniform(-kPi, kPi);
    return {std::cos(phi), std::sin(phi), uniform(-a3_max, a3_max)};
  }

  /// Adds `count` rows that hold at z with slack in [0.05, 3] on both sides (or an open side).
  void add_slack_rows(OwnedQp& qp, Vec3 z, int count) {
    for (int i = 0; i < count; ++i) {
      const Vec3 a = random_row(1.0);
      const double v = dot(a, z);
      const double l = uniform(0.0, 1.0) < 0.2 ? -kInf : v - uniform(0.05, 3.0);
      const double u = uniform(0.0, 1.0) < 0.5 ? kInf : v + uniform(0.05, 3.0);
      qp.add(a, l, u);
    }
  }

  /// Adds one row active at z, with inward normal n (the row holds for n . z' >= n . z):
  /// written as the lower side of a = n or the upper side of a = -n, at random.
  void add_active(OwnedQp& qp, Vec3 n, Vec3 z) {
    const double v = dot(n, z);
    const double width = uniform(0.0, 1.0) < 0.5 ? kInf : uniform(0.1, 5.0);
    if (uniform(0.0, 1.0) < 0.5) {
      qp.add(n, v, v + width);
    } else {
      qp.add(-n, -v - width, -v);
    }
  }

  /// Vertex optimum: three active rows with positive multipliers whose theta components
  /// cancel (f has no theta gradient), so z* is the unique optimum, theta included.
  KnownQp vertex_case(int extra_rows) {
    for (;;) {
      KnownQp k;
      k.qp.weights = {uniform(0.2, 3.0), uniform(0.2, 3.0)};
      const Vec3 z{uniform(4.0, 16.0), uniform(4.0, 16.0), uniform(-0.2, 0.2)};
      Vec3 n1 = random_row(1.0);
      Vec3 n2 = random_row(1.0);
      Vec3 n3 = random_row(1.0);
      const double l1 = uniform(0.2, 2.0);
      const double l2 = uniform(0.2, 2.0);
      // l3 n3.t = -(l1 n1.t + l2 n2.t) with l3 > 0.
      const double rest = l1 * n1.t + l2 * n2.t;
      if (std::abs(rest) < 0.05) continue;
      n3.t = -std::copysign(uniform(0.2, 1.0), rest);
      const double l3 = -rest / n3.t;
      if (std::abs(dot(n1, cross(n2, n3))) < 0.2) continue;
      const Vec3 g = n1 * l1 + n2 * l2 + n3 * l3;  // g.t == 0 up to rounding
      k.qp.target = {z.x - g.x / k.qp.weights.x, z.y - g.y / k.qp.weights.y};
      add_active(k.qp, n1, z);
      add_active(k.qp, n2, z);
      add_active(k.qp, n3, z);
      add_slack_rows(k.qp, z, extra_rows);
      shuffle(k.qp);
      k.optimum = z;
      return k;
    }
  }

  /// f's minimiser fixed by rows without theta (0, 1 or 2 of them, positive multipliers), and
  /// theta left to an interval [t_a, t_b] by rows that involve it: the answer is the point of
  /// the interval nearest 0 (the tie-break).
  KnownQp theta_interval_case(int xy_rows, double t_a, double t_b, int extra_rows) {
    KnownQp k;
    k.qp.weights = {uniform(0.2, 3.0), uniform(0.2, 3.0)};
    const Vec2 xy{uniform(4.0, 16.0), uniform(4.0, 16.0)};
    Vec3 g{0.0, 0.0, 0.0};
    for (int i = 0; i < xy_rows; ++i) {
      Vec3 n = random_row(0.0);
      n.t = 0.0;
      g = g + n * uniform(0.2, 2.0);
      add_active(k.qp, n, {xy.x, xy.y, 0.0});
    }
    k.qp.target = {xy.x - g.x / k.qp.weights.x, xy.y - g.y / k.qp.weights.y};
    // theta >= t_a and theta <= t_b at (x*, y*), by one row each with a theta coefficient.
    Vec3 a = random_row(0.0);
    a.t = uniform(0.3, 1.0);
    k.qp.add(a, a.x * xy.x + a.y * xy.y + a.t * t_a, kInf);
    Vec3 b = random_row(0.0);
    b.t = -uniform(0.3, 1.0);
    k.qp.add(b, b.x * xy.x + b.y * xy.y + b.t * t_b, kInf);
    // Extra rows that hold over the whole interval at (x*, y*).
    for (int i = 0; i < extra_rows; ++i) {
      const Vec3 r = random_row(1.0);
      const double v_a = r.x * xy.x + r.y * xy.y + r.t * t_a;
      const double v_b = r.x * xy.x + r.y * xy.y + r.t * t_b;
      qp_add_around(k.qp, r, std::min(v_a, v_b), std::max(v_a, v_b));
    }
    shuffle(k.qp);
    k.optimum = {xy.x, xy.y, std::clamp(0.0, t_a, t_b)};
    return k;
  }

  /// Infeasible by a Farkas certificate: rows n_1, n_2, n_3 = -(l1 n1 + l2 n2) / l3 with
  /// sum l_k b_k > 0 (sum l_k n_k . z = 0 contradicts it), plus random rows.
  OwnedQp farkas_case(double margin, int extra_rows) {
    OwnedQp qp;
    qp.target = {uniform(0.0, 20.0), uniform(0.0, 20.0)};
    const Vec3 c{uniform(4.0, 16.0), uniform(4.0, 16.0), uniform(-0.2, 0.2)};
    const Vec3 n1 = random_row(1.0);
    const Vec3 n2 = random_row(1.0);
    const double l1 = uniform(0.3, 2.0);
    const double l2 = uniform(0.3, 2.0);
    const double l3 = uniform(0.3, 2.0);
    const Vec3 n3 = (n1 * l1 + n2 * l2) * (-1.0 / l3);
    // Bounds b_k = n_k . c + d_k with l . d = margin: positive margin is infeasible, negative
    // leaves a thin feasible sliver around c.
    const double d1 = uniform(-1.0, 1.0);
    const double d2 = uniform(-1.0, 1.0);
    const double d3 = (margin - l1 * d1 - l2 * d2) / l3;
    qp.add(n1, dot(n1, c) + d1, kInf);
    qp.add(n2, dot(n2, c) + d2, kInf);
    qp.add(n3, dot(n3, c) + d3, kInf);
    add_slack_rows(qp, c, extra_rows);
    shuffle(qp);
    return qp;
  }

  /// Random rows about a random point (feasible) or anywhere (possibly infeasible).
  OwnedQp random_case(int rows, bool feasible) {
    OwnedQp qp;
    qp.weights = {uniform(0.2, 3.0), uniform(0.2, 3.0)};
    qp.target = {uniform(-2.0, 22.0), uniform(-2.0, 22.0)};
    const Vec3 c{uniform(1.0, 19.0), uniform(1.0, 19.0), uniform(-0.25, 0.25)};
    for (int i = 0; i < rows; ++i) {
      const Vec3 a = random_row(1.5);
      const double v = dot(a, c);
      const double base = feasible ? v : v + uniform(-2.0, 2.0);
      const double l = uniform(0.0, 1.0) < 0.15 ? -kInf : base - uniform(0.0, 4.0);
      const double u = uniform(0.0, 1.0) < 0.6 ? kInf : base + uniform(0.0, 4.0);
      qp.add(a, l, u);
    }
    return qp;
  }

 private:
  void qp_add_around(OwnedQp& qp, Vec3 r, double v_min, double v_max) {
    const double l = uniform(0.0, 1.0) < 0.2 ? -kInf : v_min - uniform(0.05, 3.0);
    const double u = uniform(0.0, 1.0) < 0.5 ? kInf : v_max + uniform(0.05, 3.0);
    qp.add(r, l, u);
  }
  void shuffle(OwnedQp& qp) { std::shuffle(qp.rows.begin(), qp.rows.end(), rng_); }

  std::mt19937 rng_;
};

}  // namespace landsite::test
