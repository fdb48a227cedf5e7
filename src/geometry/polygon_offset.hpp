#pragma once
// Offsetting convex polygons inward (erosion, for the exact solver's lower bound) and outward
// (growth by a safety margin, for every method). Both are conservative in the direction that
// keeps the certificate true: the eroded polygon lies inside the exact erosion, the grown
// polygon contains the exact Minkowski sum with the disc.

#include <cstddef>
#include <span>
#include <vector>

#include "geometry/work_budget.hpp"
#include "landsite/geometry.hpp"

namespace landsite {

/// Largest angle (radians) of the disc's boundary that one edge of a grown polygon covers:
/// 15 degrees, so the grown polygon lies within margin / cos(7.5 deg) < 1.0087 margin of the
/// hazard (the outward error of the polygonal disc is below 0.87 % of the margin).
inline constexpr double kMarginArcStep = 2.0 * kPi / 24.0;

/// Inward offset (erosion) of the CCW convex polygon `verts` with outward unit `normals` by
/// d >= 0: { x : normals[i] . (x - verts[i]) <= -d for every edge i }, the set of points whose
/// disc of radius d lies in the polygon. Computed by clipping the polygon with each shifted
/// edge line (O(n^2), n is a few tens in most maps). Vertices closer than `merge_tol` to their
/// predecessor are dropped, which only shrinks the result (the hull of fewer points).
/// `out` and `scratch` must each hold 2 * verts.size() points. Returns the number of CCW
/// vertices written to `out`, or 0 when the erosion is empty or has (near) zero area. With a
/// `budget`, the clipping (quadratic: 35-60 ms for a polygon of 10,000 vertices whose short
/// edges vanish) charges each pass's vertices and stops once a charge says so, returning 0
/// (which then proves nothing: the caller's budget tells).
std::size_t erode_convex(std::span<const Vec2> verts, std::span<const Vec2> normals, double d,
                         double merge_tol, std::span<Vec2> out, std::span<Vec2> scratch,
                         WorkBudget* budget = nullptr) noexcept;

/// Inward offset of the CCW convex polygon `verts` (outward unit `normals`) by a shift per edge:
/// { x : normals[i] . (x - verts[i]) <= -shifts[i] for every edge i }, shifts >= 0. With the
/// shifts h_K(normals[i]) of a convex set K containing the origin this is the exact Minkowski
/// difference { x : x + K inside the polygon }. Same buffers, tolerance and result as
/// erode_convex.
std::size_t erode_convex_by(std::span<const Vec2> verts, std::span<const Vec2> normals,
                            std::span<const double> shifts, double merge_tol, std::span<Vec2> out,
                            std::span<Vec2> scratch) noexcept;

/// Convex hull of `pts` (reordered in place), CCW with collinear points dropped, written to
/// `out`, which must hold pts.size() + 1 points; returns its size (< 3: degenerate).
/// Allocation-free.
std::size_t convex_hull_into(std::span<Vec2> pts, std::span<Vec2> out) noexcept;

/// The regular polygon about the origin whose edges, each covering kMarginArcStep of the arc,
/// are tangent to the circle of radius margin + pad: it contains disc(margin + pad) and lies
/// within (margin + pad) / cos(kMarginArcStep / 2) of the origin. Vertices only, CCW.
std::vector<Vec2> margin_polygon(double margin, double pad);

/// The outward pad of grow_hazards (core/grown_scenario.hpp): 1e-11 of the largest coordinate of
/// the polygons (or of the margin), above the rounding of the grown polygons' vertex sums.
double margin_pad(std::span<const ConvexPolygon> polygons, double margin);

/// A convex polygon that holds polygon (+) growth (growth: a convex CCW vertex list about the
/// origin): sum_with_points, which holds the exact sum.
ConvexPolygon grow_polygon_by(const ConvexPolygon& polygon, std::span<const Vec2> growth);

/// A convex polygon that contains polygon (+) disc(margin) and lies within
/// (margin + 2 pad) / cos(kMarginArcStep / 2) of the polygon, pad = 1e-11 of its largest
/// coordinate: polygon (+) margin_polygon(margin, pad). margin <= 0 returns the polygon
/// unchanged.
ConvexPolygon grow_polygon(const ConvexPolygon& polygon, double margin);

}  // namespace landsite
