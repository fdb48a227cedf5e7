#pragma once
// The paper's mixed-integer QP (Nelson & Schaub, Sec. II.C-III, Eqs. 10-15, Algs. 1-2).
//
// Variables: x = (F_x, F_y, theta) with theta = theta_F/R, the attitude relative to the
// reference frame R, which is rotated by the fixed reference angle theta_R/S from S; and one
// binary eps_b per (lander piece h, hazard k, search direction n) ("beta" in the paper).
//
//   minimise   1/2 qx (F_x - L_x)^2 + 1/2 qy (F_y - L_y)^2                    (Eq. 1, Eq. 13a)
//   subject to r_min <= F <= r_max,  -w <= theta <= w                         (Eq. 10a, 10b)
//              l_b <= n . F + a3_b theta - D eps_b <= u_b   for every row     (Eq. 10c)
//              1 <= sum_n eps_hk,n <= beta_max              for every (h, k)  (Eq. 10d)
//              eps in {0, 1}                                                  (Eq. 13c)
//
// Each row is Eq. 8 with the lander point p (frame F) rotated by the linearised DCM of Eq. 6,
// expanded as Eq. 15: [SR][C(theta)]^T p = p_alpha + p_theta theta with
// p_alpha = R(theta_R) p and p_theta = [p1 s + p2 c, -p1 c + p2 s] (c, s of theta_R). That is
// R(theta_R - theta) to first order: the true heading of a solution is theta_R/S - theta_F/R
// (the sign that Eq. 6 and Eq. 15 imply as printed; the attitude bounds are symmetric).
// With the constant lander term moved to the bounds,
//   a_b = (n_1, n_2, n . p_theta),   l_b = max_k(n) - n . p_alpha - D,   u_b = D_sr - n . p_alpha
// where max_k(n) = n . r_C,k + rho_k(n) is hazard k's support value (Alg. 1 line 8).
//
// Which lander point p (deliberate departures from the printed Alg. 2, see docs/miqp.md
// "Reading the printed algorithm with care"):
// - Paper form. Eq. 2 needs the piece's extent *opposite* to n. Alg. 2 line 13 prints one
//   fixed vector r_V/C,h = [rho_h1, rho_h2] for every n, which points to the side opposite to n
//   only when both frame-F components of n are positive (and even then measures along +f1, +f2
//   what lies along -f1, -f2 unless the piece is symmetric about its centroid): taken literally
//   the row is wrong for the other directions. We implement the intent:
//   p = r_C/F,h - r_V/C,h is the corner of piece h's F-frame bounding box (Alg. 1's rho along
//   +/- f1, f2) that is extreme toward -n at the reference heading.
// - Vertex form (beyond the paper, `vertex_form`): one row per lander vertex v, p = v, all
//   sharing the binary; exact SAT along n up to the linearisation.
// - Eq. 10c's upper bound is on the whole row, lander term included: u_b = D_sr - n . p_alpha.
//   Alg. 2 line 16 prints u = D_sr without moving the lander term; we follow Eq. 10c. Either
//   way the bound is kept, and with eps = 0 it can bite near the region's far edges
//   (docs/miqp.md).
//
// The B&B (Eq. 14) drops Eq. 10d and fixes each binary by bounds [-tau, tau] or
// [1 - tau, 1 + tau]. MiqpInstance keeps the rows in compressed form (each row of A has the
// three pose coefficients and -D in its binary's column); assemble_matrices() expands it to the
// Eigen matrices Q, c, A, l, u of Eq. 13 for export and tests.

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <array>
#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"
#include "miqp/vec3.hpp"

