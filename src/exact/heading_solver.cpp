#include "exact/heading_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry/polygon_offset.hpp"
#include "geometry/weighted.hpp"

namespace landsite {

namespace {

// The Lipschitz constant in the angle of the support function of `piece` (about the origin):
// h(phi) = v_i . u(phi) on the normal cone of vertex v_i, whose derivative is u'(phi) . v_i,
// of magnitude |u x v_i| (docs/certificate.md section 3, "Kind 1"). Its largest value over the
// cone is |v_i| when a direction perpendicular to v_i lies in the cone, else at the cone's ends.
double support_lipschitz(const ConvexPolygon& piece) noexcept {
  const auto v = piece.vertices();
  const auto nrm = piece.normals();  // nrm[i]: outward normal of edge i -> i + 1
  const std::size_t n = v.size();
  double lip = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = nrm[(i + n - 1) % n];  // the cone of vertex i runs CCW from a to b
    const Vec2 b = nrm[i];
    double most = std::max(std::abs(cross(a, v[i])), std::abs(cross(b, v[i])));
    for (const Vec2 d : {Vec2{-v[i].y, v[i].x}, Vec2{v[i].y, -v[i].x}}) {
      if (cross(a, d) >= 0.0 && cross(d, b) >= 0.0) most = norm(v[i]);
    }
    lip = std::max(lip, most);
  }
  // Rounding of the products above is ~1e-16 of |v|: a relative pad keeps it an upper bound.
  return lip * (1.0 + 1e-12);
}

}  // namespace

HeadingSolver::HeadingSolver(const Scenario& scenario, const HazardIndex& index)
    : scenario_(scenario), index_(index), lander_radius_(scenario.lander_radius()) {
  rotated_.resize(scenario.lander.size());
  rotated_normals_.resize(scenario.lander.size());
  piece_radius_.resize(scenario.lander.size());
  piece_lipschitz_.resize(scenario.lander.size());
  std::size_t piece_max = 0;
  for (std::size_t h = 0; h < scenario.lander.size(); ++h) {
    rotated_[h].resize(scenario.lander[h].size());
    rotated_normals_[h].resize(scenario.lander[h].size());
    piece_radius_[h] = scenario.lander[h].radius_about({0.0, 0.0});
    piece_lipschitz_[h] = std::min(support_lipschitz(scenario.lander[h]), piece_radius_[h]);
    piece_max = std::max(piece_max, scenario.lander[h].size());
  }
  foot_begin_.resize(scenario.lander.size() + 1, 0);
  for (std::size_t h = 0; h < scenario.lander.size(); ++h) {
    foot_begin_[h + 1] = foot_begin_[h] + scenario.lander[h].size();
  }
  foot_.resize(foot_begin_.back());
  foot_offset_.resize(piece_max);
  std::size_t hazard_max = 0;
  for (const ConvexPolygon& k : scenario.hazards) hazard_max = std::max(hazard_max, k.size());
  piece_box_.resize(scenario.lander.size());
  near_.reserve(scenario.hazards.size());
  reset_vertex_gaps(scenario.hazards);
  clip_.resize(2 * (piece_max + hazard_max));
  reserve_workspaces(piece_max + hazard_max);
}

// Per hazard vertex, its room to the edges that do not meet it (the interval bound uses it to
// skip most membership tests). Quadratic in the vertices, so found for a hazard only when a bound
// first relaxes one of its obstacles (vertex_gaps): a solve touches a few dozen hazards of a map
// of thousands, and the sweep and MIQP methods relax none. Here only the room is made.
void HeadingSolver::reset_vertex_gaps(std::span<const ConvexPolygon> hazards) {
  gap_begin_.clear();
  gap_begin_.reserve(hazards.size());
  std::size_t total = 0;
  for (const ConvexPolygon& hz : hazards) {
    gap_begin_.push_back(total);
    total += hz.size();
  }
  vertex_gap_.assign(total, 0.0);
  gap_ready_.assign(hazards.size(), 0);
}

// A larger hazard than kMaxTestedVertices keeps room 0, and its kind-2 points are then left out
// (relax_obstacle).
const double* HeadingSolver::vertex_gaps(std::size_t k) {
  double* gap = &vertex_gap_[gap_begin_[k]];
  if (gap_ready_[k] != 0) return gap;
  gap_ready_[k] = 1;
  const ConvexPolygon& hz = growth_.empty() ? scenario_.hazards[k] : base_hazards_[k];
  const auto v = hz.vertices();
  const auto nrm = hz.normals();
  if (v.size() > kMaxTestedVertices) return gap;
  meter_.charge(static_cast<std::int64_t>(v.size() * v.size()));  // read by the caller's loop
  for (std::size_t j = 0; j < v.size(); ++j) {
    double room = kInf;
    for (std::size_t e = 0; e < v.size(); ++e) {
      if (e == j || (e + 1) % v.size() == j) continue;  // the two edges at vertex j
      room = std::min(room, dot(nrm[e], v[e] - v[j]));
    }
    gap[j] = room;
  }
  return gap;
}

void HeadingSolver::set_hazard_growth(std::vector<ConvexPolygon> base, std::vector<Vec2> growth) {
  base_hazards_ = std::move(base);
  growth_ = std::move(growth);
  growth_normals_.resize(growth_.size());
  unit_normals(growth_, growth_normals_);
  set_coarse_growth();
  std::size_t base_max = 0;
  for (const ConvexPolygon& k : base_hazards_) base_max = std::max(base_max, k.size());
  std::size_t piece_max = 0;
  for (const ConvexPolygon& p : scenario_.lander) piece_max = std::max(piece_max, p.size());
  base_obstacles_.reserve(obstacles_.capacity(), scenario_.lander.size() * base_hazards_.size());
  relaxed_.resize(4 * base_max + 5 * piece_max + 1);  // relax_obstacle's points, at most
  relaxed_normals_.resize(relaxed_.size());
  reset_vertex_gaps(growth_.empty() ? std::span<const ConvexPolygon>(scenario_.hazards)
                                    : std::span<const ConvexPolygon>(base_hazards_));
}

