#include "exact/free_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/polygon_offset.hpp"
#include "geometry/weighted.hpp"
#include "landsite/scenario.hpp"

namespace landsite {
namespace {

constexpr std::uint32_t kRegionEdge = std::numeric_limits<std::uint32_t>::max();

Box2 segment_box(Vec2 a, Vec2 b) {
  Box2 box;
  box.expand(a);
  box.expand(b);
  return box;
}

Vec2 clamp_to(const Box2& box, Vec2 p) {
  return {std::clamp(p.x, box.min.x, box.max.x), std::clamp(p.y, box.min.y, box.max.y)};
}

bool has_sweep(const FreePointQuery& q) noexcept { return q.sweep.x != 0.0 || q.sweep.y != 0.0; }

// Counts `units` of the query's work (about one edge or vertex each); true when the meter's
// deadline has passed and the query must stop (work_meter.hpp).
bool stop(const FreePointQuery& q, std::size_t units) noexcept {
  return q.meter != nullptr && q.meter->charge(static_cast<std::int64_t>(units));
}

// A lower estimate of the W-distance from the query's target to a box: to L, less the
// segment's half-length (the triangle inequality).
double box_distance(const FreePointQuery& q, const Box2& box) noexcept {
  const double d = weighted_distance_to_box(q.weights, q.target, box);
  if (!has_sweep(q)) return d;
  return d - std::sqrt(q.weights.x * q.sweep.x * q.sweep.x + q.weights.y * q.sweep.y * q.sweep.y);
}

// A box holding every point within W-distance q.limit of the target (point or segment): a
// point outside it is farther than limit / sqrt(q) along an axis from every point of the
// target. Padded by a relative 1e-9 so that rounding can only keep a point, never drop one.
Box2 reach_box(const FreePointQuery& q) noexcept {
  if (!std::isfinite(q.limit)) return Box2{{-kInf, -kInf}, {kInf, kInf}};
  const double rx = (q.limit / std::sqrt(q.weights.x) + std::abs(q.sweep.x)) * (1.0 + 1e-9);
  const double ry = (q.limit / std::sqrt(q.weights.y) + std::abs(q.sweep.y)) * (1.0 + 1e-9);
  return {{q.target.x - rx, q.target.y - ry}, {q.target.x + rx, q.target.y + ry}};
}

// Adds the W-closest points of [a, b] to the target and the vertex a as candidates, and keeps
// the edge for the crossing step, when any of it lies within the limit. For a point target the
// closest point is the W-projection of L; for a segment target S the distance to S is convex
// along the edge, and the closest points of two segments are a crossing (distance 0), the
// projection of an end of S onto [a, b], or an end of [a, b] (a vertex, itself a candidate).
// A projection clamped to an end of its edge is that end, a vertex that is a candidate already
// (as `a` of this edge, or of the next one, which is within the limit whenever that end is), so
// only projections inside the edge are added.
// `reach` is reach_box(q): an edge whose box misses it is out of reach, found by four
// comparisons before the distance to its box.
void add_edge(const FreePointQuery& q, const Box2& reach, Vec2 a, Vec2 b, std::uint32_t owner,
              FreePointWorkspace& ws) {
  const Box2 box = segment_box(a, b);
  if (!box.intersects(reach) || box_distance(q, box) >= q.limit) return;
  const Vec2 e = b - a;
  const Vec2 we{q.weights.x * e.x, q.weights.y * e.y};
  const double len2 = dot(we, e);
  // The projection of p onto [a, b] as its parameter along the edge, unclamped.
  const auto along = [&](Vec2 p) { return len2 > 0.0 ? dot(we, p - a) / len2 : 0.0; };
  if (!has_sweep(q)) {
    const double t = along(q.target);
    const bool interior = t > 0.0 && t < 1.0;
    const Vec2 proj = interior ? a + e * t : (t <= 0.0 ? a : b);
    const double d = weighted_offset(q.weights, proj, q.target);
    if (d >= q.limit) return;  // the nearest point of the edge is out of reach
    if (interior && d >= ws.blocked_within) ws.candidates.push_back({d, proj});
  } else {
    const Vec2 s0 = q.target - q.sweep;
    const Vec2 s1 = q.target + q.sweep;
    double nearest = kInf;
    const auto add = [&](Vec2 p) {
      const double d = target_distance(q, p);
      nearest = std::min(nearest, d);
      if (d < q.limit && d >= ws.blocked_within) ws.candidates.push_back({d, p});
    };
    for (const Vec2 end : {s0, s1}) {
      const double t = along(end);
      if (t > 0.0 && t < 1.0) add(a + e * t);
    }
    if (const auto x = segment_intersection(a, b, s0, s1)) add(*x);
    nearest = std::min(nearest, target_distance(q, b));
    nearest = std::min(nearest, target_distance(q, a));
    if (nearest >= q.limit) return;
  }
  const double da = target_distance(q, a);
  if (da < q.limit && da >= ws.blocked_within) ws.candidates.push_back({da, a});
  // An edge within the blocked distance all along (the distance is convex along it, so
  // largest at an end) has no crossing that could be free.
  if (da < ws.blocked_within && target_distance(q, b) < ws.blocked_within) return;
  ws.edges.push_back({a, b, box, owner});
}

void add_crossing(const FreePointQuery& q, const FreePointWorkspace::Edge& e,
                  const FreePointWorkspace::Edge& f, FreePointWorkspace& ws) {
  if (!e.box.intersects(f.box)) return;
  if (const auto x = segment_intersection(e.a, e.b, f.a, f.b)) {
    const double d = target_distance(q, *x);
    if (d < q.limit && d >= ws.blocked_within) ws.candidates.push_back({d, *x});
  }
}

// Above this many edge pairs of two groups, their crossings are found by a sweep over x.
constexpr std::size_t kSweepPairs = 1024;

// The crossings of the edges near_a with the edges near_b by a sweep over x: an edge is
// compared only with the other group's edges whose x range contains its left end. The
// boundary of a convex obstacle has at most two edges over any x (its upper and lower chains,
// plus vertical edges), so the work is linear in the edges rather than their product; every
// pair whose boxes meet is still compared (one of the two starts inside the other's x range).
// False when the query's deadline stopped it first.
bool cross_by_sweep(const FreePointQuery& q, FreePointWorkspace& ws) {
  const auto left = [&](std::uint32_t i) { return ws.edges[i].box.min.x; };
  const auto by_left = [&](std::uint32_t i, std::uint32_t j) {
    return left(i) < left(j) || (left(i) == left(j) && i < j);
  };
  // A sort costs some log2(n) units per edge: charged before it starts.
  if (stop(q, 16 * (ws.near_a.size() + ws.near_b.size()))) return false;
  std::sort(ws.near_a.begin(), ws.near_a.end(), by_left);
  std::sort(ws.near_b.begin(), ws.near_b.end(), by_left);
  ws.active_a.clear();
  ws.active_b.clear();
  const auto prune = [&](std::vector<std::uint32_t>& active, double x) {
    std::erase_if(active, [&](std::uint32_t i) { return ws.edges[i].box.max.x < x; });
  };
  std::size_t ia = 0;
  std::size_t ib = 0;
  while (ia < ws.near_a.size() || ib < ws.near_b.size()) {
    const bool from_a =
        ib == ws.near_b.size() || (ia < ws.near_a.size() && !by_left(ws.near_b[ib], ws.near_a[ia]));
    const std::uint32_t e = from_a ? ws.near_a[ia++] : ws.near_b[ib++];
    const double x = left(e);
    std::vector<std::uint32_t>& own = from_a ? ws.active_a : ws.active_b;
    std::vector<std::uint32_t>& other = from_a ? ws.active_b : ws.active_a;
    prune(other, x);
    if (stop(q, 1 + other.size())) return false;
    for (std::uint32_t f : other) {
      // The pair in the order of the direct loop (edge of group a first).
      if (from_a) {
        add_crossing(q, ws.edges[e], ws.edges[f], ws);
      } else {
        add_crossing(q, ws.edges[f], ws.edges[e], ws);
      }
    }
    prune(own, x);
    own.push_back(e);
  }
  return true;
}

// Edges of one obstacle meet only at its vertices (already candidates), the region's own edges
// likewise at its corners: crossings come from pairs of groups. Only groups whose boxes meet can
// cross, and of those only the edges that meet the other group's box, which keeps the work near
// linear in the number of edges for the scattered obstacles of a map.
// False when the query's deadline stopped it first.
bool add_crossings(const FreePointQuery& q, FreePointWorkspace& ws) {
  ws.groups.clear();
  const std::uint32_t n = static_cast<std::uint32_t>(ws.edges.size());
  if (stop(q, n)) return false;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (i == 0 || ws.edges[i].obstacle != ws.edges[i - 1].obstacle) {
      ws.groups.push_back({i, i, Box2{}});
    }
    auto& g = ws.groups.back();
    g.end = i + 1;
    g.box.expand(ws.edges[i].box.min);
    g.box.expand(ws.edges[i].box.max);
  }
  // Pairs of groups whose boxes meet, by a sweep over the boxes sorted by their left side
  // (ties by index, so that the order of the candidates never depends on anything else).
  const std::uint32_t groups = static_cast<std::uint32_t>(ws.groups.size());
  ws.order.resize(groups);
  for (std::uint32_t i = 0; i < groups; ++i) ws.order[i] = i;
  if (stop(q, 16 * static_cast<std::size_t>(groups))) return false;
  std::sort(ws.order.begin(), ws.order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const double xa = ws.groups[a].box.min.x;
    const double xb = ws.groups[b].box.min.x;
    return xa < xb || (xa == xb && a < b);
  });
  for (std::uint32_t gi = 0; gi < groups; ++gi) {
    const auto& g = ws.groups[ws.order[gi]];
    for (std::uint32_t hi = gi + 1; hi < groups; ++hi) {
      const auto& h = ws.groups[ws.order[hi]];
      if (h.box.min.x > g.box.max.x) break;  // and so are all later ones
      if (stop(q, 1)) return false;
      if (!g.box.intersects(h.box)) continue;
      if (stop(q, (g.end - g.begin) + (h.end - h.begin))) return false;
      ws.near_a.clear();
      ws.near_b.clear();
      for (std::uint32_t i = g.begin; i < g.end; ++i) {
        if (ws.edges[i].box.intersects(h.box)) ws.near_a.push_back(i);
      }
      if (ws.near_a.empty()) continue;
      for (std::uint32_t j = h.begin; j < h.end; ++j) {
        if (ws.edges[j].box.intersects(g.box)) ws.near_b.push_back(j);
      }
      if (ws.near_a.size() * ws.near_b.size() > kSweepPairs) {
        if (!cross_by_sweep(q, ws)) return false;
        continue;
      }
      if (stop(q, ws.near_a.size() * ws.near_b.size())) return false;
      for (std::uint32_t i : ws.near_a) {
        const auto& e = ws.edges[i];
        for (std::uint32_t j : ws.near_b) add_crossing(q, e, ws.edges[j], ws);
      }
    }
  }
  return true;
}

}  // namespace