namespace landsite {

/// The two search sets of Sec. II.D.
enum class SearchSet : std::uint8_t {
  kCoarse,  ///< +/- the S axes: 4 directions per hazard
  kFine,    ///< the hazard's face normals
};

/// Alg. 1 for one lander piece (frame F).
struct PieceGeometry {
  Vec2 centroid;                ///< r_C/F,h: the vertex average (Alg. 1 lines 2-5)
  Vec2 extent_pos;              ///< rho along +f1, +f2 (Alg. 1 lines 10-11)
  Vec2 extent_neg;              ///< rho along -f1, -f2 (needed for the extent opposite to n)
  std::vector<Vec2> vertices;   ///< frame F, CCW
  std::vector<Vec2> normals;    ///< outward edge normals, frame F (complete axes)
  double radius_about_f = 0.0;  ///< largest vertex distance from F
};

/// Alg. 1 for one hazard (frame S).
struct HazardGeometry {
  Vec2 centroid;                     ///< r_C/S,k (Alg. 1 lines 2-5)
  std::vector<Vec2> normals;         ///< the fine search set N_k
  std::vector<double> rho_fine;      ///< rho_k per normal (Alg. 1 line 8)
  std::array<double, 4> rho_coarse;  ///< rho_k along +s1, +s2, -s1, -s2
  std::vector<Vec2> vertices;        ///< frame S, CCW (support values for other directions)
  Box2 box;                          ///< bounding box
};

/// The coarse search set in the order used for rows and names: +s1, +s2, -s1, -s2.
inline constexpr std::array<Vec2, 4> kCoarseDirections{Vec2{1, 0}, Vec2{0, 1}, Vec2{-1, 0},
                                                       Vec2{0, -1}};

/// Alg. 1 over the whole scenario; done once per scenario.
struct MiqpGeometry {
  std::vector<PieceGeometry> pieces;
  std::vector<HazardGeometry> hazards;
};

/// Alg. 1: centroids and support values of every lander piece and hazard.
MiqpGeometry preprocess(const Scenario& scenario);
/// Alg. 1 for one hazard.
HazardGeometry hazard_geometry(const ConvexPolygon& hazard);
/// Keep-out polygons as hazards of a lander that is the single point F (ranked alternatives:
/// F must lie outside each of them).
MiqpGeometry keep_out_geometry(std::span<const ConvexPolygon> keep_outs);

/// Keep-out pairs to add to an instance: the probe piece of `geometry` (keep_out_geometry)
/// with its `hazards`.
struct KeepOutPairs {
  const MiqpGeometry* geometry = nullptr;
  std::span<const std::uint32_t> hazards;
};

/// Everything Alg. 2 needs besides the geometry, for one target and reference angle.
struct FormulationOptions {
  SearchSet search_set = SearchSet::kFine;
  bool complete_axes = false;  ///< add -R(theta_R) m for the piece's normals m (beyond the paper)
  bool vertex_form = false;    ///< one row per lander vertex (beyond the paper)
  double big_m = 20.0;         ///< D_i (default: Sec. IV's 20 x 20 map)
  double upper_bound = 20.0;   ///< D_sr of Eq. 10c (default: Sec. IV's 20 x 20 map)
  double tau = 1.11e-13;       ///< binary bound tolerance of Eq. 14
  double theta_ref_rad = 0.0;  ///< theta_R/S
  double theta_half_range_rad = 10.0 * kPi / 180.0;  ///< Eq. 10b: |theta_F/R| <= this
  Box2 position_box;                                 ///< Eq. 10a: bounds on F (surface frame)
  Vec2 target;                                       ///< L
  Vec2 weights{1.0, 1.0};                            ///< qx, qy
  /// build_instance stops, leaving the instance incomplete, once this passes: on a map of
  /// thousands of hazards the faithful instance alone takes longer than a short --time-limit.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// One row of Eq. 10c: l <= a . (F_x, F_y, theta) - big_m eps_binary <= u.
struct MiqpRow {
  Vec3 a;
  double l = 0.0;
  double u = 0.0;
  std::uint32_t binary = 0;
  std::uint32_t vertex = 0;  ///< vertex form: which lander vertex; paper form: 0
};

/// One binary eps_hk,beta.
struct MiqpBinary {
  std::uint32_t pair = 0;
  std::uint32_t beta = 0;  ///< position in the pair's direction set (names, export)
  Vec2 n;                  ///< search direction (frame S)
  double support = 0.0;    ///< max_k(n) = n . r_C,k + rho
  double gamma = 0.0;      ///< Alg. 2 line 12: the lateral ordering value
  std::uint32_t row_begin = 0;
  std::uint32_t row_end = 0;
};

/// One (lander piece, hazard) combination: one level of the tree.
struct MiqpPair {
  std::uint32_t piece = 0;
  std::uint32_t hazard = 0;
  double big_gamma = 0.0;          ///< Alg. 2 line 10: |L - r_C/S,k|, the depth ordering value
  std::uint32_t binary_begin = 0;  ///< its binaries are [binary_begin, binary_end) in beta order
  std::uint32_t binary_end = 0;
};

/// Alg. 2's output for one target and reference angle, in compressed row form.
struct MiqpInstance {
  Vec2 target;
  Vec2 weights{1.0, 1.0};
  Vec3 lo;  ///< Eq. 10a-b lower bounds on (F_x, F_y, theta)
  Vec3 hi;  ///< upper bounds
  double big_m = 0.0;
  double upper_bound = 0.0;
  double tau = 0.0;
  double theta_ref_rad = 0.0;
  SearchSet search_set = SearchSet::kFine;
  bool vertex_form = false;
  std::vector<MiqpRow> rows;
  std::vector<MiqpBinary> binaries;
  std::vector<MiqpPair> pairs;
  /// Per pair, its binaries sorted by gamma, descending (Alg. 2 line 19): the lateral order.
  /// The pair's slice is [pairs[p].binary_begin, pairs[p].binary_end) of this array.
  std::vector<std::uint32_t> lateral;
  /// The pairs sorted by Gamma, descending, ties in (piece, hazard) order (Alg. 2 line 20):
  /// level d of the tree decides pair levels[d].
  std::vector<std::uint32_t> levels;
  /// Workspace of the sort of `levels` under a deadline (kept so that a warm build allocates
  /// nothing); no meaning of its own.
  std::vector<std::uint32_t> levels_scratch;