// Any convex polygon inside the growth gives a valid bound (R (+) E' lies in R (+) E for E' in
// E), only a looser one: by at most `deficit`, how far a dropped vertex lies beyond the edge
// that replaces it. On a wide interval the rotation already loosens the bound by about
// r_max w, the farthest lander vertex's sweep, so the coarse polygon (every other vertex: 8
// of the dispersion's 16, 12 of the margin's 24) costs little there and makes every relaxed
// obstacle that many vertices smaller; it is used where r_max w is at least 12 deficits (4, 8,
// 12, 16 and 32 tried on the paper map: 12 and 16 fared best, 2.6% fewer instructions for the
// robust solve, 5% for a margin). Narrow intervals keep the whole growth, so the bound still
// meets the exact solve as they shrink.
void HeadingSolver::set_coarse_growth() {
  coarse_growth_.clear();
  coarse_min_width_ = kInf;
  const std::size_t n = growth_.size();
  if (n < 8 || n % 2 != 0) return;
  double deficit = 0.0;
  for (std::size_t i = 0; i < n; i += 2) {
    const Vec2 a = growth_[i];
    const Vec2 b = growth_[(i + 2) % n];
    coarse_growth_.push_back(a);
    deficit = std::max(deficit, cross(b - a, a - growth_[i + 1]) / norm(b - a));
  }
  coarse_growth_normals_.resize(coarse_growth_.size());
  unit_normals(coarse_growth_, coarse_growth_normals_);
  double r_max = 0.0;
  for (const double r : piece_radius_) r_max = std::max(r_max, r);
  if (r_max > 0.0) coarse_min_width_ = 12.0 * deficit / r_max;
}

// Room for the workspaces before the first solve (docs/certificate.md section 4, "Time limit"):
// a vector that doubles copies megabytes into fresh pages at once, and the first write of a
// fresh page costs microseconds on a virtual machine, so growth inside a solve ran milliseconds
// past a time limit in steps no clock reading could split. Address space for every (piece,
// hazard) pair up to a cap (its pages are touched a few at a time as obstacles are written, inside
// the loops that read the deadline); and where one obstacle spans many pages (a polygon of
// hundreds of vertices or more), the pages that the largest pair's obstacles, relaxed obstacles
// and candidates need are written now.
void HeadingSolver::reserve_workspaces(std::size_t largest_obstacle) {
  constexpr std::size_t kCap = std::size_t{1} << 16;  // 1 MB of Vec2 per buffer
  constexpr std::size_t kPageVertices = 4096 / sizeof(Vec2);
  std::size_t hazard_vertices = 0;
  for (const ConvexPolygon& k : scenario_.hazards) hazard_vertices += k.size();
  std::size_t lander_vertices = 0;
  for (const ConvexPolygon& h : scenario_.lander) lander_vertices += h.size();
  const std::size_t pieces = scenario_.lander.size();
  const std::size_t pairs = pieces * scenario_.hazards.size();
  const std::size_t all = pieces * hazard_vertices + scenario_.hazards.size() * lander_vertices;
  const std::size_t vertices = std::min(kCap, all);
  obstacles_.reserve(vertices, std::min(kCap, pairs));
  pending_.reserve(std::min(kCap, pairs));
  eroded_.reserve(2 * vertices, std::min(kCap, pairs));
  free_ws_.edges.reserve(vertices);
  free_ws_.candidates.reserve(2 * vertices);
  if (largest_obstacle < kPageVertices) return;
  // The obstacles of one piece against the largest polygon, and their relaxation (kind 1 and
  // kind 2 points: some three times as many vertices) with every piece.
  const std::size_t big = std::min(2 * kCap, pieces * largest_obstacle);
  obstacles_.prefault(big);
  eroded_.prefault(std::min(4 * kCap, 4 * big));  // kind 1 and 2 points, with room
  points_.resize(3 * largest_obstacle + 1);
  clip_.resize(4 * largest_obstacle);
  free_ws_.edges.resize(big);
  free_ws_.edges.clear();
  free_ws_.candidates.resize(std::min(4 * kCap, 4 * big));
  free_ws_.candidates.clear();
  free_ws_.core.resize(std::min(2 * kCap, 2 * largest_obstacle));
  free_ws_.core.clear();
}

Box2 HeadingSolver::reach_box(Vec2 target, double limit) const noexcept {
  const Vec2 w = scenario_.weights;
  const double rx = limit / std::sqrt(w.x) + lander_radius_;
  const double ry = limit / std::sqrt(w.y) + lander_radius_;
  return {{target.x - rx, target.y - ry}, {target.x + rx, target.y + ry}};
}

