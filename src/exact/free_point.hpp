#pragma once
// The nearest free point: given convex obstacles (open interiors forbidden) and a box, the point
// of the box outside every obstacle interior that is closest to a target in the weighted norm
// |d|_W = sqrt(qx dx^2 + qy dy^2). This is the kernel of the exact solver at one heading
// (docs/certificate.md, section 2).
//
// Why the candidates suffice (a target point L; a target segment S in the comment of
// FreePointQuery::sweep and docs/certificate.md section 3): let p* be the answer. If p* = L we test
// L first. Otherwise p* lies on the boundary of the free set, which is made of pieces of obstacle
// edges and box edges. On such a piece (a segment) the W-distance to L is convex, so its minimum is
// either the W-projection of L onto the piece's supporting segment or an end of the piece; an end
// is an obstacle vertex, a box corner, or a crossing of two edges. We generate all of those within
// the limit, sort them by distance and return the first that is free: no free point is closer,
// because the closest one is among the candidates.

#include <optional>
#include <vector>

#include "exact/obstacle_set.hpp"
#include "exact/work_meter.hpp"
#include "landsite/geometry.hpp"

namespace landsite {

struct FreePointQuery {
  Vec2 target;  ///< L
  /// The target is the segment [L - sweep, L + sweep] (docs/certificate.md section 3, "Kind 3"):
  /// distances are W-distances to that segment. Zero (the default): the point L.
  Vec2 sweep{0.0, 0.0};
  Vec2 weights{1.0, 1.0};  ///< qx, qy of the W-norm
  Box2 region;             ///< the point must lie in this box
  double limit = kInf;     ///< only points with W-distance < limit are of interest
  /// A point counts as inside an obstacle only when deeper than this (a length): touching is
  /// free.
  double inside_tol = 0.0;
  /// Counts the query's work and stops it at the meter's deadline (docs/certificate.md section
  /// 4, "Time limit"); none (the default): never stopped. A stopped query answers nullopt, which
  /// then proves nothing: the caller tells the two apart by meter->expired().
  WorkMeter* meter = nullptr;
};

struct FreePoint {
  Vec2 p;
  double distance = 0.0;  ///< W-distance to the target
};

/// Reusable buffers for nearest_free_point: sized on first use, then reused (no allocation in
/// a warm solve of the same size).
class FreePointWorkspace {
 public:
  struct Candidate {
    double distance;
    Vec2 p;
  };
  struct Edge {
    Vec2 a, b;
    Box2 box;
    std::uint32_t obstacle;
  };
  /// The edges of one obstacle (or of the region), contiguous in `edges`, and their box.
  struct Group {
    std::uint32_t begin, end;
    Box2 box;
  };
  std::vector<Candidate> candidates;
  // Candidates nearer than this to the target are not kept: they lie deeper than inside_tol in
  // the obstacle that holds the target (nearest_free_point).
  double blocked_within = 0.0;
  std::vector<Edge> edges;
  std::vector<Group> groups;
  std::vector<std::uint32_t> order;               // groups by the left side of their box
  std::vector<std::uint32_t> near_a, near_b;      // edges of two groups that meet the other's box
  std::vector<std::uint32_t> active_a, active_b;  // the sweep over x of large groups
  // Large obstacles eroded by inside_tol, built when a candidate first falls in their box, so
  // that the depth test costs a binary search instead of one test per edge.
  std::vector<std::int64_t> core_begin;  // per obstacle: -1 not built, else start in core
  std::vector<std::uint32_t> core_size;
  std::vector<Vec2> core;
  std::vector<Vec2> core_scratch;
  // A uniform grid over the obstacles' boxes, so that a candidate is tested only against the
  // obstacles whose box meets its cell (built when there are many obstacles).
  Box2 grid_box;
  int grid_n = 0;  // cells per side; 0: no grid, every obstacle is tested
  double grid_cell_x = 0.0, grid_cell_y = 0.0;
  std::vector<std::uint32_t> cell_begin;  // grid_n * grid_n + 1 offsets into cell_items
  std::vector<std::uint32_t> cell_items;
  std::vector<std::uint32_t> cell_fill;
};

/// Obstacles with more vertices are tested against their erosion by inside_tol with a binary
/// search (O(log n)); smaller ones edge by edge.
inline constexpr std::size_t kBinarySearchVertices = 32;

/// W-distance from p to the query's target (the point L, or the segment when q.sweep != 0).
double target_distance(const FreePointQuery& q, Vec2 p) noexcept;

/// True when p lies deeper than `depth` inside obstacle i (behind every edge by more).
bool deeper_than(const ObstacleSet& obstacles, std::size_t i, Vec2 p, double depth) noexcept;

/// True when p is in the region (within inside_tol) and no obstacle contains p deeper than
/// inside_tol.
bool is_free(const ObstacleSet& obstacles, const FreePointQuery& q, Vec2 p) noexcept;

/// The nearest free point with W-distance < q.limit, or nullopt when there is none (or when
/// q.meter's deadline stopped the query first). Obstacles entirely farther than the limit may be
/// present; they cost little.
std::optional<FreePoint> nearest_free_point(const ObstacleSet& obstacles, const FreePointQuery& q,
                                            FreePointWorkspace& ws);

}  // namespace landsite
