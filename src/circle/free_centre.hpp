#pragma once
// The nearest free centre: the point of a box closest to a target in the W-norm whose disc of
// radius r overlaps no hazard's interior (touching is allowed). This is the kernel of the
// circular baseline (the non-conforming footprint of the paper's Figs. 7 and 8).
//
// The disc about p overlaps hazard H exactly when p lies in the interior of H (+) disc(r), a
// "rounded polygon": H's edges pushed out by r along their normals, joined at each vertex by an
// arc of radius r about that vertex spanning the exterior angle. The free set is the box minus
// the union of those interiors, a closed set.
//
// Why the candidates suffice: let p* be the answer. If p* = L we test L first. Otherwise p*
// lies on the free set's boundary, made of pieces of offset segments, arcs and box edges. On
// the piece through p*, p* is the W-nearest point of the free stretch that holds it, so it is
// either an interior local minimum of the W-distance along the piece (the W-projection onto a
// segment; for an arc the minima of rounded_geometry.hpp) or an end of the stretch: an end of
// the piece (a junction of segment and arc, a box corner) or a point where the piece crosses
// another hazard's rounded boundary or the box (segment-segment, segment-arc, arc-arc). We
// generate all of those within the limit, sort them by distance and return the first that is
// free: no free point is closer, because the closest one is among the candidates.

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "circle/rounded_geometry.hpp"
#include "landsite/geometry.hpp"

namespace landsite::circle {

/// One nearest-free-centre problem.
struct CentreQuery {
  Vec2 target;             ///< L, surface frame
  Vec2 weights{1.0, 1.0};  ///< qx, qy of the W-norm
  Box2 region;             ///< the centre must lie in this box
  double radius = 0.0;     ///< r, > 0
  double limit = kInf;     ///< only centres with W-distance < limit are of interest
  /// A centre counts as blocked only when its disc overlaps a hazard deeper than this (a
  /// length): touching is free.
  double inside_tol = 0.0;
  /// The query gives up (nullopt, CentreWorkspace::timed_out) once this passes; checked often
  /// enough inside the quadratic crossing loop and the candidate tests that a time limit is met
  /// within a fraction of a millisecond (docs: README "--time-limit").
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// A free centre and its W-distance to the target.
struct FreeCentre {
  Vec2 p;
  double distance = 0.0;
};

/// Reusable buffers: sized on first use, then reused (no allocation in a warm solve of the same
/// size).
class CentreWorkspace {
 public:
  /// A piece of a rounded boundary: an offset segment [a, b] or an arc (then a, b are its
  /// ends).
  struct Piece {
    Vec2 a;                   ///< first end (segment start, or the arc's point at n0)
    Vec2 b;                   ///< second end (segment end, or the arc's point at n1)
    Arc arc;                  ///< the arc, when is_arc
    Box2 box;                 ///< tight bounding box
    std::uint32_t owner = 0;  ///< hazard index, or kRegionOwner for the box's edges
    bool is_arc = false;
  };
  /// A point to test, with its W-distance.
  struct Candidate {
    double distance;  ///< W-distance to the target
    Vec2 p;           ///< the point
  };
  /// The owner of the region box's edges.
  static constexpr std::uint32_t kRegionOwner = 0xffffffffu;

  std::vector<std::uint32_t> live;  ///< hazards within reach of the limit
  std::vector<Piece> pieces;
  std::vector<Candidate> candidates;
  bool timed_out = false;  ///< the last query stopped at its deadline
};

/// r minus the signed distance from p to the hazard: > 0 when the disc about p overlaps it.
double disc_penetration(const ConvexPolygon& hazard, Vec2 p, double r) noexcept;

/// True when p is in the region (within inside_tol) and its disc overlaps none of the hazards
/// `hazards[i]`, i in `which`, deeper than inside_tol.
bool centre_is_free(std::span<const ConvexPolygon> hazards, std::span<const std::uint32_t> which,
                    const CentreQuery& q, Vec2 p) noexcept;

/// The nearest free centre with W-distance < q.limit, considering the hazards `hazards[i]`,
/// i in `near` (the caller guarantees that every hazard able to block a centre within the limit
/// is listed; others cost little), or nullopt when there is none or the deadline passed first
/// (then ws.timed_out).
std::optional<FreeCentre> nearest_free_centre(std::span<const ConvexPolygon> hazards,
                                              std::span<const std::uint32_t> near,
                                              const CentreQuery& q, CentreWorkspace& ws);

}  // namespace landsite::circle