void HeadingSolver::collect_pairs(double theta_rad, const Box2& query_box, Vec2 target,
                                  double limit, ObstacleSet& out) {
  out.clear();
  pending_.clear();
  // With grown hazards (set_hazard_growth) the interval bounds relax base (+) A(theta): built
  // for the solver's own set as its obstacles are relaxed (relax_one), and shared by the two
  // bounds of a node.
  if (&out == &obstacles_) {
    base_obstacles_.clear();
    base_slot_.clear();
  }
  if (meter_.expired()) return;
  index_.query(query_box, near_);
  if (meter_.charge(static_cast<std::int64_t>(near_.size()))) return;
  if (!near_.empty()) {
    const double c = std::cos(theta_rad);
    const double s = std::sin(theta_rad);
    // -R(theta) is a rotation by theta + pi, so the reflected pieces stay CCW.
    for (std::size_t h = 0; h < scenario_.lander.size(); ++h) {
      const auto v = scenario_.lander[h].vertices();
      const auto nrm = scenario_.lander[h].normals();
      Box2 box;
      for (std::size_t i = 0; i < v.size(); ++i) {
        rotated_[h][i] = -rotate(v[i], c, s);
        rotated_normals_[h][i] = -rotate(nrm[i], c, s);
        box.expand(rotated_[h][i]);
      }
      piece_box_[h] = box;
    }
  }
  for (std::size_t h = 0; h < rotated_.size() && !near_.empty(); ++h) {
    for (std::uint32_t k : near_) {
      // The box of hazard (+) piece is the sum of their boxes (the merge's extreme vertices are
      // sums of extreme vertices), up to a rounding far below any depth build_holding asks.
      const Box2& hb = scenario_.hazards[k].bbox();
      const Box2 sum_box{hb.min + piece_box_[h].min, hb.max + piece_box_[h].max};
      if (meter_.charge(1)) return;
      if (weighted_distance_to_box(scenario_.weights, target, sum_box) >= limit) continue;
      pending_.push_back({static_cast<std::uint32_t>(h), k, sum_box});
    }
  }
  for (std::size_t i = 0; i < keep_outs_.size(); ++i) {
    const ConvexPolygon& ko = keep_outs_[i];
    if (weighted_distance_to_box(scenario_.weights, target, ko.bbox()) >= limit) continue;
    const auto slot = out.reserve_vertices(ko.size());
    std::copy(ko.vertices().begin(), ko.vertices().end(), slot.begin());
    out.commit(ko.size(), kKeepOutTag + static_cast<std::uint32_t>(i));
  }
}

void HeadingSolver::append_obstacle(const PendingPair& pair, ObstacleSet& out) {
  const ConvexPolygon& hazard = scenario_.hazards[pair.k];
  const std::span<const Vec2> piece = rotated_[pair.h];
  // The merge and the normals: eight units per vertex of the sum (work_meter.hpp).
  if (meter_.charge(8 * static_cast<std::int64_t>(hazard.size() + piece.size()))) return;
  const std::size_t room = hazard.size() + piece.size();
  const auto slot = out.reserve_vertices(room);
  const std::size_t n = minkowski_sum(hazard.vertices(), hazard.normals(), piece,
                                      rotated_normals_[pair.h], slot, out.reserved_normals(room));
  const std::uint32_t hazard_count = static_cast<std::uint32_t>(scenario_.hazards.size());
  out.commit_with_normals(n, pair.h * hazard_count + pair.k);
}

void HeadingSolver::build_obstacles(double theta_rad, const Box2& query_box, Vec2 target,
                                    double limit, ObstacleSet& out) {
  collect_pairs(theta_rad, query_box, target, limit, out);
  for (const PendingPair& pair : pending_) {
    if (meter_.expired()) return;
    append_obstacle(pair, out);
  }
  pending_.clear();
}

// Builds the exact obstacles lazily (docs/certificate.md section 4, "Lazy relaxation"): an
// obstacle holds p deeper than `depth` only if its box does, so the pairs whose box does not are
// left for later.
bool HeadingSolver::build_holding(Vec2 p, double depth) {
  if (meter_.charge(static_cast<std::int64_t>(pending_.size()))) return false;  // a box test each
  bool held = false;
  std::size_t kept = 0;
  for (std::size_t j = 0; j < pending_.size(); ++j) {
    if (!pending_[j].box.inflated(-depth).contains(p)) {
      pending_[kept++] = pending_[j];
      continue;
    }
    const std::size_t built = obstacles_.size();
    append_obstacle(pending_[j], obstacles_);
    if (obstacles_.size() == built) {
      // The meter stopped the build: the caller sees stopped() and uses nothing, and the pairs
      // not built stay pending, so the lists stay whole.
      for (; j < pending_.size(); ++j) pending_[kept++] = pending_[j];
      pending_.resize(kept);
      return false;
    }
    held = deeper_than(obstacles_, built, p, depth) || held;
  }
  pending_.resize(kept);
  return held;
}

void HeadingSolver::add_base_obstacle(std::size_t h, std::size_t k, ObstacleSet& out) {
  const ConvexPolygon& base = base_hazards_[k];
  meter_.charge(8 * static_cast<std::int64_t>(base.size() + rotated_[h].size()));
  const std::size_t room = base.size() + rotated_[h].size();
  const auto slot = out.reserve_vertices(room);
  out.commit_with_normals(minkowski_sum(base.vertices(), base.normals(), rotated_[h],
                                        rotated_normals_[h], slot, out.reserved_normals(room)),
                          0);
}

void HeadingSolver::begin_relaxation(double half_width, double extra, Vec2 centre) {
  const double merge_tol = 1e-3 * scenario_.tolerance();
  find_foot_points(half_width, extra + merge_tol, centre);
  coarse_now_ = 2.0 * std::abs(half_width) >= coarse_min_width_;
}