  /// The true heading of a solution with attitude theta_F/R (Eq. 6 / Eq. 15 sign).
  [[nodiscard]] double heading(double theta_f_r) const noexcept {
    return theta_ref_rad - theta_f_r;
  }
};

/// Alg. 2: assembles the rows and orderings for the pairs (every lander piece) x `hazards`
/// into `out`, reusing its capacity (no allocation once `out` has held an instance this large).
/// With `keep_outs`, their pairs follow the lander's. False when options.deadline passed first:
/// `out` is then incomplete and must not be solved.
bool build_instance(const MiqpGeometry& geometry, const FormulationOptions& options,
                    std::span<const std::uint32_t> hazards, MiqpInstance& out,
                    const KeepOutPairs& keep_outs = {});

/// Eq. 13 as matrices: z = (F_x, F_y, theta, eps_0, ..., eps_{B-1}).
/// Rows of A: 0-2 the pose bounds (Eq. 12's identity block), then one per MiqpRow (Eq. 10c),
/// then one per pair (Eq. 10d). Sizes as the paper states them: n = 3 + H K_q,
/// m = 3 + H K_q + H K in the paper form.
struct MiqpMatrices {
  Eigen::SparseMatrix<double> q;                   ///< Q, n x n: diag(qx, qy, 0, ..., 0)
  Eigen::VectorXd c;                               ///< c = -Q r_L/S
  Eigen::SparseMatrix<double, Eigen::RowMajor> a;  ///< A, m x n
  Eigen::VectorXd l;                               ///< lower bounds, m
  Eigen::VectorXd u;                               ///< upper bounds, m
  double objective_constant = 0.0;                 ///< 1/2 L' Q L: V + this = 1/2 offset^2
  [[nodiscard]] Eigen::Index variables() const noexcept { return q.rows(); }
  [[nodiscard]] Eigen::Index constraints() const noexcept { return a.rows(); }
};

/// Expands an instance into the matrices of Eq. 13 (allocates; for export and tests).
MiqpMatrices assemble_matrices(const MiqpInstance& instance);

}  // namespace landsite
