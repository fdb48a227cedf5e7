// Exact convex decomposition of a validated shape (shape.hpp, docs/shapes.md): a triangulation
// that uses only the shape's vertices (GEOS's constrained Delaunay triangulation, which
// triangulates polygons with holes), then Hertel-Mehlhorn merging: a diagonal is removed when
// the two pieces it separates form a convex polygon, which only the angles at its two ends can
// prevent. Each diagonal left is needed by one of its reflex ends, and a reflex vertex needs at
// most two, so at most 2r diagonals and 2r - h + 1 pieces remain (r reflex vertices, h holes).

#include <geos_c.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <numeric>
#include <string>
#include <unordered_map>

#include "landsite/shape.hpp"

namespace landsite {
namespace {

Unexpected failed(std::string detail) {
  return make_error(ErrorCode::kInvalid, "", std::move(detail));
}

// The vertices of the shape, numbered, and the coordinates handed to GEOS for them: the
// shape's own, or sheared to (x + shear y, y). GEOS hands back the very same coordinates, which
// the map turns back into numbers (the validated shape has no repeated vertex).
struct VertexTable {
  double shear = 0.0;
  std::vector<Vec2> points;
  std::unordered_map<std::string, std::size_t> number;
  bool collided = false;  // two vertices given the same coordinates (a shear can round so)

  static std::string key(double x, double y) {
    std::string k(2 * sizeof(double), '\0');
    std::memcpy(k.data(), &x, sizeof(double));
    std::memcpy(k.data() + sizeof(double), &y, sizeof(double));
    return k;
  }
  [[nodiscard]] Vec2 given(Vec2 p) const { return {p.x + shear * p.y, p.y}; }
  void add(Vec2 p) {
    const Vec2 g = given(p);
    collided = !number.emplace(key(g.x, g.y), points.size()).second || collided;
    points.push_back(p);
  }
  [[nodiscard]] std::optional<std::size_t> find(double x, double y) const {
    const auto it = number.find(key(x, y));
    if (it == number.end()) return std::nullopt;
    return it->second;
  }
};

struct GeosContext {
  GEOSContextHandle_t handle = GEOS_init_r();
  GeosContext() = default;
  GeosContext(const GeosContext&) = delete;
  GeosContext& operator=(const GeosContext&) = delete;
  ~GeosContext() { GEOS_finish_r(handle); }
};

struct GeosGeometryDeleter {
  GEOSContextHandle_t handle;
  void operator()(GEOSGeometry* g) const { GEOSGeom_destroy_r(handle, g); }
};
using GeosGeometry = std::unique_ptr<GEOSGeometry, GeosGeometryDeleter>;

GEOSGeometry* make_ring(GEOSContextHandle_t h, const std::vector<Vec2>& ring,
                        const VertexTable& table) {
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h, static_cast<unsigned>(ring.size() + 1), 2);
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Vec2 p = table.given(ring[i % ring.size()]);
    GEOSCoordSeq_setXY_r(h, seq, static_cast<unsigned>(i), p.x, p.y);
  }
  return GEOSGeom_createLinearRing_r(h, seq);
}

using Triangle = std::array<std::size_t, 3>;

// The triangles of a constrained triangulation of the shape, CCW, as vertex numbers.
Expected<std::vector<Triangle>> triangulate(const CleanShape& shape, const VertexTable& table) {
  const GeosContext ctx;
  GEOSContextHandle_t h = ctx.handle;
  std::vector<GEOSGeometry*> holes;
  for (const std::vector<Vec2>& hole : shape.holes) holes.push_back(make_ring(h, hole, table));
  const GeosGeometry polygon(
      GEOSGeom_createPolygon_r(h, make_ring(h, shape.outer, table), holes.data(),
                               static_cast<unsigned>(holes.size())),
      GeosGeometryDeleter{h});
  if (!polygon) return failed("could not be triangulated (GEOS refused the polygon)");
  const GeosGeometry triangles(GEOSConstrainedDelaunayTriangulation_r(h, polygon.get()),
                               GeosGeometryDeleter{h});
  if (!triangles) return failed("could not be triangulated (GEOS failed)");
  const int count = GEOSGetNumGeometries_r(h, triangles.get());
  std::vector<Triangle> out;
  out.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int k = 0; k < count; ++k) {
    const GEOSGeometry* tri = GEOSGetGeometryN_r(h, triangles.get(), k);
    const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(h, GEOSGetExteriorRing_r(h, tri));
    Triangle t{};
    for (unsigned i = 0; i < 3; ++i) {
      double x = 0.0;
      double y = 0.0;
      GEOSCoordSeq_getXY_r(h, seq, i, &x, &y);
      const std::optional<std::size_t> n = table.find(x, y);
      if (!n) return failed("could not be triangulated (a triangle has a new vertex)");
      t[i] = *n;
    }
    const Vec2 a = table.points[t[0]];
    const Vec2 b = table.points[t[1]];
    const Vec2 c = table.points[t[2]];
    const double area2 = cross(b - a, c - a);
    if (area2 == 0.0) continue;  // no area to cover; its neighbours share the edge it spans
    if (area2 < 0.0) std::swap(t[1], t[2]);
    out.push_back(t);
  }
  return out;
}