void HeadingSolver::relax_one(std::size_t i, double half_width, double extra, Vec2 centre) {
  // Dropping near-duplicate vertices of an eroded obstacle only shrinks it (see erode_convex);
  // 1e-12 D_sr is far below any length that matters and far above rounding.
  const double merge_tol = 1e-3 * scenario_.tolerance();
  const std::uint32_t hazard_count = static_cast<std::uint32_t>(scenario_.hazards.size());
  const std::uint32_t tag = obstacles_.tag(i);
  const auto v = obstacles_.vertices(i);
  // Once stopped, eroded_ is incomplete: the caller sees stopped() and uses nothing of it.
  if (meter_.charge(4 * static_cast<std::int64_t>(v.size()))) return;
  if (tag < kKeepOutTag) {
    const std::size_t h = tag / hazard_count;
    const std::size_t k = tag % hazard_count;
    if (growth_.empty()) {
      relax_obstacle(v, obstacles_.normals(i), h, k, tag, half_width, extra, centre, eroded_);
      return;
    }
    // Grown hazards: relax base (+) A(theta_m), built the first time a bound of this node needs
    // it.
    if (base_slot_.size() < obstacles_.size()) base_slot_.resize(obstacles_.size(), kNoBase);
    if (base_slot_[i] == kNoBase) {
      base_slot_[i] = static_cast<std::uint32_t>(base_obstacles_.size());
      add_base_obstacle(h, k, base_obstacles_);
    }
    const std::size_t b = base_slot_[i];
    relax_obstacle(base_obstacles_.vertices(b), base_obstacles_.normals(b), h, k, tag, half_width,
                   extra, centre, eroded_);
    return;
  }
  // A keep-out does not turn; about F + centre it moves by R(delta) centre - centre, at most
  // |centre| 2 sin(w / 2) (docs/certificate.md section 3, "Kind 3").
  const double moved = norm(centre) * 2.0 * std::sin(0.5 * std::min(std::abs(half_width), kPi));
  if (clip_.size() < 2 * v.size()) clip_.resize(2 * v.size());  // keep-outs: 64 vertices
  const std::span<Vec2> slot = eroded_.reserve_vertices(2 * v.size());
  const std::size_t m = erode_convex(v, obstacles_.normals(i), extra + moved, merge_tol, slot,
                                     {clip_.data(), 2 * v.size()});
  if (m == 0) {
    eroded_.cancel();
  } else {
    eroded_.commit(m, tag);
  }
}

// The interval bound's nearest free point, relaxing only the obstacles that can matter
// (docs/certificate.md section 4, "Lazy relaxation"). The free set of any subset of the relaxed
// obstacles holds the free set of all of them, so its nearest point is never farther: still a
// lower bound. Each relaxed obstacle lies inside its exact one C_hk(theta_m), so a point that no
// exact obstacle of the rest holds deeper than the depth test's tolerance is free of their
// relaxed obstacles too; once the nearest free point of the subset is such a point, it is the
// nearest free point of the whole set. Otherwise the obstacles that hold it are relaxed and
// added, and the query runs again: a handful of rounds, each on a few obstacles, where relaxing
// every obstacle within the limit cost more than the queries (about half of them end up
// relaxed on the paper map).
std::optional<FreePoint> HeadingSolver::relaxed_free_point(double half_width, Vec2 centre,
                                                           double limit, Vec2 sweep, double grow) {
  eroded_.clear();
  begin_relaxation(half_width, bound_slack_, centre);
  // Half the free-point query's own depth tolerance (free_point()): a relaxed obstacle, inside
  // its exact one up to rounding, then holds the point by less than the query counts as inside.
  const double depth = 0.05 * scenario_.tolerance();
  // Every obstacle that may hold the target built first (build_holding).
  build_holding(prepared_target_, depth);
  relaxed_mark_.assign(obstacles_.size(), 0);
  // Adds obstacle i's relaxation; true when it holds p as the query would count it.
  const auto relax_holding = [&](std::size_t i, Vec2 p) {
    relaxed_mark_[i] = 1;
    const std::size_t before = eroded_.size();
    relax_one(i, half_width, bound_slack_, centre);
    return eroded_.size() > before && deeper_than(eroded_, before, p, 2.0 * depth);
  };
  // The obstacles that hold the target are nearly always among those that matter.
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    if (deeper_than(obstacles_, i, prepared_target_, depth)) relax_holding(i, prepared_target_);
  }
  for (;;) {
    if (meter_.expired()) return std::nullopt;
    const auto found = free_point(eroded_, prepared_target_, limit, sweep, grow);
    if (!found || meter_.charge(static_cast<std::int64_t>(obstacles_.size()))) return found;
    build_holding(found->p, depth);
    if (meter_.expired()) return std::nullopt;
    relaxed_mark_.resize(obstacles_.size(), 0);
    bool blocked = false;
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
      if (relaxed_mark_[i] != 0 || !deeper_than(obstacles_, i, found->p, depth)) continue;
      if (meter_.charge(static_cast<std::int64_t>(obstacles_.vertices(i).size()))) {
        return std::nullopt;
      }
      blocked = relax_holding(i, found->p) || blocked;
    }
    if (!blocked) return found;
  }
}

void HeadingSolver::relax_prepared(double half_width, Vec2 centre) {
  for (const PendingPair& pair : pending_) append_obstacle(pair, obstacles_);
  pending_.clear();
  eroded_.clear();
  begin_relaxation(std::abs(half_width), bound_slack_, centre);
  for (std::size_t i = 0; i < obstacles_.size() && !meter_.expired(); ++i) {
    relax_one(i, std::abs(half_width), bound_slack_, centre);
  }
}

