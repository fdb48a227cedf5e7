#include "exact/interval_relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/polygon_offset.hpp"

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

// The support of K_a = { a - R(delta) a : |delta| <= w } along the unit vector u (section 3 of
// docs/certificate.md): u . a - |a| cos(min(|beta| + w, pi)), beta the angle from a to u.
double arc_support(Vec2 u, Vec2 a, double ra, const IntervalTurn& t) noexcept {
  const double ua = dot(u, a);
  if (ua < -ra * t.cos_w) return ua + ra;  // |beta| + w > pi: the arc can turn a to face u
  return std::max(ua * t.one_minus_cos + std::abs(cross(u, a)) * t.sin_w, 0.0);
}

// A piece's edges at the bound's heading: outward unit normals m and offsets d = m . a from the
// turning point.
struct PieceEdges {
  std::span<const Vec2> m;
  std::span<const double> d;
};

// Kind 2b (docs/certificate.md section 3): the foot z of the perpendicular from the turning
// point (the origin of A' = A + centre) onto the line of edge v -> v + 1 of A', when the disc of
// radius `margin` about z lies in R(delta) A' for every |delta| <= w, i.e. for every edge
// (outward normal m, offset d = m . a) the arc R(-delta) z keeps m . R(-delta) z + margin <= d.
// The largest m . R(-delta) z over the arc is |z| when the angle beta from m to z is at most w,
// else (m . z) cos w + |m x z| sin w. Then hazard vertex + z - centre lies in every C'(delta).
// z does not depend on the hazard, so find_foot_points() finds it once per piece.
std::optional<Vec2> edge_foot_point(const PieceEdges& edges, std::size_t v, const IntervalTurn& t,
                                    double margin) noexcept {
  const std::span<const Vec2> m = edges.m;
  const std::span<const double> d = edges.d;
  // On the edge's line moved in by the margin; a turning point outside that line (d < 0) needs
  // the foot pushed out to d / cos w, where the tangent lines at +/- w cross.
  const double dv = d[v] - margin;
  const double along = dv > 0.0 ? dv : dv / t.cos_w;
  const Vec2 z = m[v] * along;
  const double zn = std::abs(along);
  for (std::size_t i = 0; i < m.size(); ++i) {
    // i == v holds by construction: the largest m . R(-delta) z is d.
    if (i == v) continue;
    const Vec2 mi = m[i];
    const double mz = dot(mi, z);
    const double reach = mz >= zn * t.cos_w ? zn : mz * t.cos_w + std::abs(cross(mi, z)) * t.sin_w;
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

// The vertex where a Minkowski merge starts (minkowski_sum in the geometry kernels): the lowest,
// then leftmost.
std::size_t lowest_vertex(std::span<const Vec2> p) noexcept {
  std::size_t m = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i].y < p[m].y || (p[i].y == p[m].y && p[i].x < p[m].x)) m = i;
  }
  return m;
}

// What the kind-2 and kind-2b points of one obstacle are made of: the hazard H (or its base),
// its vertices' room to their other edges, the piece A(theta_m), its kind-2b points and the turn.
struct RelaxedPair {
  std::span<const Vec2> hv;         // hazard vertices
  std::span<const Vec2> hn;         // hazard outward unit normals
  const double* gap;                // per hazard vertex: room (vertex_gaps)
  std::span<const Vec2> av;         // A(theta_m)
  const std::optional<Vec2>* foot;  // per piece edge: its kind-2b point
  const IntervalTurn& turn;
};

