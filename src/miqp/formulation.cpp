// Alg. 1 (preprocessing) and Alg. 2 (assembly) of the paper's MIQP; see formulation.hpp for the
// equations and for where this code departs from the printed algorithm.

#include "miqp/formulation.hpp"

#include <algorithm>
#include <cmath>

namespace landsite {
namespace {

// Alg. 1 line 8: rho = max over vertices of n . (r_V - r_C).
double extent_along(std::span<const Vec2> vertices, Vec2 centroid, Vec2 n) noexcept {
  return support(vertices, n) - dot(n, centroid);
}

// How many pairs, binaries and rows the pairs of `g`'s pieces with the hazards `which` add.
struct InstanceSize {
  std::size_t pairs = 0, binaries = 0, rows = 0;
};

void count_pairs(const MiqpGeometry& g, std::span<const std::uint32_t> which, bool keep_out,
                 const FormulationOptions& options, InstanceSize& size) noexcept {
  const bool coarse = options.search_set == SearchSet::kCoarse && !keep_out;
  for (const PieceGeometry& piece : g.pieces) {
    const std::size_t rows_per_binary = options.vertex_form ? piece.vertices.size() : 1;
    const std::size_t axes = options.complete_axes ? piece.normals.size() : 0;
    for (std::uint32_t k : which) {
      const std::size_t directions =
          (coarse ? kCoarseDirections.size() : g.hazards[k].normals.size()) + axes;
      size.binaries += directions;
      size.rows += directions * rows_per_binary;
    }
    size.pairs += which.size();
  }
}

// Room for the whole instance before it is filled: growing a vector of a large map's rows
// copies tens of megabytes in one step, which no clock read inside the loop can interrupt
// (docs/miqp.md "Time limit"). Reserving only maps the memory; pages are touched as rows come.
void reserve_instance(const MiqpGeometry& geometry, std::span<const std::uint32_t> hazards,
                      const KeepOutPairs& keep_outs, const FormulationOptions& options,
                      MiqpInstance& out) {
  InstanceSize size;
  count_pairs(geometry, hazards, false, options, size);
  if (keep_outs.geometry != nullptr) {
    count_pairs(*keep_outs.geometry, keep_outs.hazards, true, options, size);
  }
  out.rows.reserve(size.rows);
  out.binaries.reserve(size.binaries);
  out.lateral.reserve(size.binaries);
  out.pairs.reserve(size.pairs);
  out.levels.reserve(size.pairs);
  out.levels_scratch.reserve(size.pairs);
}

// std::sort's result (the order is total: ties go by index), in steps that each end with a
// reading of the clock: sorted runs of kSortRun, then passes that merge neighbouring runs into
// `scratch` and swap the two. Sorting the levels of a map of thousands of hazards takes about a
// millisecond, more than a short limit's allowance (docs/miqp.md "Time limit"). False when the
// deadline passed first.
template <class Less>
bool sort_before(std::vector<std::uint32_t>& v, std::vector<std::uint32_t>& scratch, Less less,
                 std::chrono::steady_clock::time_point deadline) {
  constexpr std::size_t kSortRun = 1024;
  const std::size_t n = v.size();
  const auto passed = [deadline] { return std::chrono::steady_clock::now() > deadline; };
  for (std::size_t i = 0; i < n; i += kSortRun) {
    if (passed()) return false;
    std::sort(v.begin() + static_cast<std::ptrdiff_t>(i),
              v.begin() + static_cast<std::ptrdiff_t>(std::min(n, i + kSortRun)), less);
  }
  scratch.resize(n);
  for (std::size_t width = kSortRun; width < n; width *= 2) {
    for (std::size_t i = 0; i < n; i += 2 * width) {
      if (passed()) return false;
      const auto at = [&v](std::size_t k) { return v.begin() + static_cast<std::ptrdiff_t>(k); };
      const std::size_t mid = std::min(n, i + width);
      const std::size_t end = std::min(n, i + 2 * width);
      std::merge(at(i), at(mid), at(mid), at(end), scratch.begin() + static_cast<std::ptrdiff_t>(i),
                 less);
    }
    v.swap(scratch);
  }
  return true;
}

}  // namespace

HazardGeometry hazard_geometry(const ConvexPolygon& hazard) {
  HazardGeometry k;
  k.centroid = hazard.vertex_centroid();
  const auto v = hazard.vertices();
  k.vertices.assign(v.begin(), v.end());
  k.normals.assign(hazard.normals().begin(), hazard.normals().end());
  k.rho_fine.reserve(k.normals.size());
  for (Vec2 n : k.normals) k.rho_fine.push_back(extent_along(v, k.centroid, n));  // line 8
  for (std::size_t i = 0; i < kCoarseDirections.size(); ++i) {
    k.rho_coarse[i] = extent_along(v, k.centroid, kCoarseDirections[i]);
  }
  k.box = hazard.bbox();
  return k;
}

MiqpGeometry keep_out_geometry(std::span<const ConvexPolygon> keep_outs) {
  MiqpGeometry g;
  PieceGeometry probe;  // the point F itself: no extent, no normals, a vertex at the origin
  probe.vertices = {Vec2{0.0, 0.0}};
  g.pieces.push_back(std::move(probe));
  for (const ConvexPolygon& ko : keep_outs) g.hazards.push_back(hazard_geometry(ko));
  return g;
}

MiqpGeometry preprocess(const Scenario& scenario) {
  MiqpGeometry g;
  g.pieces.reserve(scenario.lander.size());
  for (const ConvexPolygon& piece : scenario.lander) {
    PieceGeometry p;
    p.centroid = piece.vertex_centroid();  // Alg. 1 lines 2-5
    const auto v = piece.vertices();
    // Alg. 1 lines 10-11 keep rho along +f1, +f2 (and f3, which has no meaning in the plane);
    // the extent opposite to a direction also needs -f1, -f2 (formulation.hpp).
    p.extent_pos = {extent_along(v, p.centroid, {1, 0}), extent_along(v, p.centroid, {0, 1})};
    p.extent_neg = {extent_along(v, p.centroid, {-1, 0}), extent_along(v, p.centroid, {0, -1})};
    p.vertices.assign(v.begin(), v.end());
    p.normals.assign(piece.normals().begin(), piece.normals().end());
    p.radius_about_f = piece.radius_about({0.0, 0.0});
    g.pieces.push_back(std::move(p));
  }
  g.hazards.reserve(scenario.hazards.size());
  for (const ConvexPolygon& hazard : scenario.hazards) g.hazards.push_back(hazard_geometry(hazard));
  return g;
}

bool build_instance(const MiqpGeometry& geometry, const FormulationOptions& options,
                    std::span<const std::uint32_t> hazards, MiqpInstance& out,
                    const KeepOutPairs& keep_outs) {
  out.rows.clear();
  out.binaries.clear();
  out.pairs.clear();
  out.lateral.clear();
  out.levels.clear();
  reserve_instance(geometry, hazards, keep_outs, options, out);
  out.target = options.target;
  out.weights = options.weights;
  out.big_m = options.big_m;
  out.upper_bound = options.upper_bound;
  out.tau = options.tau;
  out.theta_ref_rad = options.theta_ref_rad;
  out.search_set = options.search_set;
  out.vertex_form = options.vertex_form;
  // Alg. 2 line 6: bounds of Eq. 10a-b.
  const double w = options.theta_half_range_rad;
  out.lo = {options.position_box.min.x, options.position_box.min.y, -w};
  out.hi = {options.position_box.max.x, options.position_box.max.y, w};

  const double c = std::cos(options.theta_ref_rad);
  const double s = std::sin(options.theta_ref_rad);
  const Vec2 target = options.target;
  const double big_m = options.big_m;
  const double upper = options.upper_bound;
  // Eq. 15: [SR][C(theta)]^T p = p_alpha + p_theta theta.
  const auto p_alpha = [c, s](Vec2 p) { return rotate(p, c, s); };
  const auto p_theta = [c, s](Vec2 p) { return Vec2{p.x * s + p.y * c, -p.x * c + p.y * s}; };

  const auto add_row = [&](Vec2 n, double support_k, Vec2 p, std::uint32_t binary,
                           std::uint32_t vertex) {
    // Alg. 2 lines 14-17 with p = r_C/F,h - r_V/C,h (or a vertex): Eq. 10c with the constant
    // lander term n . p_alpha moved to both bounds.
    const double n_alpha = dot(n, p_alpha(p));
    MiqpRow row;
    row.a = {n.x, n.y, dot(n, p_theta(p))};
    row.l = support_k - n_alpha - big_m;
    row.u = upper - n_alpha;
    row.binary = binary;
    row.vertex = vertex;
    out.rows.push_back(row);
  };

  const bool timed = options.deadline != std::chrono::steady_clock::time_point::max();
  // Every piece of `g` with every hazard of `which`; pieces are numbered from piece_base. False
  // when the deadline passed first.
  const auto add_pairs = [&](const MiqpGeometry& g, std::span<const std::uint32_t> which,
                             std::uint32_t piece_base, bool keep_out) {
    for (std::uint32_t h = 0; h < g.pieces.size(); ++h) {
      const PieceGeometry& piece = g.pieces[h];
      const Vec2 centroid_s = p_alpha(piece.centroid);
      for (std::uint32_t k : which) {
        // One clock read per 16 pairs: a pair costs well under a microsecond, but the first
        // build touches fresh pages (some 3 KB a pair, microseconds a page on a virtual
        // machine), and 64 pairs of them overran a 1 ms limit by 0.3 ms.
        if (timed && (out.pairs.size() & 15) == 0 &&
            std::chrono::steady_clock::now() > options.deadline) {
          return false;
        }
        const HazardGeometry& hazard = g.hazards[k];
        const auto pair_index = static_cast<std::uint32_t>(out.pairs.size());
        MiqpPair pair;
        pair.piece = piece_base + h;
        pair.hazard = k;
        pair.big_gamma = norm(target - hazard.centroid);  // Alg. 2 line 10
        pair.binary_begin = static_cast<std::uint32_t>(out.binaries.size());

        const auto add_direction = [&](Vec2 n, double rho) {
          const auto b = static_cast<std::uint32_t>(out.binaries.size());
          MiqpBinary bin;
          bin.pair = pair_index;
          bin.beta = b - pair.binary_begin;
          bin.n = n;
          bin.support = dot(n, hazard.centroid) + rho;
          // Alg. 2 line 12: signed distance of the piece's centroid (F at L, theta_F/R = 0) from
          // the hazard's support line along n.
          bin.gamma = dot(n, target + centroid_s) - bin.support;
          bin.row_begin = static_cast<std::uint32_t>(out.rows.size());
          if (options.vertex_form) {
            for (std::uint32_t j = 0; j < piece.vertices.size(); ++j) {
              add_row(n, bin.support, piece.vertices[j], b, j);
            }
          } else {
            // The corner of the piece's F-frame box extreme toward -n at the reference heading:
            // m = R(theta_R)^T n is n in frame F; r_V/C,h takes rho on the side m faces away from.
            const Vec2 m = rotate(n, c, -s);
            const Vec2 p{m.x >= 0.0 ? piece.centroid.x - piece.extent_neg.x
                                    : piece.centroid.x + piece.extent_pos.x,
                         m.y >= 0.0 ? piece.centroid.y - piece.extent_neg.y
                                    : piece.centroid.y + piece.extent_pos.y};
            add_row(n, bin.support, p, b, 0);
          }
          bin.row_end = static_cast<std::uint32_t>(out.rows.size());
          out.binaries.push_back(bin);
        };

        // A keep-out always takes its own face normals: the coarse set would hold F outside its
        // bounding box, much more than the keep-out asks.
        if (options.search_set == SearchSet::kCoarse && !keep_out) {
          for (std::size_t i = 0; i < kCoarseDirections.size(); ++i) {
            add_direction(kCoarseDirections[i], hazard.rho_coarse[i]);
          }
        } else {
          for (std::size_t i = 0; i < hazard.normals.size(); ++i) {
            add_direction(hazard.normals[i], hazard.rho_fine[i]);
          }
        }
        if (options.complete_axes) {
          // Beyond the paper: SAT in 2D needs both polygons' normals. The piece's outward normal
          // m separates when the hazard lies beyond that face, i.e. the lander lies beyond the
          // hazard along -R(theta_R) m; the axis is fixed at the reference heading.
          for (Vec2 m : piece.normals) {
            const Vec2 n = -p_alpha(m);
            add_direction(n, extent_along(hazard.vertices, hazard.centroid, n));
          }
        }
        pair.binary_end = static_cast<std::uint32_t>(out.binaries.size());
        out.pairs.push_back(pair);

        // Alg. 2 line 19: the lateral order, gamma descending (ties by beta: deterministic).
        const auto first = static_cast<std::ptrdiff_t>(out.lateral.size());
        for (std::uint32_t b = pair.binary_begin; b < pair.binary_end; ++b)
          out.lateral.push_back(b);
        const auto& bins = out.binaries;
        std::sort(out.lateral.begin() + first, out.lateral.end(),
                  [&bins](std::uint32_t i, std::uint32_t j) {
                    return bins[i].gamma != bins[j].gamma ? bins[i].gamma > bins[j].gamma : i < j;
                  });
      }
    }
    return true;
  };
  if (!add_pairs(geometry, hazards, 0, false)) return false;
  // Keep-outs: the point F outside each keep-out polygon, the same disjunction over the
  // polygon's search directions as a lander piece against a hazard (exact for a point: it has
  // no extent and does not turn). Their pieces are numbered after the lander's.
  if (keep_outs.geometry != nullptr &&
      !add_pairs(*keep_outs.geometry, keep_outs.hazards,
                 static_cast<std::uint32_t>(geometry.pieces.size()), true)) {
    return false;
  }
  if (timed && std::chrono::steady_clock::now() > options.deadline) return false;
  // Alg. 2 line 20: the depth order, Gamma descending: the hazard farthest from L first.
  for (std::uint32_t p = 0; p < out.pairs.size(); ++p) out.levels.push_back(p);
  const auto& pairs = out.pairs;
  const auto deeper_first = [&pairs](std::uint32_t i, std::uint32_t j) {
    return pairs[i].big_gamma != pairs[j].big_gamma ? pairs[i].big_gamma > pairs[j].big_gamma
                                                    : i < j;
  };
  if (!timed) {
    std::sort(out.levels.begin(), out.levels.end(), deeper_first);
    return true;
  }
  return sort_before(out.levels, out.levels_scratch, deeper_first, options.deadline);
}

MiqpMatrices assemble_matrices(const MiqpInstance& inst) {
  const auto n_bin = static_cast<Eigen::Index>(inst.binaries.size());
  const auto n_rows = static_cast<Eigen::Index>(inst.rows.size());
  const auto n_pairs = static_cast<Eigen::Index>(inst.pairs.size());
  const Eigen::Index n = 3 + n_bin;
  const Eigen::Index m = 3 + n_rows + n_pairs;
  MiqpMatrices mat;
  using Triplet = Eigen::Triplet<double>;

  // Alg. 2 line 5.
  mat.q.resize(n, n);
  std::vector<Triplet> qt{{0, 0, inst.weights.x}, {1, 1, inst.weights.y}};
  mat.q.setFromTriplets(qt.begin(), qt.end());
  mat.c = Eigen::VectorXd::Zero(n);
  mat.c(0) = -inst.weights.x * inst.target.x;
  mat.c(1) = -inst.weights.y * inst.target.y;
  mat.objective_constant = 0.5 * (inst.weights.x * inst.target.x * inst.target.x +
                                  inst.weights.y * inst.target.y * inst.target.y);

  std::vector<Triplet> at;
  at.reserve(static_cast<std::size_t>(3 + 4 * n_rows + n_bin));
  mat.l.resize(m);
  mat.u.resize(m);
  // Alg. 2 line 6 / Eq. 12: the identity block.
  const double lo[3] = {inst.lo.x, inst.lo.y, inst.lo.t};
  const double hi[3] = {inst.hi.x, inst.hi.y, inst.hi.t};
  for (int i = 0; i < 3; ++i) {
    at.emplace_back(i, i, 1.0);
    mat.l(i) = lo[i];
    mat.u(i) = hi[i];
  }
  // Eq. 10c.
  for (Eigen::Index r = 0; r < n_rows; ++r) {
    const MiqpRow& row = inst.rows[static_cast<std::size_t>(r)];
    const Eigen::Index i = 3 + r;
    if (row.a.x != 0.0) at.emplace_back(i, 0, row.a.x);
    if (row.a.y != 0.0) at.emplace_back(i, 1, row.a.y);
    if (row.a.t != 0.0) at.emplace_back(i, 2, row.a.t);
    at.emplace_back(i, 3 + static_cast<Eigen::Index>(row.binary), -inst.big_m);
    mat.l(i) = row.l;
    mat.u(i) = row.u;
  }
  // Eq. 10d: 1 <= sum of the pair's binaries <= beta_max.
  for (Eigen::Index p = 0; p < n_pairs; ++p) {
    const MiqpPair& pair = inst.pairs[static_cast<std::size_t>(p)];
    const Eigen::Index i = 3 + n_rows + p;
    for (std::uint32_t b = pair.binary_begin; b < pair.binary_end; ++b) {
      at.emplace_back(i, 3 + static_cast<Eigen::Index>(b), 1.0);
    }
    mat.l(i) = 1.0;
    mat.u(i) = static_cast<double>(pair.binary_end - pair.binary_begin);
  }
  mat.a.resize(m, n);
  mat.a.setFromTriplets(at.begin(), at.end());
  return mat;
}

}  // namespace landsite