double target_distance(const FreePointQuery& q, Vec2 p) noexcept {
  if (!has_sweep(q)) return weighted_offset(q.weights, p, q.target);
  const Vec2 s = weighted_projection(q.weights, q.target - q.sweep, q.target + q.sweep, p);
  return weighted_offset(q.weights, p, s);
}

namespace {

// p strictly inside the CCW convex polygon `c`: a binary search over the fan of triangles from
// c[0], then the one edge that closes p's triangle.
bool strictly_inside_convex(std::span<const Vec2> c, Vec2 p) noexcept {
  const std::size_t m = c.size();
  if (m < 3) return false;
  const Vec2 o = c[0];
  if (!(cross(c[1] - o, p - o) > 0.0) || !(cross(c[m - 1] - o, p - o) < 0.0)) return false;
  std::size_t lo = 1;  // cross(c[lo] - o, p - o) > 0 >= ... until hi
  std::size_t hi = m - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (cross(c[mid] - o, p - o) >= 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return cross(c[hi] - c[lo], p - c[lo]) > 0.0;
}

// Obstacle i eroded by inside_tol (docs/certificate.md section 6): a point deeper than
// inside_tol in the obstacle is exactly a point of the erosion's interior. Built once per
// query and obstacle.
std::span<const Vec2> core_of(const ObstacleSet& obstacles, std::size_t i, const FreePointQuery& q,
                              FreePointWorkspace& ws) {
  if (ws.core_begin[i] < 0) {
    const auto v = obstacles.vertices(i);
    // Charged only: the candidate loop that asked reads the meter at its next step.
    if (q.meter != nullptr) q.meter->charge(static_cast<std::int64_t>(2 * v.size()));
    const std::size_t start = ws.core.size();
    ws.core.resize(start + 2 * v.size());
    if (ws.core_scratch.size() < 2 * v.size()) ws.core_scratch.resize(2 * v.size());
    // Merging vertices closer than 1e-3 inside_tol shrinks the erosion by at most that: a
    // point counted free may be deeper than inside_tol by 1e-13 D_sr, far inside verify's tol.
    // Where short edges vanish the erosion clips, quadratically in the vertices: metered too.
    // Once stopped, this core is empty and wrong, and the query that asked answers nothing.
    const std::size_t n = erode_convex(v, obstacles.normals(i), q.inside_tol, 1e-3 * q.inside_tol,
                                       {ws.core.data() + start, 2 * v.size()},
                                       {ws.core_scratch.data(), 2 * v.size()}, q.meter);
    ws.core.resize(start + n);
    ws.core_begin[i] = static_cast<std::int64_t>(start);
    ws.core_size[i] = static_cast<std::uint32_t>(n);
  }
  return {ws.core.data() + ws.core_begin[i], ws.core_size[i]};
}

// Deeper than `depth` behind every edge; the first edge that p is not behind settles it.
bool behind_every_edge(const ObstacleSet& obstacles, std::size_t i, Vec2 p, double depth) noexcept {
  const auto v = obstacles.vertices(i);
  const auto n = obstacles.normals(i);
  for (std::size_t e = 0; e < v.size(); ++e) {
    if (!(dot(n[e], p - v[e]) < -depth)) return false;
  }
  return true;
}

bool inside(const ObstacleSet& obstacles, std::size_t i, const FreePointQuery& q, Vec2 p,
            FreePointWorkspace* ws) {
  // Deeper than inside_tol inside the obstacle implies as deep inside its box.
  if (!obstacles.box(i).inflated(-q.inside_tol).contains(p)) return false;
  if (ws != nullptr && obstacles.vertices(i).size() > kBinarySearchVertices) {
    return strictly_inside_convex(core_of(obstacles, i, q, *ws), p);
  }
  return behind_every_edge(obstacles, i, p, q.inside_tol);
}

// is_free, testing first the obstacle that blocked the previous candidate: candidates come in
// order of distance and the nearest ones mostly lie inside the same few obstacles around the
// target, so a blocked candidate usually costs one test instead of one per obstacle.
// Above this many obstacles a query builds the grid of FreePointWorkspace.
constexpr std::size_t kGridObstacles = 24;

// The grid over the obstacles' boxes shrunk by inside_tol (a point deeper than inside_tol in an
// obstacle lies in that box, so the obstacles listed in its cell are the only ones to test).
void build_grid(const ObstacleSet& obstacles, const FreePointQuery& q, FreePointWorkspace& ws) {
  ws.grid_n = 0;
  if (obstacles.size() <= kGridObstacles) return;
  Box2 all;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Box2 b = obstacles.box(i).inflated(-q.inside_tol);
    if (b.min.x > b.max.x || b.min.y > b.max.y) continue;
    all.expand(b.min);
    all.expand(b.max);
  }
  if (!(all.max.x > all.min.x && all.max.y > all.min.y)) return;
  const int n =
      std::clamp(static_cast<int>(std::sqrt(static_cast<double>(obstacles.size()))), 4, 64);
  ws.grid_box = all;
  ws.grid_n = n;
  ws.grid_cell_x = (all.max.x - all.min.x) / n;
  ws.grid_cell_y = (all.max.y - all.min.y) / n;
  const std::size_t cells = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  ws.cell_begin.assign(cells + 1, 0);
  const auto cell_range = [&](const Box2& b, int& x0, int& x1, int& y0, int& y1) {
    const auto cx = [&](double x) {
      return std::clamp(static_cast<int>(std::floor((x - all.min.x) / ws.grid_cell_x)), 0, n - 1);
    };
    const auto cy = [&](double y) {
      return std::clamp(static_cast<int>(std::floor((y - all.min.y) / ws.grid_cell_y)), 0, n - 1);
    };
    x0 = cx(b.min.x);
    x1 = cx(b.max.x);
    y0 = cy(b.min.y);
    y1 = cy(b.max.y);
  };
  // Two passes (count, then fill) over the cells each box covers, one past the cell on each side
  // so that rounding in the cell of a point can never miss an obstacle.
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t c = 0; c < cells; ++c) ws.cell_begin[c + 1] += ws.cell_begin[c];
      ws.cell_items.resize(ws.cell_begin[cells]);
      ws.cell_fill.assign(ws.cell_begin.begin(), ws.cell_begin.end() - 1);
    }
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const Box2 b = obstacles.box(i).inflated(-q.inside_tol);
      if (b.min.x > b.max.x || b.min.y > b.max.y) continue;
      int x0, x1, y0, y1;
      cell_range(b, x0, x1, y0, y1);
      x0 = std::max(0, x0 - 1);
      y0 = std::max(0, y0 - 1);
      x1 = std::min(n - 1, x1 + 1);
      y1 = std::min(n - 1, y1 + 1);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const std::size_t c = static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x);
          if (pass == 0) {
            ++ws.cell_begin[c + 1];
          } else {
            ws.cell_items[ws.cell_fill[c]++] = static_cast<std::uint32_t>(i);
          }
        }
      }
    }
  }
}