// The relaxation of C(theta) = H (+) A(theta), A(theta) = -R(theta) lander_h, over the interval
// |theta - theta_m| <= w, as the convex hull of two kinds of subsets of every C(theta)
// (C(theta) is convex, so the hull of subsets is a subset too; docs/certificate.md):
//  1. C(theta_m) eroded by r_h 2 sin(w / 2): every point of A moves by at most that chord, so
//     the support of C(theta) in any direction drops by at most as much.
//  2. per vertex a of A(theta_m): H (-) K_a + a, K_a = { a - R(delta) a : |delta| <= w }, the
//     Minkowski difference shifting each edge u of H inward by the support of K_a along u,
//     (u . a)(1 - cos w) + |u x a| sin w (or u . a + |a| once the arc can turn a to face u):
//     then H (-) K_a + a lies in H + R(delta) a, inside C(theta_m + delta), for every delta.
// Kind 2 is second order in w where the hazard edge faces the lander vertex that touches it
// (u parallel to a), the common case at a smooth optimum, where kind 1 loses r_h w; kind 1
// keeps small hazards that kind 2 erodes away. Both carry `extra` more erosion.
namespace {

// The support of K_a = { a - R(delta) a : |delta| <= w } along the unit vector u (section 3 of
// docs/certificate.md): u . a - |a| cos(min(|beta| + w, pi)), beta the angle from a to u.
double arc_support(Vec2 u, Vec2 a, double ra, double sin_w, double cos_w,
                   double one_minus_cos) noexcept {
  const double ua = dot(u, a);
  if (ua < -ra * cos_w) return ua + ra;  // |beta| + w > pi: the arc can turn a to face u
  return std::max(ua * one_minus_cos + std::abs(cross(u, a)) * sin_w, 0.0);
}

// Kind 2b (docs/certificate.md section 3): the foot z of the perpendicular from the turning
// point (the origin of A' = A + centre) onto the line of edge v -> v + 1 of A', when the disc of
// radius `margin` about z lies in R(delta) A' for every |delta| <= w, i.e. for every edge
// (outward normal m, offset d = m . a) the arc R(-delta) z keeps m . R(-delta) z + margin <= d.
// The largest m . R(-delta) z over the arc is |z| when the angle beta from m to z is at most w,
// else (m . z) cos w + |m x z| sin w. Then hazard vertex + z - centre lies in every C'(delta).
// `m` and `d` are the unit outward normals of A' and their offsets; z does not depend on the
// hazard, so find_foot_points() finds it once per piece.
std::optional<Vec2> edge_foot_point(std::span<const Vec2> m, std::span<const double> d,
                                    std::size_t v, double sin_w, double cos_w,
                                    double margin) noexcept {
  // On the edge's line moved in by the margin; a turning point outside that line (d < 0) needs
  // the foot pushed out to d / cos w, where the tangent lines at +/- w cross.
  const double dv = d[v] - margin;
  const double t = dv > 0.0 ? dv : dv / cos_w;
  const Vec2 z = m[v] * t;
  const double zn = std::abs(t);
  for (std::size_t i = 0; i < m.size(); ++i) {
    // i == v holds by construction: the largest m . R(-delta) z is d.
    if (i == v) continue;
    const Vec2 mi = m[i];
    const double mz = dot(mi, z);
    const double reach = mz >= zn * cos_w ? zn : mz * cos_w + std::abs(cross(mi, z)) * sin_w;
    if (!(reach + margin <= d[i])) return std::nullopt;
  }
  return z;
}

// True when the CCW vertex list is strictly convex and winds once: every turn is left (and so
// less than pi), and the edge directions pass the direction +x exactly once (from below the
// x axis to above it), i.e. they make one revolution.
bool strictly_convex(std::span<const Vec2> p) noexcept {
  const std::size_t n = p.size();
  const auto below = [](Vec2 e) { return e.y < 0.0 || (e.y == 0.0 && e.x < 0.0); };
  int revolutions = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = p[(i + 1) % n] - p[i];
    const Vec2 e1 = p[(i + 2) % n] - p[(i + 1) % n];
    if (!(cross(e0, e1) > 0.0)) return false;
    revolutions += below(e0) && !below(e1) ? 1 : 0;
  }
  return revolutions == 1;
}

}  // namespace

// The kind-2b points of every lander edge for one interval bound (rotated_ at its middle heading,
// half-width w, turning point F + centre, the erosion `margin`): they depend on the piece only,
// not on the hazard, so each is found once per bound and not once per obstacle.
void HeadingSolver::find_foot_points(double half_width, double margin, Vec2 centre) {
  const double w = std::min(std::abs(half_width), kPi);
  const double sin_w = std::sin(w);
  const double cos_w = std::cos(w);
  for (std::size_t h = 0; h < rotated_.size(); ++h) {
    const std::span<const Vec2> av = rotated_[h];
    const std::size_t na = av.size();
    std::optional<Vec2>* foot = &foot_[foot_begin_[h]];
    if (na > kMaxTestedVertices) {  // quadratic in the piece's vertices: left out
      std::fill(foot, foot + na, std::nullopt);
      continue;
    }
    // The piece's unit normals at this heading, from build_obstacles (a valid piece has no edge
    // of length 0).
    const std::span<const Vec2> m = rotated_normals_[h];
    for (std::size_t i = 0; i < na; ++i) foot_offset_[i] = dot(m[i], av[i] + centre);
    const std::span<const double> d{foot_offset_.data(), na};
    for (std::size_t v = 0; v < na; ++v) foot[v] = edge_foot_point(m, d, v, sin_w, cos_w, margin);
  }
}