// Vertex hj of H (-) K_a + a, as the offset d from h_j to add to h_j + a: the crossing of hj's two
// edge lines shifted by the supports of K_a (plus `extra` and a slack that the membership test
// may use), when it satisfies every shifted edge (an edge of the erosion may vanish); `a` is the
// lander vertex about the turning point.
std::optional<Vec2> eroded_hazard_vertex(const RelaxedPair& pair, std::size_t hj, Vec2 a,
                                         WorkMeter& meter) {
  const IntervalTurn& t = pair.turn;
  const double slack = t.merge_tol;
  const std::size_t nh = pair.hv.size();
  const Vec2 n0 = pair.hn[hj == 0 ? nh - 1 : hj - 1];
  const Vec2 n1 = pair.hn[hj];
  const double det = cross(n0, n1);
  // Nearly parallel edges make the crossing ill-conditioned: leave the point out.
  if (!(det > 1e-6)) return std::nullopt;
  const double ra = std::sqrt(dot(a, a));
  const double s0 = arc_support(n0, a, ra, t) + t.extra + slack;
  const double s1 = arc_support(n1, a, ra, t) + t.extra + slack;
  const Vec2 d = Vec2{s1 * n0.y - s0 * n1.y, s0 * n1.x - s1 * n0.x} / det;
  // Every other shifted edge holds when the vertex's room to them (vertex_gaps) exceeds the
  // move plus the largest shift, |a| chord + extra + slack (the support of K_a is at most
  // |a| chord); otherwise test them one by one.
  if (std::sqrt(dot(d, d)) + ra * t.chord + t.extra + slack <= pair.gap[hj]) return d;
  // Testing every edge of a large hazard for every point would cost the square of its
  // vertices: such a point is left out instead (the hull only shrinks).
  if (nh > IntervalRelaxation::kMaxTestedVertices) return std::nullopt;
  meter.charge(static_cast<std::int64_t>(nh));  // read by the lazy bound's loop
  const Vec2 p = pair.hv[hj] + d;
  for (std::size_t e = 0; e < nh; ++e) {
    const double se = arc_support(pair.hn[e], a, ra, t) + t.extra + slack;
    if (!(dot(pair.hn[e], p - pair.hv[e]) <= -se + slack)) return std::nullopt;
  }
  return d;
}

// The points written and the merge steps taken: a complete set has a point at every step.
struct PointCount {
  std::size_t points = 0;
  std::size_t steps = 0;
};