// is_free, testing first the obstacle that blocked the previous candidate: candidates come in
// order of distance and the nearest ones mostly lie inside the same few obstacles around the
// target, so a blocked candidate usually costs one test instead of one per obstacle. With a
// grid only the obstacles listed in p's cell are tested (no other one can contain p).
bool is_free_hinted(const ObstacleSet& obstacles, const FreePointQuery& q, Vec2 p,
                    std::size_t& hint, FreePointWorkspace* ws) {
  if (!q.region.contains(p, q.inside_tol)) return false;
  if (hint < obstacles.size() && inside(obstacles, hint, q, p, ws)) return false;
  if (ws != nullptr && ws->grid_n > 0) {
    const Box2& g = ws->grid_box;
    if (!(p.x >= g.min.x && p.x <= g.max.x && p.y >= g.min.y && p.y <= g.max.y)) return true;
    const int n = ws->grid_n;
    const int x =
        std::clamp(static_cast<int>(std::floor((p.x - g.min.x) / ws->grid_cell_x)), 0, n - 1);
    const int y =
        std::clamp(static_cast<int>(std::floor((p.y - g.min.y) / ws->grid_cell_y)), 0, n - 1);
    const std::size_t c = static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x);
    for (std::uint32_t k = ws->cell_begin[c]; k < ws->cell_begin[c + 1]; ++k) {
      const std::size_t i = ws->cell_items[k];
      if (i != hint && inside(obstacles, i, q, p, ws)) {
        hint = i;
        return false;
      }
    }
    return true;
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (i != hint && inside(obstacles, i, q, p, ws)) {
      hint = i;
      return false;
    }
  }
  return true;
}

}  // namespace