void HeadingSolver::relax_obstacle(std::span<const Vec2> exact, std::span<const Vec2> exact_normals,
                                   std::size_t h, std::size_t k, std::uint32_t tag,
                                   double half_width, double extra, Vec2 centre, ObstacleSet& to) {
  const double merge_tol = 1e-3 * scenario_.tolerance();
  const double w = std::min(std::abs(half_width), kPi);
  const double chord = 2.0 * std::sin(0.5 * w);
  const double sin_w = std::sin(w);
  const double cos_w = std::cos(w);
  const double one_minus_cos = 0.5 * chord * chord;  // 1 - cos w = 2 sin^2(w / 2)
  // Grown hazards H (+) E (set_hazard_growth): the relaxation of H (+) A(theta), plus E.
  const bool grown = !growth_.empty();
  const ConvexPolygon& hazard = grown ? base_hazards_[k] : scenario_.hazards[k];
  const auto hv = hazard.vertices();
  const auto hn = hazard.normals();
  const std::size_t nh = hv.size();
  const double* gap = vertex_gaps(k);
  const std::span<const Vec2> av = rotated_[h];
  const std::size_t na = av.size();
  const std::size_t need = 3 * exact.size() + nh + 2 * na;
  if (points_.size() < need + 1) points_.resize(need + 1);
  if (clip_.size() < 4 * exact.size()) clip_.resize(4 * exact.size());

  // Kind 2, along the merge order of H (+) A(theta_m): only the pairs (hazard vertex hj, lander
  // vertex v) whose h_j + a_v are vertices of C(theta_m) can be vertices of the relaxed
  // obstacle; the other pairs lie deep inside, and leaving points out only shrinks a hull.
  // Each point is vertex hj of H (-) K_v, the crossing of hj's two edge lines shifted by the
  // supports of K_v (plus `extra` and a slack that the membership test may use), kept only
  // when it satisfies every shifted edge: an edge of the erosion may vanish.
  const double slack = merge_tol;
  const auto lowest = [](std::span<const Vec2> p) {
    std::size_t m = 0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (p[i].y < p[m].y || (p[i].y == p[m].y && p[i].x < p[m].x)) m = i;
    }
    return m;
  };
  const std::size_t ih0 = lowest(hv);
  const std::size_t ia0 = lowest(av);
  std::size_t count = 0;
  std::size_t pairs = 0;
  std::size_t i = 0;     // hazard edges taken
  std::size_t j = 0;     // lander edges taken
  std::size_t hj = ih0;  // (ih0 + i) mod nh, kept without a division
  std::size_t v = ia0;   // (ia0 + j) mod na
  while (i < nh || j < na) {
    ++pairs;
    const std::size_t prev = hj == 0 ? nh - 1 : hj - 1;
    const std::size_t hj1 = hj + 1 == nh ? 0 : hj + 1;
    const std::size_t v1 = v + 1 == na ? 0 : v + 1;
    // The arc of the vertex about the turning point F + centre (kind 3; centre 0: kind 2).
    const Vec2 a = av[v] + centre;
    const Vec2 n0 = hn[prev];
    const Vec2 n1 = hn[hj];
    const double det = cross(n0, n1);
    // Nearly parallel edges make the crossing ill-conditioned: leave the point out.
    if (det > 1e-6) {
      const double ra = std::sqrt(dot(a, a));
      const double s0 = arc_support(n0, a, ra, sin_w, cos_w, one_minus_cos) + extra + slack;
      const double s1 = arc_support(n1, a, ra, sin_w, cos_w, one_minus_cos) + extra + slack;
      const Vec2 d = Vec2{s1 * n0.y - s0 * n1.y, s0 * n1.x - s1 * n0.x} / det;
      // Every other shifted edge holds when the vertex's room to them (vertex_gap_) exceeds
      // the move plus the largest shift, |a| chord + extra + slack (the support of K_a is at
      // most |a| chord); otherwise test them one by one.
      bool inside = std::sqrt(dot(d, d)) + ra * chord + extra + slack <= gap[hj];
      // Testing every edge of a large hazard for every point would cost the square of its
      // vertices: such a point is left out instead (the hull only shrinks).
      if (!inside && nh <= kMaxTestedVertices) {
        meter_.charge(static_cast<std::int64_t>(nh));  // read by relaxed_free_point
        const Vec2 p = hv[hj] + d;
        inside = true;
        for (std::size_t e = 0; e < nh && inside; ++e) {
          const double se = arc_support(hn[e], a, ra, sin_w, cos_w, one_minus_cos) + extra + slack;
          inside = dot(hn[e], p - hv[e]) <= -se + slack;
        }
      }
      if (inside) points_[count++] = hv[hj] + d + av[v];
    }
    // Advance as the Minkowski merge does (minkowski_sum in the geometry kernels).
    const Vec2 eh = hv[hj1] - hv[hj];
    const Vec2 ea = av[v1] - av[v];
    const double c = (i < nh && j < na) ? cross(eh, ea) : (i < nh ? 1.0 : -1.0);
    // The lander edge v -> v + 1 comes next at hazard vertex hj: its kind-2b point.
    if (c <= 0.0 && j < na) {
      if (const std::optional<Vec2>& z = foot_[foot_begin_[h] + v]) {
        points_[count++] = hv[hj] + *z - centre;
        ++pairs;
      }
    }
    if (!(c < 0.0)) {  // a tie (or a NaN) takes both edges, as minkowski_sum does
      ++i;
      hj = hj1;
    }
    if (!(c > 0.0)) {
      ++j;
      v = v1;
    }
  }
  // Complete (the usual case for a small interval): kind 2 alone is the relaxed obstacle,
  // tighter than kind 1 nearly everywhere (its points as they are when strictly convex, else
  // their hull).
  // A round piece (support Lipschitz constant well below its radius, as for a many-sided
  // regular polygon) is the exception: its kind 2 points keep a first-order loss |u x a| w at
  // the vertices turned away from the hazard edges, while kind 1 loses only L_h w, so kind 1
  // always joins in.
  const bool centred = centre.x == 0.0 && centre.y == 0.0;
  const bool round_piece = centred && piece_lipschitz_[h] <= 0.5 * piece_radius_[h];
  if (!round_piece && count == pairs && count >= 3) {
    if (strictly_convex({points_.data(), count})) {
      commit_relaxed({points_.data(), count}, tag, to);
      return;
    }
    // Complete but not strictly convex (near-collinear points, most often the kind-2b point
    // between its two neighbours on a narrow interval): their hull is the relaxed obstacle, a
    // sort of the points; kind 1 would add nothing on the paper map (the bounds, the nodes and
    // the answers of 200 targets are the same with it) and costs an erosion.
    if (meter_.charge(16 * static_cast<std::int64_t>(count))) return;
    commit_hull({points_.data(), count}, tag, to);
    return;
  }
  // Otherwise kind 1 joins in, and the hull of both is the relaxed obstacle: an erosion and a
  // sort of some 3 n points, charged (and for a large obstacle predicted) before they start;
  // once the meter has stopped, the caller drops the whole set.
  if (meter_.charge(16 * static_cast<std::int64_t>(count + 2 * exact.size()))) return;
  {
    const std::span<Vec2> out{clip_.data(), 2 * exact.size()};
    const std::span<Vec2> scratch{clip_.data() + out.size(), out.size()};
    // About F, the support of A(theta) changes by at most min(r_h chord, L_h w) over the
    // interval (L_h: support_lipschitz); about another turning point, by |a + centre| chord.
    double drop = std::min(piece_radius_[h] * chord, piece_lipschitz_[h] * w);
    if (!centred) {
      double radius = 0.0;
      for (const Vec2 a : av) radius = std::max(radius, norm(a + centre));
      drop = radius * chord;
    }
    const std::size_t m1 =
        erode_convex(exact, exact_normals, drop + extra, merge_tol, out, scratch, &meter_);
    if (meter_.expired()) return;  // the caller drops the whole set
    for (std::size_t m = 0; m < m1; ++m) points_[count++] = out[m];
  }
  commit_hull({points_.data(), count}, tag, to);
}

