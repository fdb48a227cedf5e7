#pragma once
/// \file geometry.hpp
/// Planar geometry: vectors, rigid motions, convex polygons and the kernels every solver and
/// the independent safety check share (support function, separating axes, signed distance,
/// Minkowski sums, segment helpers).
///
/// Conventions: polygons are counter-clockwise (CCW); the outward unit normal i belongs to the
/// edge from vertex i to vertex i+1. "Touching is allowed": kernels that decide overlap take a
/// tolerance `tol` (a length), and count an overlap only when the penetration depth exceeds it.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "landsite/expected.hpp"

namespace landsite {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kPi = 3.14159265358979323846;

/// A point or vector of the plane.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2 operator+(Vec2 o) const noexcept { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const noexcept { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const noexcept { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const noexcept { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const noexcept { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) noexcept { return x += o.x, y += o.y, *this; }
  constexpr Vec2& operator-=(Vec2 o) noexcept { return x -= o.x, y -= o.y, *this; }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr Vec2 operator*(double s, Vec2 v) noexcept { return v * s; }
constexpr double dot(Vec2 a, Vec2 b) noexcept { return a.x * b.x + a.y * b.y; }
/// z-component of the 3D cross product; > 0 when b is counter-clockwise of a.
constexpr double cross(Vec2 a, Vec2 b) noexcept { return a.x * b.y - a.y * b.x; }
/// a rotated by +90 degrees.
constexpr Vec2 perp(Vec2 a) noexcept { return {-a.y, a.x}; }
inline double norm(Vec2 a) noexcept { return std::hypot(a.x, a.y); }
constexpr double norm2(Vec2 a) noexcept { return dot(a, a); }
/// a rotated counter-clockwise by an angle whose cosine and sine are given.
constexpr Vec2 rotate(Vec2 a, double c, double s) noexcept {
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
inline Vec2 rotate(Vec2 a, double theta_rad) noexcept {
  return rotate(a, std::cos(theta_rad), std::sin(theta_rad));
}

/// Axis-aligned box; empty when min > max in either axis.
struct Box2 {
  Vec2 min{kInf, kInf};
  Vec2 max{-kInf, -kInf};

  // Defined here, not out of line: the solvers call these per vertex and per obstacle in their
  // hot loops, where a call costs more than the comparison.
  /// Grows the box to hold p.
  void expand(Vec2 p) noexcept {
    min = {p.x < min.x ? p.x : min.x, p.y < min.y ? p.y : min.y};
    max = {p.x > max.x ? p.x : max.x, p.y > max.y ? p.y : max.y};
  }
  /// p within tol of the box (closed).
  [[nodiscard]] bool contains(Vec2 p, double tol = 0.0) const noexcept {
    return p.x >= min.x - tol && p.x <= max.x + tol && p.y >= min.y - tol && p.y <= max.y + tol;
  }
  /// The closed boxes share a point.
  [[nodiscard]] bool intersects(const Box2& o) const noexcept {
    return min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y && o.min.y <= max.y;
  }
  [[nodiscard]] Vec2 size() const noexcept { return max - min; }
  [[nodiscard]] Box2 inflated(double r) const noexcept {
    return {{min.x - r, min.y - r}, {max.x + r, max.y + r}};
  }
};

/// Rigid motion of the plane: p_surface = R(theta) * p_lander + t (FORMATS.md, "Conventions").
struct Pose2 {
  Vec2 t;
  double theta = 0.0;  ///< radians, counter-clockwise

  [[nodiscard]] Vec2 apply(Vec2 p) const noexcept { return rotate(p, theta) + t; }
  [[nodiscard]] Pose2 inverse() const noexcept { return {-rotate(t, -theta), -theta}; }
  /// (this * other)(p) = this(other(p)).
  [[nodiscard]] Pose2 compose(const Pose2& other) const noexcept {
    return {apply(other.t), theta + other.theta};
  }
};

/// Counter-clockwise convex polygon with outward unit edge normals.
/// Invariants: at least 3 vertices, all finite, strictly convex (no repeated or collinear
/// vertices), positive area.
class ConvexPolygon {
 public:
  /// Validates and normalises a vertex list: accepts either orientation (stores CCW), drops a
  /// repeated closing vertex and consecutive duplicates, and drops vertices that lie on the
  /// straight line through their neighbours. Fails (ErrorCode::kInvalid, empty item) on fewer
  /// than 3 distinct vertices, a non-finite coordinate, zero area, a repeated vertex,
  /// a self-intersection or a reflex vertex; `detail` says which.
  static Expected<ConvexPolygon> from_points(std::span<const Vec2> pts);

  /// For vertex lists already known to be CCW and strictly convex (kernel output); checked only
  /// by assertions.
  static ConvexPolygon from_ccw_unchecked(std::span<const Vec2> ccw);

  [[nodiscard]] std::span<const Vec2> vertices() const noexcept { return vertices_; }
  /// normal i belongs to edge i -> i+1.
  [[nodiscard]] std::span<const Vec2> normals() const noexcept { return normals_; }
  [[nodiscard]] std::size_t size() const noexcept { return vertices_.size(); }
  [[nodiscard]] const Box2& bbox() const noexcept { return bbox_; }
  [[nodiscard]] double area() const noexcept;
  /// The vertex average (paper Alg. 1 lines 2-5), not the area centroid.
  [[nodiscard]] Vec2 vertex_centroid() const noexcept;
  /// Largest distance from `center` to a vertex.
  [[nodiscard]] double radius_about(Vec2 center) const noexcept;
  /// max over vertices of dot(dir, v).
  [[nodiscard]] double support(Vec2 dir) const noexcept;
  /// The polygon moved by `pose`.
  [[nodiscard]] ConvexPolygon transformed(const Pose2& pose) const;
  /// The same into `out`, reusing its storage (no allocation once `out` has held as many
  /// vertices).
  void transform_into(const Pose2& pose, ConvexPolygon& out) const;

 private:
  void finish();
  std::vector<Vec2> vertices_;
  std::vector<Vec2> normals_;
  Box2 bbox_;
};

// ---- kernels on vertex spans (CCW convex); noexcept, allocation-free --------------------

/// max over `verts` of dot(dir, v).
double support(std::span<const Vec2> verts, Vec2 dir) noexcept;

/// Separating-axis test using both polygons' edge normals: true when the polygons overlap by
/// more than `tol` along every axis (touching, and overlaps not deeper than tol, are not
/// overlaps).
bool overlaps(const ConvexPolygon& a, const ConvexPolygon& b, double tol = 0.0) noexcept;

/// Signed distance: the gap when apart (exact Euclidean distance), minus the penetration depth
/// (the shortest translation that separates them) when overlapping, 0 when touching.
double signed_distance(const ConvexPolygon& a, const ConvexPolygon& b) noexcept;

/// Largest separation of a and b along the normals of a: min over b - max over a, per axis.
/// Positive means a's normals separate them; used by signed_distance and the solvers.
double max_separation_along(std::span<const Vec2> a_verts, std::span<const Vec2> a_normals,
                            std::span<const Vec2> b_verts) noexcept;

/// Minkowski sum of two CCW convex vertex lists in O(n+m) by merging edges by angle.
/// Writes at most a.size() + b.size() CCW vertices into out (which must be that large) with
/// collinear vertices removed, and returns how many.
std::size_t minkowski_sum(std::span<const Vec2> a, std::span<const Vec2> b,
                          std::span<Vec2> out) noexcept;
/// The same sum with the outward unit normals of its edges, taken from those of a and b
/// (a_normals[i] for edge i -> i+1 of a, likewise b) instead of a square root per edge: every
/// edge of the sum is an edge of a or of b (or both, when parallel), moved.
std::size_t minkowski_sum(std::span<const Vec2> a, std::span<const Vec2> a_normals,
                          std::span<const Vec2> b, std::span<const Vec2> b_normals,
                          std::span<Vec2> out, std::span<Vec2> out_normals) noexcept;

/// Outward unit normals of a CCW vertex list: out[i] belongs to edge i -> i+1.
void edge_normals(std::span<const Vec2> verts, std::span<Vec2> out) noexcept;

/// Point in closed convex polygon: inside or within `tol` of the boundary.
bool contains(const ConvexPolygon& poly, Vec2 p, double tol = 0.0) noexcept;

/// Largest signed distance from p to the edge lines of a CCW convex polygon (normals given):
/// negative inside (minus the distance to the boundary), >= 0 outside or on the boundary.
double max_edge_distance(std::span<const Vec2> verts, std::span<const Vec2> normals,
                         Vec2 p) noexcept;

/// Closest point to p on segment [a, b].
Vec2 closest_point_on_segment(Vec2 a, Vec2 b, Vec2 p) noexcept;

/// Euclidean distance from p to segment [a, b].
double distance_to_segment(Vec2 a, Vec2 b, Vec2 p) noexcept;

/// The crossing point of segments [a, b] and [c, d], when they cross at a single point
/// (parallel and collinear segments give nullopt).
std::optional<Vec2> segment_intersection(Vec2 a, Vec2 b, Vec2 c, Vec2 d) noexcept;

/// Twice the signed area; > 0 for CCW.
double signed_area2(std::span<const Vec2> verts) noexcept;

/// Convex hull (CCW, collinear points dropped) of any point set; for tests and tools.
std::vector<Vec2> convex_hull(std::vector<Vec2> pts);

/// The distance within which ConvexPolygon::from_points takes a vertex to lie on the edge of its
/// neighbours and drops it, for the point set `pts`: max(1e-12 extent, 1e-14 magnitude) (docs/
/// FORMATS.md "Polygons"). A polygon built from points is the given one to within it.
double straightness_tolerance(std::span<const Vec2> pts) noexcept;

/// The convex hull of `pts` as a polygon that holds every one of them (each within the
/// polygon's edges, as max_edge_distance judges it). ConvexPolygon's clean-up may move a nearly
/// straight run of the hull inward by up to straightness_tolerance; the hull is then mitered out
/// by twice that. nullopt when the hull has no area.
std::optional<ConvexPolygon> hull_containing(std::vector<Vec2> pts);

/// polygon (+) conv(points), as hull_containing of the vertex sums: it holds the exact sum of
/// the two (up to the rounding of each vertex sum), for any convex point set, a segment or a
/// single point too, which minkowski_sum's edge merge does not take. nullopt when the sum has
/// no area.
std::optional<ConvexPolygon> sum_with_points(const ConvexPolygon& polygon,
                                             std::span<const Vec2> points);

/// True when every vertex of `inner` lies at least `depth` inside `outer`; then `outer`
/// contains inner (+) disc(depth) (a convex polygon that contains the discs about the vertices
/// of a convex set contains those about all its points).
bool holds_with_room(const ConvexPolygon& outer, const ConvexPolygon& inner, double depth) noexcept;

/// Every edge of the polygon moved out by d >= 0, the corners mitered: the intersection of the
/// moved half-planes, which contains polygon (+) disc(d). Vertex i is at d / cos(phi_i / 2)
/// from vertex i of the polygon (phi_i: its exterior angle). nullopt if the result fails
/// ConvexPolygon's checks (not expected for a valid polygon).
std::optional<ConvexPolygon> mitered_offset(const ConvexPolygon& polygon, double d);

/// A regular polygon with `sides` sides (at least 3) circumscribing the circle of radius
/// `radius` about `center` (its edges are tangent to the circle, pushed out by rounding's
/// worth): every point outside its interior is at least `radius` from the centre.
ConvexPolygon circumscribed_polygon(Vec2 center, double radius, int sides);

}  // namespace landsite