bool deeper_than(const ObstacleSet& obstacles, std::size_t i, Vec2 p, double depth) noexcept {
  return obstacles.box(i).inflated(-depth).contains(p) && behind_every_edge(obstacles, i, p, depth);
}

bool is_free(const ObstacleSet& obstacles, const FreePointQuery& q, Vec2 p) noexcept {
  std::size_t hint = obstacles.size();
  return is_free_hinted(obstacles, q, p, hint, nullptr);
}

namespace {

// The W-distance from the target within which every point lies deeper than inside_tol in
// obstacle i, so that no candidate closer than it can be free: depth (the least distance inside
// the edges) is 1-Lipschitz, smallest over the target segment at an end (it is concave on the
// obstacle), and a W-distance d is at least sqrt(min(qx, qy)) times the Euclidean one. 0 when
// the target is not that deep in it.
double blocked_radius(const ObstacleSet& obstacles, std::size_t i, const FreePointQuery& q) {
  const auto v = obstacles.vertices(i);
  const auto n = obstacles.normals(i);
  const Vec2 ends[2] = {q.target - q.sweep, q.target + q.sweep};
  double depth = kInf;
  for (std::size_t e = 0; e < v.size(); ++e) {
    for (const Vec2 end : ends) depth = std::min(depth, dot(n[e], v[e] - end));
  }
  const double room = depth - q.inside_tol;
  if (!(room > 0.0)) return 0.0;
  // Less a relative 1e-9 for the rounding of the distances compared with it.
  return room * std::sqrt(std::min(q.weights.x, q.weights.y)) * (1.0 - 1e-9);
}

}  // namespace

