#pragma once
// Which vertices of a closed ring to keep when the ones that lie on the straight line of their
// neighbours are dropped (docs/FORMATS.md "Polygons", docs/shapes.md "Validation").

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "landsite/geometry.hpp"

namespace landsite::detail {

// Indices, in ring order, of the vertices of `ring` to keep. Every dropped vertex lies within
// `tolerance` of the segment joining the two kept vertices around it, the kept ring's edge that
// replaces it. Linear in the ring's size for all but pathological rings (runs of dropped
// vertices are cut at 64 and joined by further passes at half the tolerance each). Each drop is
// judged against the kept neighbours, never against the original ones: dropping all vertices whose
// own turn is small, at once, can remove a finely sampled corner whole (each of its vertices is
// nearly straight; together they turn by 90 degrees). The ring has no two consecutive vertices
// closer than `tolerance`; its lexicographically smallest vertex, a corner of its hull, is always
// kept.
std::vector<std::size_t> vertices_off_the_line(std::span<const Vec2> ring, double tolerance);

// The polygon of convex_hull's output: ConvexPolygon::from_points' straightness clean-up
// without its quadratic checks, which a hull (simple, CCW, collinear points dropped) cannot
// fail. nullopt when no area is left. For hull_containing, which builds thousands per map.
std::optional<ConvexPolygon> polygon_of_hull(std::span<const Vec2> hull);

}  // namespace landsite::detail