// Kinds 2 and 2b, along the merge order of H (+) A(theta_m): only the pairs (hazard vertex hj,
// lander vertex v) whose h_j + a_v are vertices of C(theta_m) can be vertices of the relaxed
// obstacle, and the kind-2b point of lander edge v -> v + 1 where the merge takes it at hj; the
// other pairs lie deep inside, and leaving points out only shrinks a hull.
PointCount add_kind2_points(const RelaxedPair& pair, WorkMeter& meter, std::span<Vec2> out) {
  const std::size_t nh = pair.hv.size();
  const std::size_t na = pair.av.size();
  PointCount n;
  std::size_t i = 0;                        // hazard edges taken
  std::size_t j = 0;                        // lander edges taken
  std::size_t hj = lowest_vertex(pair.hv);  // (first + i) mod nh, kept without a division
  std::size_t v = lowest_vertex(pair.av);   // (first + j) mod na
  while (i < nh || j < na) {
    ++n.steps;
    const std::size_t hj1 = hj + 1 == nh ? 0 : hj + 1;
    const std::size_t v1 = v + 1 == na ? 0 : v + 1;
    // The arc of the vertex about the turning point F + centre (kind 3; centre 0: kind 2).
    const Vec2 a = pair.av[v] + pair.turn.centre;
    if (const std::optional<Vec2> d = eroded_hazard_vertex(pair, hj, a, meter)) {
      out[n.points++] = pair.hv[hj] + *d + pair.av[v];
    }
    // Advance as the Minkowski merge does (minkowski_sum in the geometry kernels).
    const Vec2 eh = pair.hv[hj1] - pair.hv[hj];
    const Vec2 ea = pair.av[v1] - pair.av[v];
    const double c = (i < nh && j < na) ? cross(eh, ea) : (i < nh ? 1.0 : -1.0);
    // The lander edge v -> v + 1 comes next at hazard vertex hj: its kind-2b point.
    if (c <= 0.0 && j < na) {
      if (const std::optional<Vec2>& z = pair.foot[v]) {
        out[n.points++] = pair.hv[hj] + *z - pair.turn.centre;
        ++n.steps;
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
  return n;
}

}  // namespace

IntervalTurn IntervalTurn::of(double half_width, Vec2 centre, double extra,
                              double merge_tol) noexcept {
  IntervalTurn t;
  t.w = std::min(std::abs(half_width), kPi);
  t.chord = 2.0 * std::sin(0.5 * t.w);
  t.sin_w = std::sin(t.w);
  t.cos_w = std::cos(t.w);
  t.one_minus_cos = 0.5 * t.chord * t.chord;  // 1 - cos w = 2 sin^2(w / 2)
  t.centre = centre;
  t.extra = extra;
  t.merge_tol = merge_tol;
  return t;
}

IntervalRelaxation::IntervalRelaxation(const Scenario& scenario, const ObstacleCache& cache,
                                       HazardGrowth& growth, WorkMeter& meter)
    : scenario_(scenario), cache_(cache), growth_(growth), meter_(meter) {
  const std::size_t pieces = scenario.lander.size();
  piece_radius_.resize(pieces);
  piece_lipschitz_.resize(pieces);
  foot_begin_.resize(pieces + 1, 0);
  std::size_t piece_max = 0;
  for (std::size_t h = 0; h < pieces; ++h) {
    piece_radius_[h] = scenario.lander[h].radius_about({0.0, 0.0});
    piece_lipschitz_[h] = std::min(support_lipschitz(scenario.lander[h]), piece_radius_[h]);
    piece_max = std::max(piece_max, scenario.lander[h].size());
    foot_begin_[h + 1] = foot_begin_[h] + scenario.lander[h].size();
  }
  foot_.resize(foot_begin_.back());
  foot_offset_.resize(piece_max);
  std::size_t hazard_max = 0;
  for (const ConvexPolygon& k : scenario.hazards) hazard_max = std::max(hazard_max, k.size());
  reset_vertex_gaps();
  clip_.resize(2 * (piece_max + hazard_max));
}

void IntervalRelaxation::prefault(std::size_t vertices, std::size_t largest_obstacle) {
  relaxed_.prefault(vertices);
  points_.resize(3 * largest_obstacle + 1);
  clip_.resize(4 * largest_obstacle);
}

double IntervalRelaxation::largest_piece_radius() const noexcept {
  double r_max = 0.0;
  for (const double r : piece_radius_) r_max = std::max(r_max, r);
  return r_max;
}

// Per hazard vertex, its room to the edges that do not meet it (kind 2 uses it to skip most
// membership tests). Quadratic in the vertices, so found for a hazard only when a bound first
// relaxes one of its obstacles (vertex_gaps): a solve touches a few dozen hazards of a map of
// thousands, and the sweep and MIQP methods relax none. Here only the room is made.
void IntervalRelaxation::reset_vertex_gaps() {
  const std::span<const ConvexPolygon> hazards = growth_.relaxed_hazards();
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
// (eroded_hazard_vertex).
const double* IntervalRelaxation::vertex_gaps(std::size_t k) {
  double* gap = &vertex_gap_[gap_begin_[k]];
  if (gap_ready_[k] != 0) return gap;
  gap_ready_[k] = 1;
  const ConvexPolygon& hz = growth_.relaxed_hazards()[k];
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

void IntervalRelaxation::begin(double half_width, double extra, Vec2 centre) {
  relaxed_.clear();
  // Dropping near-duplicate vertices of an eroded obstacle only shrinks it (see erode_convex);
  // 1e-12 D_sr is far below any length that matters and far above rounding.
  turn_ = IntervalTurn::of(half_width, centre, extra, 1e-3 * scenario_.tolerance());
  find_foot_points();
  growth_.choose_for(half_width);
}

// The kind-2b points of every lander edge for the bound begun (the cache's pieces at its middle
// heading): they depend on the piece only, not on the hazard, so each is found once per bound
// and not once per obstacle.
void IntervalRelaxation::find_foot_points() {
  const double margin = turn_.extra + turn_.merge_tol;
  for (std::size_t h = 0; h < cache_.piece_count(); ++h) {
    const std::span<const Vec2> av = cache_.piece(h);
    const std::size_t na = av.size();
    std::optional<Vec2>* foot = &foot_[foot_begin_[h]];
    if (na > kMaxTestedVertices) {  // quadratic in the piece's vertices: left out
      std::fill(foot, foot + na, std::nullopt);
      continue;
    }
    // The piece's unit normals at this heading (a valid piece has no edge of length 0).
    const std::span<const Vec2> m = cache_.piece_normals(h);
    for (std::size_t i = 0; i < na; ++i) foot_offset_[i] = dot(m[i], av[i] + turn_.centre);
    const PieceEdges edges{m, {foot_offset_.data(), na}};
    for (std::size_t v = 0; v < na; ++v) foot[v] = edge_foot_point(edges, v, turn_, margin);
  }
}

void IntervalRelaxation::relax(std::size_t i) {
  const ObstacleSet& exact = cache_.obstacles();
  const std::uint32_t tag = exact.tag(i);
  // Once stopped, relaxed_ is incomplete: the caller sees it and uses nothing of it.
  if (meter_.charge(4 * static_cast<std::int64_t>(exact.vertices(i).size()))) return;
  if (tag >= ObstacleCache::kKeepOutTag) {
    relax_keep_out(i);
    return;
  }
  const std::size_t h = cache_.piece_of(tag);
  const std::size_t k = cache_.hazard_of(tag);
  if (!growth_.active()) {
    relax_pair({exact.vertices(i), exact.normals(i)}, h, k, tag);
    return;
  }
  // Grown hazards: relax base (+) A(theta_m), built the first time a bound of this heading
  // needs it.
  const std::size_t b = growth_.base_obstacle(i, h, k);
  const ObstacleSet& base = growth_.base_obstacles();
  relax_pair({base.vertices(b), base.normals(b)}, h, k, tag);
}

// A keep-out does not turn; about F + centre it moves by R(delta) centre - centre, at most
// |centre| 2 sin(w / 2) (docs/certificate.md section 3, "Kind 3").
void IntervalRelaxation::relax_keep_out(std::size_t i) {
  const ObstacleSet& exact = cache_.obstacles();
  const auto v = exact.vertices(i);
  const double moved = norm(turn_.centre) * 2.0 * std::sin(0.5 * turn_.w);
  if (clip_.size() < 2 * v.size()) clip_.resize(2 * v.size());  // keep-outs: 64 vertices
  const std::span<Vec2> slot = relaxed_.reserve_vertices(2 * v.size());
  const std::size_t m = erode_convex(v, exact.normals(i), turn_.extra + moved, turn_.merge_tol,
                                     slot, {clip_.data(), 2 * v.size()});
  if (m == 0) {
    relaxed_.cancel();
  } else {
    relaxed_.commit(m, exact.tag(i));
  }
}

// Appends to relaxed_ a convex subset of every C_hk(theta), |theta - theta_m| <= w (see the
// comment at the top of this file); `exact` is C_hk(theta_m), A = the cache's piece h. The
// lander turns about F + centre, and the set is a subset of
// C_hk(theta) + R(theta - theta_m) centre - centre.
void IntervalRelaxation::relax_pair(const PolygonView& exact, std::size_t h, std::size_t k,
                                    std::uint32_t tag) {
  const ConvexPolygon& hazard = growth_.relaxed_hazards()[k];
  const RelaxedPair pair{hazard.vertices(), hazard.normals(),       vertex_gaps(k),
                         cache_.piece(h),   &foot_[foot_begin_[h]], turn_};
  const std::size_t need = 3 * exact.vertices.size() + pair.hv.size() + 2 * pair.av.size();
  if (points_.size() < need + 1) points_.resize(need + 1);
  if (clip_.size() < 4 * exact.vertices.size()) clip_.resize(4 * exact.vertices.size());
  const PointCount n = add_kind2_points(pair, meter_, points_);
  if (kind2_alone(h, n.points, n.steps)) {
    commit_kind2({points_.data(), n.points}, tag);
    return;
  }
  add_kind1_and_commit(exact, h, n.points, tag);
}

// Complete (the usual case for a small interval): kind 2 alone is the relaxed obstacle, tighter
// than kind 1 nearly everywhere. A round piece (support Lipschitz constant well below its
// radius, as for a many-sided regular polygon) is the exception: its kind 2 points keep a
// first-order loss |u x a| w at the vertices turned away from the hazard edges, while kind 1
// loses only L_h w, so kind 1 always joins in.
bool IntervalRelaxation::kind2_alone(std::size_t h, std::size_t points, std::size_t steps) const {
  const bool round_piece = turn_.about_f() && piece_lipschitz_[h] <= 0.5 * piece_radius_[h];
  return !round_piece && points == steps && points >= 3;
}

// The kind-2 points as they are when strictly convex, else their hull.
void IntervalRelaxation::commit_kind2(std::span<Vec2> points, std::uint32_t tag) {
  if (strictly_convex(points)) {
    commit_relaxed(points, tag);
    return;
  }
  // Complete but not strictly convex (near-collinear points, most often the kind-2b point
  // between its two neighbours on a narrow interval): their hull is the relaxed obstacle, a
  // sort of the points; kind 1 would add nothing on the paper map (the bounds, the nodes and
  // the answers of 200 targets are the same with it) and costs an erosion.
  if (meter_.charge(16 * static_cast<std::int64_t>(points.size()))) return;
  commit_hull(points, tag);
}

// Kind 1 joins the `count` kind-2 points, and the hull of both is the relaxed obstacle: an
// erosion and a sort of some 3 n points, charged (and for a large obstacle predicted) before
// they start; once the meter has stopped, the caller drops the whole set.
void IntervalRelaxation::add_kind1_and_commit(const PolygonView& exact, std::size_t h,
                                              std::size_t count, std::uint32_t tag) {
  const std::size_t n = exact.vertices.size();
  if (meter_.charge(16 * static_cast<std::int64_t>(count + 2 * n))) return;
  const std::span<Vec2> out{clip_.data(), 2 * n};
  const std::span<Vec2> scratch{clip_.data() + out.size(), out.size()};
  const std::size_t m1 = erode_convex(exact.vertices, exact.normals, kind1_erosion(h) + turn_.extra,
                                      turn_.merge_tol, out, scratch, &meter_);
  if (meter_.expired()) return;  // the caller drops the whole set
  for (std::size_t m = 0; m < m1; ++m) points_[count++] = out[m];
  commit_hull({points_.data(), count}, tag);
}

// About F, the support of A(theta) changes by at most min(r_h chord, L_h w) over the interval
// (L_h: support_lipschitz); about another turning point, by |a + centre| chord.
double IntervalRelaxation::kind1_erosion(std::size_t h) const {
  if (turn_.about_f()) {
    return std::min(piece_radius_[h] * turn_.chord, piece_lipschitz_[h] * turn_.w);
  }
  double radius = 0.0;
  for (const Vec2 a : cache_.piece(h)) radius = std::max(radius, norm(a + turn_.centre));
  return radius * turn_.chord;
}

// Appends the convex hull of `points` (reordered) as a relaxed obstacle, unless it has (near)
// zero area.
void IntervalRelaxation::commit_hull(std::span<Vec2> points, std::uint32_t tag) {
  const double merge_tol = turn_.merge_tol;
  if (points.size() < 3) return;
  if (growth_.active()) {
    const std::span<Vec2> hull = growth_.hull_room(points.size() + 1);
    const std::size_t n = convex_hull_into(points, hull);
    if (n >= 3 && signed_area2(hull.first(n)) > merge_tol * merge_tol) {
      growth_.commit(hull.first(n), tag, relaxed_);
    }
    return;
  }
  const std::span<Vec2> slot = relaxed_.reserve_vertices(points.size() + 1);
  const std::size_t n = convex_hull_into(points, slot);
  if (n < 3 || signed_area2(slot.first(n)) <= merge_tol * merge_tol) {
    relaxed_.cancel();
  } else {
    relaxed_.commit(n, tag);
  }
}

// Appends the relaxed obstacle `relaxed` (convex, CCW), plus the hazard growth if any.
void IntervalRelaxation::commit_relaxed(std::span<const Vec2> relaxed, std::uint32_t tag) {
  if (growth_.active()) {
    growth_.commit(relaxed, tag, relaxed_);
    return;
  }
  const std::span<Vec2> slot = relaxed_.reserve_vertices(relaxed.size());
  std::copy(relaxed.begin(), relaxed.end(), slot.begin());
  relaxed_.commit(relaxed.size(), tag);
}

}  // namespace landsite