std::optional<FreePoint> nearest_free_point(const ObstacleSet& obstacles, const FreePointQuery& q,
                                            FreePointWorkspace& ws) {
  // The grid's two passes and the depth cores' set-up touch every obstacle a few times.
  if (q.meter != nullptr && q.meter->expired()) return std::nullopt;
  if (stop(q, 4 * obstacles.size())) return std::nullopt;
  ws.core.clear();
  ws.core_begin.assign(obstacles.size(), -1);
  ws.core_size.resize(obstacles.size());
  build_grid(obstacles, q, ws);
  std::size_t target_hint = obstacles.size();
  // A free answer counts only if no depth core was cut short by the deadline (core_of).
  const auto stopped = [&] { return q.meter != nullptr && q.meter->expired(); };
  if (q.limit > 0.0 && is_free_hinted(obstacles, q, q.target, target_hint, &ws)) {
    if (stopped()) return std::nullopt;
    return FreePoint{q.target, 0.0};
  }
  if (stopped()) return std::nullopt;
  // Candidates nearer than this lie deep inside the obstacle that holds the target.
  ws.blocked_within =
      target_hint < obstacles.size() ? blocked_radius(obstacles, target_hint, q) : 0.0;
  ws.candidates.clear();
  ws.edges.clear();
  const Box2 reach = reach_box(q);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (!obstacles.box(i).intersects(reach) || box_distance(q, obstacles.box(i)) >= q.limit) {
      continue;
    }
    const auto v = obstacles.vertices(i);
    if (stop(q, 4 * v.size())) return std::nullopt;  // a projection and two candidates per edge
    for (std::size_t j = 0; j < v.size(); ++j) {
      add_edge(q, reach, v[j], v[j + 1 == v.size() ? 0 : j + 1], static_cast<std::uint32_t>(i), ws);
    }
  }
  const Box2& r = q.region;
  const Vec2 corners[4] = {r.min, {r.max.x, r.min.y}, r.max, {r.min.x, r.max.y}};
  for (int j = 0; j < 4; ++j) {
    add_edge(q, reach, corners[j], corners[(j + 1) % 4], kRegionEdge, ws);
  }
  if (!add_crossings(q, ws)) return std::nullopt;

  // Nearest first; a heap orders only the candidates actually tested (the first free one is
  // usually among the nearest few), where a full sort would order them all.
  const auto farther = [](const auto& a, const auto& b) { return a.distance > b.distance; };
  auto begin = ws.candidates.begin();
  auto end = ws.candidates.end();
  if (stop(q, 2 * ws.candidates.size())) return std::nullopt;
  std::make_heap(begin, end, farther);
  std::size_t hint = obstacles.size();
  while (begin != end) {
    // A pop (some log2(n) moves) and a depth test against the few obstacles of its cell.
    if (stop(q, 16)) return std::nullopt;
    std::pop_heap(begin, end, farther);
    --end;
    if (!is_free_hinted(obstacles, q, end->p, hint, &ws)) continue;
    if (stopped()) return std::nullopt;
    // Clamping moves the point by at most inside_tol (it passed the region test with it).
    const Vec2 p = clamp_to(q.region, end->p);
    return FreePoint{p, target_distance(q, p)};
  }
  return std::nullopt;
}

}  // namespace landsite