void HeadingSolver::commit_hull(std::span<Vec2> points, std::uint32_t tag, ObstacleSet& to) {
  const double merge_tol = 1e-3 * scenario_.tolerance();
  if (points.size() < 3) return;
  if (!growth_.empty()) {
    if (relaxed_.size() < points.size() + 1) {
      relaxed_.resize(points.size() + 1);  // grows only: warm solves reuse it
    }
    const std::size_t n = convex_hull_into(points, relaxed_);
    if (n >= 3 && signed_area2({relaxed_.data(), n}) > merge_tol * merge_tol) {
      commit_relaxed({relaxed_.data(), n}, tag, to);
    }
    return;
  }
  const std::span<Vec2> slot = to.reserve_vertices(points.size() + 1);
  const std::size_t n = convex_hull_into(points, slot);
  if (n < 3 || signed_area2(slot.first(n)) <= merge_tol * merge_tol) {
    to.cancel();
  } else {
    to.commit(n, tag);
  }
}

void HeadingSolver::commit_relaxed(std::span<const Vec2> relaxed, std::uint32_t tag,
                                   ObstacleSet& to) {
  if (growth_.empty()) {
    const std::span<Vec2> slot = to.reserve_vertices(relaxed.size());
    std::copy(relaxed.begin(), relaxed.end(), slot.begin());
    to.commit(relaxed.size(), tag);
    return;
  }
  // R subset of H (+) A(theta) for every theta of the interval implies R (+) E subset of
  // (H (+) E) (+) A(theta): Minkowski sums keep inclusions (docs/certificate.md section 8.1);
  // so does R (+) E' for the coarse E' inside E (set_coarse_growth).
  const std::span<const Vec2> e = coarse_now_ ? coarse_growth_ : growth_;
  const std::span<const Vec2> e_normals = coarse_now_ ? coarse_growth_normals_ : growth_normals_;
  const std::size_t room = relaxed.size() + e.size();
  if (relaxed_normals_.size() < relaxed.size()) relaxed_normals_.resize(relaxed.size());
  const std::span<Vec2> normals{relaxed_normals_.data(), relaxed.size()};
  unit_normals(relaxed, normals);
  const std::span<Vec2> slot = to.reserve_vertices(room);
  to.commit_with_normals(
      minkowski_sum(relaxed, normals, e, e_normals, slot, to.reserved_normals(room)), tag);
}

std::optional<FreePoint> HeadingSolver::free_point(const ObstacleSet& obstacles, Vec2 target,
                                                   double limit, Vec2 sweep, double grow) {
  const double tol = scenario_.tolerance();
  FreePointQuery q;
  q.target = target;
  q.weights = scenario_.weights;
  // The bound and the exact solve count the same points as free: the region and the
  // obstacles with the same tolerance (docs/certificate.md section 4, "Termination"). Were
  // the bound's free set larger at zero width (as when it also admitted verify's whole
  // tolerance), poses in the difference would keep every bound finite while the exact solve
  // never finds them, and intervals would split without end.
  q.region = grow > 0.0 ? scenario_.region.inflated(grow) : scenario_.region;
  q.sweep = sweep;
  q.limit = limit;
  // A tenth of verify's tolerance: a point accepted here is deeper than verify allows by no
  // more than rounding (~1e-15 D_sr) plus the region clamp (also <= this), so verify passes it.
  // For the bound, counting shallow points as free only enlarges the free set: still a bound.
  q.inside_tol = 0.1 * tol;
  q.meter = &meter_;
  return nearest_free_point(obstacles, q, free_ws_);
}

std::optional<FreePoint> HeadingSolver::solve_within(double theta_rad, double half_width,
                                                     Vec2 target, double limit) {
  prepare(theta_rad, target, limit);
  if (meter_.expired()) return std::nullopt;
  if (half_width < 0.0) return prepared_solve(limit);
  return relaxed_free_point(half_width, {0.0, 0.0}, limit, {0.0, 0.0}, 0.0);
}

std::optional<FreePoint> HeadingSolver::search(double theta_rad, double half_width, Vec2 target,
                                               double limit) {
  if (std::isfinite(limit)) return solve_within(theta_rad, half_width, target, limit);
  // No incumbent: grow the search radius so that the cost follows the hazards near the target.
  const Box2 r = scenario_.region.inflated(scenario_.tolerance());
  double cover = 0.0;  // W-distance from the target to the farthest region corner
  for (Vec2 corner : {r.min, r.max, Vec2{r.min.x, r.max.y}, Vec2{r.max.x, r.min.y}}) {
    cover = std::max(cover, weighted_offset(scenario_.weights, corner, target));
  }
  const double w_max = std::sqrt(std::max(scenario_.weights.x, scenario_.weights.y));
  double radius = std::max(2.0 * lander_radius_ * w_max, 1e-3 * scenario_.d_sr() * w_max);
  for (;;) {
    const bool covers_region = radius > cover;
    const double lim = covers_region ? cover * (1.0 + 1e-9) + scenario_.tolerance() : radius;
    if (auto found = solve_within(theta_rad, half_width, target, lim)) return found;
    if (covers_region || meter_.expired()) return std::nullopt;
    radius *= 2.0;
  }
}