// Half-edges of the triangles; removing a diagonal splices two face cycles into one in O(1).
struct HalfEdges {
  std::vector<std::size_t> from, next, prev, twin, face;
  std::vector<bool> alive;
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

std::vector<ConvexPolygon> merge_triangles(const std::vector<Triangle>& tris,
                                           const std::vector<Vec2>& pts, double turn_eps) {
  HalfEdges he;
  const std::size_t m = 3 * tris.size();
  he.from.resize(m);
  he.next.resize(m);
  he.prev.resize(m);
  he.twin.assign(m, HalfEdges::kNone);
  he.face.resize(m);
  he.alive.assign(m, true);
  std::unordered_map<std::uint64_t, std::size_t> by_ends;
  by_ends.reserve(m);
  const auto ends = [](std::size_t a, std::size_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
  };
  for (std::size_t t = 0; t < tris.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t e = 3 * t + k;
      he.from[e] = tris[t][k];
      he.next[e] = 3 * t + (k + 1) % 3;
      he.prev[e] = 3 * t + (k + 2) % 3;
      he.face[e] = t;
      by_ends.emplace(ends(tris[t][k], tris[t][(k + 1) % 3]), e);
    }
  }
  for (std::size_t e = 0; e < m; ++e) {
    const auto it = by_ends.find(ends(he.from[he.next[e]], he.from[e]));
    if (it != by_ends.end()) he.twin[e] = it->second;
  }
  std::vector<std::size_t> parent(tris.size());
  std::iota(parent.begin(), parent.end(), 0);
  // Convex at a merged corner: the turn from the edge into it to the edge out of it is to the
  // left by more than the tolerance (what ConvexPolygon keeps as a corner), or exactly straight
  // (the corner is dropped below, losing nothing).
  const auto convex_turn = [&pts, turn_eps](std::size_t a, std::size_t u, std::size_t b) {
    const double turn = cross(pts[u] - pts[a], pts[b] - pts[u]);
    return turn > turn_eps || (turn == 0.0 && dot(pts[u] - pts[a], pts[b] - pts[u]) > 0.0);
  };
  for (std::size_t e = 0; e < m; ++e) {
    const std::size_t t = he.twin[e];
    if (t == HalfEdges::kNone || t < e || !he.alive[e]) continue;
    const std::size_t fp = find_root(parent, he.face[e]);
    const std::size_t fq = find_root(parent, he.face[t]);
    if (fp == fq) continue;
    const std::size_t u = he.from[e];
    const std::size_t v = he.from[t];
    if (!convex_turn(he.from[he.prev[e]], u, he.from[he.next[he.next[t]]])) continue;
    if (!convex_turn(he.from[he.prev[t]], v, he.from[he.next[he.next[e]]])) continue;
    he.next[he.prev[e]] = he.next[t];
    he.prev[he.next[t]] = he.prev[e];
    he.next[he.prev[t]] = he.next[e];
    he.prev[he.next[e]] = he.prev[t];
    he.alive[e] = he.alive[t] = false;
    parent[fq] = fp;
  }
  std::vector<ConvexPolygon> pieces;
  std::vector<bool> seen(m, false);
  std::vector<Vec2> ring;
  for (std::size_t e = 0; e < m; ++e) {
    if (!he.alive[e] || seen[e]) continue;
    ring.clear();
    for (std::size_t k = e; !seen[k]; k = he.next[k]) {
      seen[k] = true;
      ring.push_back(pts[he.from[k]]);
    }
    // Drop the exactly straight corners left by merging (no area changes).
    std::vector<Vec2> corners;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[(i + ring.size() - 1) % ring.size()];
      const Vec2 b = ring[(i + 1) % ring.size()];
      if (cross(ring[i] - a, b - ring[i]) != 0.0) corners.push_back(ring[i]);
    }
    pieces.push_back(ConvexPolygon::from_ccw_unchecked(corners));
  }
  return pieces;
}