std::optional<FreePoint> HeadingSolver::solve(double theta_rad, Vec2 target, double limit) {
  return search(theta_rad, -1.0, target, limit);
}

std::optional<FreePoint> HeadingSolver::interval_bound(double theta_m, double half_width,
                                                       Vec2 target, double limit) {
  return search(theta_m, std::abs(half_width), target, limit);
}

void HeadingSolver::prepare(double theta_rad, Vec2 target, double limit) {
  prepared_target_ = target;
  collect_pairs(theta_rad, reach_box(target, limit), target, limit, obstacles_);
}

std::optional<FreePoint> HeadingSolver::prepared_bound(double half_width, double limit) {
  return relaxed_free_point(std::abs(half_width), {0.0, 0.0}, limit, {0.0, 0.0}, 0.0);
}

// The exact obstacles built lazily, as the relaxed ones are (relaxed_free_point): the nearest
// free point of the obstacles built so far is the answer once no obstacle left unbuilt can hold
// it, which its box tells (an obstacle holds a point deeper than the query's depth only if its
// box does).
std::optional<FreePoint> HeadingSolver::prepared_solve(double limit) {
  const double depth = 0.1 * scenario_.tolerance();  // the query's (free_point())
  build_holding(prepared_target_, depth);
  for (;;) {
    if (meter_.expired()) return std::nullopt;
    const auto found = free_point(obstacles_, prepared_target_, limit);
    if (!found || meter_.expired()) return found;
    if (!build_holding(found->p, depth)) {
      if (meter_.expired()) return std::nullopt;
      return found;
    }
  }
}

// Kind 3 (docs/certificate.md section 3): with the lander turning about F + c, the pose
// (F, theta_m + delta) places every piece where (G, theta_m + delta) turned about G + c does,
// G = F + u(delta), u(delta) = R(delta) c - c. The relaxed obstacles about c contain G for no
// safe pose; G lies in the region grown by |u| <= |c| 2 sin(w / 2); and |F - L|_W is the
// W-distance from G to L + u(delta), a point of an arc that lies within |c| (1 - cos w) of the
// segment L +/- sin(w) perp(c). So the distance from the free set to that segment, less
// sqrt(max q) |c| (1 - cos w), bounds every safe pose of the interval.
std::optional<FreePoint> HeadingSolver::prepared_bound_about(Vec2 centre, double half_width,
                                                             double limit) {
  const double w = std::min(std::abs(half_width), kPi);
  const double c = norm(centre);
  if (c == 0.0) return prepared_bound(half_width, limit);
  const double w_max = std::sqrt(std::max(scenario_.weights.x, scenario_.weights.y));
  const double sag = w_max * c * 2.0 * std::sin(0.5 * w) * std::sin(0.5 * w) * (1.0 + 1e-12);
  const double grow = c * 2.0 * std::sin(0.5 * w) * (1.0 + 1e-12);
  auto found = relaxed_free_point(w, centre, limit + sag, perp(centre) * std::sin(w), grow);
  if (!found) return std::nullopt;
  found->distance = std::max(0.0, found->distance - sag);
  return found;
}

std::optional<Vec2> HeadingSolver::contact_centre(Vec2 p) const {
  // The two obstacles whose boundary is nearest to p, with the edge that is nearest.
  struct Contact {
    double gap = kInf;
    std::size_t obstacle = 0;
    std::size_t edge = 0;
  };
  Contact first;
  Contact second;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    if (obstacles_.tag(i) >= kKeepOutTag) continue;
    const auto v = obstacles_.vertices(i);
    const auto n = obstacles_.normals(i);
    double best = -kInf;
    std::size_t edge = 0;
    for (std::size_t e = 0; e < v.size(); ++e) {
      const double s = dot(n[e], p - v[e]);
      if (s > best) {
        best = s;
        edge = e;
      }
    }
    const Contact c{std::abs(best), i, edge};
    if (c.gap < first.gap) {
      second = first;
      first = c;
    } else if (c.gap < second.gap) {
      second = c;
    }
  }
  if (!std::isfinite(second.gap)) return std::nullopt;
  const std::uint32_t hazard_count = static_cast<std::uint32_t>(scenario_.hazards.size());
  // The contact point relative to F and the contact normal of one C_hk edge: a hazard edge
  // against a lander vertex a (the point -a), or a lander edge against a hazard vertex.
  const auto contact = [&](const Contact& c, Vec2& point, Vec2& normal) {
    const std::uint32_t tag = obstacles_.tag(c.obstacle);
    normal = obstacles_.normals(c.obstacle)[c.edge];
    const ConvexPolygon& hazard = scenario_.hazards[tag % hazard_count];
    const std::span<const Vec2> av = rotated_[tag / hazard_count];
    double facing = -kInf;
    for (const Vec2 hn : hazard.normals()) facing = std::max(facing, dot(hn, normal));
    if (facing > 1.0 - 1e-9) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < av.size(); ++i) {
        if (dot(av[i], normal) > dot(av[best], normal)) best = i;
      }
      point = -av[best];
    } else {
      const auto hv = hazard.vertices();
      std::size_t best = 0;
      for (std::size_t i = 1; i < hv.size(); ++i) {
        if (dot(hv[i], normal) > dot(hv[best], normal)) best = i;
      }
      point = hv[best] - p;
    }
  };
  Vec2 r1, n1, r2, n2;
  contact(first, r1, n1);
  contact(second, r2, n2);
  const double det = cross(n1, n2);
  if (std::abs(det) < 1e-3) return std::nullopt;
  // r1 + t n1 = r2 + s n2: cross with n2.
  const double t = cross(r2 - r1, n2) / det;
  const Vec2 centre = r1 + n1 * t;
  if (!(norm(centre) <= 100.0 * lander_radius_)) return std::nullopt;
  return centre;
}

}  // namespace landsite