double area2_of(const CleanShape& shape) {
  double a = signed_area2(shape.outer);
  for (const std::vector<Vec2>& hole : shape.holes) a += signed_area2(hole);  // CW: negative
  return a;
}

bool strictly_convex(const std::vector<Vec2>& ring, double turn_eps) {
  const std::size_t n = ring.size();
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[(i + n - 1) % n];
    const Vec2 b = ring[(i + 1) % n];
    const double turn = cross(ring[i] - a, b - ring[i]);
    if (!(turn > turn_eps)) return false;
    total += std::atan2(turn, dot(ring[i] - a, b - ring[i]));
  }
  return total < 3.0 * kPi;  // winds once (a simple ring always does; kept as a guard)
}

}  // namespace

Expected<std::vector<ConvexPolygon>> convex_pieces(const CleanShape& shape) {
  Box2 box;
  double magnitude = 0.0;
  for (Vec2 p : shape.outer) {
    box.expand(p);
    magnitude = std::max({magnitude, std::abs(p.x), std::abs(p.y)});
  }
  const double scale = std::max(box.size().x, box.size().y);
  const double turn_eps = scale * std::max(1e-12 * scale, 1e-14 * magnitude);
  if (shape.holes.empty() && strictly_convex(shape.outer, turn_eps)) {
    return std::vector<ConvexPolygon>{ConvexPolygon::from_ccw_unchecked(shape.outer)};
  }
  // GEOS 3.11's triangulator joins holes to the shell along lines from their extreme vertices
  // and can fail when several holes share that coordinate (cells of one raster grid do). Then
  // the shape is triangulated again sheared: a shear is affine with determinant 1, so it keeps
  // orientations and inclusions, and the triangles of the sheared shape, read back as vertex
  // numbers, triangulate the shape itself. Rounding of the sheared coordinates could only flip
  // nearly collinear triples: each triangle is oriented again from the shape's own
  // coordinates, and the area check below confirms the cover.
  // Why the last try failed (every shear may also collide).
  Error last{ErrorCode::kInvalid, "", "could not be triangulated"};
  for (const double shear : {0.0, 0.3819660112501051, -0.2360679774997897}) {
    VertexTable table;
    table.shear = shear;
    for (Vec2 p : shape.outer) table.add(p);
    for (const std::vector<Vec2>& hole : shape.holes) {
      for (Vec2 p : hole) table.add(p);
    }
    if (table.collided) continue;
    Expected<std::vector<Triangle>> tris = triangulate(shape, table);
    if (!tris) {
      last = tris.error();
      continue;
    }
    // The triangles must cover the shape: same area (they use only its vertices and, from a
    // correct triangulator, do not overlap; the tests check the union independently).
    double covered2 = 0.0;
    for (const Triangle& t : *tris) {
      covered2 +=
          cross(table.points[t[1]] - table.points[t[0]], table.points[t[2]] - table.points[t[0]]);
    }
    const double want2 = area2_of(shape);
    if (std::abs(covered2 - want2) > 1e-9 * std::abs(want2)) {
      last =
          Error{ErrorCode::kInvalid, "",
                "could not be decomposed: the triangulation covers " +
                    std::to_string(0.5 * covered2) + " of its area " + std::to_string(0.5 * want2)};
      continue;
    }
    return merge_triangles(*tris, table.points, turn_eps);
  }
  return Unexpected{std::move(last)};
}

Expected<std::vector<ConvexPolygon>> decompose(const Shape& shape) {
  Expected<CleanShape> clean = clean_shape(shape);
  if (!clean) return Unexpected{clean.error()};
  return convex_pieces(*clean);
}

}  // namespace landsite
