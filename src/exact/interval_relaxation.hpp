#pragma once
// The relaxed obstacles of the interval bound (docs/certificate.md section 3): for the interval
// |theta - theta_m| <= w and an exact obstacle C_hk(theta_m) of the cache, a convex set K_hk
// contained in C_hk(theta) for every theta of the interval, the lander turning about F + centre:
// the hull of C_hk(theta_m) eroded by the pieces' largest move (kind 1), the per-vertex erosions
// of the hazard (kind 2) and the points at the feet of the lander's edges (kind 2b); about a
// turning point other than F, the same sets of the turned obstacle (kind 3). begin() starts the
// set of one bound, relax() adds one obstacle's K_hk: the lazy bound asks only for those that
// can hold its answer (section 4, "Lazy relaxation").

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "exact/hazard_growth.hpp"
#include "exact/obstacle_cache.hpp"
#include "exact/obstacle_set.hpp"
#include "exact/work_meter.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

/// The turn of one interval bound, found once per bound: the half-width and its sines, the
/// turning point F + centre and the erosion every relaxed obstacle takes on top.
struct IntervalTurn {
  double w = 0.0;              ///< the half-width, at most pi
  double chord = 0.0;          ///< 2 sin(w / 2): the largest move of a point at radius 1
  double sin_w = 0.0;          ///< sin w
  double cos_w = 1.0;          ///< cos w
  double one_minus_cos = 0.0;  ///< 1 - cos w = 2 sin^2(w / 2)
  Vec2 centre;                 ///< the turning point, relative to F (0: F itself)
  double extra = 0.0;          ///< the erosion every relaxed obstacle takes on top (a length)
  /// 1e-3 of verify's tolerance: erosions merge vertices this close (which only shrinks them),
  /// and the kind-2 membership test admits this much.
  double merge_tol = 0.0;

  static IntervalTurn of(double half_width, Vec2 centre, double extra, double merge_tol) noexcept;
  [[nodiscard]] bool about_f() const noexcept { return centre.x == 0.0 && centre.y == 0.0; }
};

class IntervalRelaxation {
 public:
  /// Hazards (and landers) with more vertices skip the per-point membership tests of kinds 2
  /// and 2b, which are quadratic in them: a point the cheap test does not admit is left out.
  static constexpr std::size_t kMaxTestedVertices = 64;

  /// All four must outlive the relaxation.
  IntervalRelaxation(const Scenario& scenario, const ObstacleCache& cache, HazardGrowth& growth,
                     WorkMeter& meter);

  /// Address space for `vertices` relaxed vertices in `obstacles` obstacles.
  void reserve(std::size_t vertices, std::size_t obstacles) {
    relaxed_.reserve(vertices, obstacles);
  }
  /// Writes the pages that the relaxations of obstacles of up to `largest_obstacle` vertices
  /// need, `vertices` relaxed vertices in all (docs/certificate.md section 4, "Time limit").
  void prefault(std::size_t vertices, std::size_t largest_obstacle);
  /// The relaxed hazards changed (HazardGrowth::set): their vertex gaps are found anew.
  void reset_vertex_gaps();
  /// The largest vertex radius r_h of the pieces about F.
  [[nodiscard]] double largest_piece_radius() const noexcept;

  /// Starts the relaxed set of one bound: the interval of that half-width about the cache's
  /// heading, turning about F + centre, every obstacle eroded by `extra` more.
  void begin(double half_width, double extra, Vec2 centre);
  /// Appends the relaxation of obstacle i of the cache to relaxed() (nothing when it erodes
  /// away; once the meter stops, relaxed() is incomplete and proves nothing).
  void relax(std::size_t i);
  /// The relaxed obstacles since begin().
  [[nodiscard]] const ObstacleSet& relaxed() const noexcept { return relaxed_; }

 private:
  // An obstacle's vertices and outward unit normals.
  struct PolygonView {
    std::span<const Vec2> vertices;
    std::span<const Vec2> normals;
  };
  void find_foot_points();
  const double* vertex_gaps(std::size_t k);
  void relax_keep_out(std::size_t i);
  // K_hk from the exact C_hk(theta_m) (or base_k (+) A_h(theta_m) for grown hazards).
  void relax_pair(const PolygonView& exact, std::size_t h, std::size_t k, std::uint32_t tag);
  [[nodiscard]] bool kind2_alone(std::size_t h, std::size_t points, std::size_t steps) const;
  void commit_kind2(std::span<Vec2> points, std::uint32_t tag);
  void add_kind1_and_commit(const PolygonView& exact, std::size_t h, std::size_t count,
                            std::uint32_t tag);
  [[nodiscard]] double kind1_erosion(std::size_t h) const;
  void commit_hull(std::span<Vec2> points, std::uint32_t tag);
  void commit_relaxed(std::span<const Vec2> relaxed, std::uint32_t tag);

  const Scenario& scenario_;
  const ObstacleCache& cache_;
  HazardGrowth& growth_;
  WorkMeter& meter_;
  IntervalTurn turn_;                      // of the bound begun last
  std::vector<double> piece_radius_;       // per piece: r_h, its largest vertex radius about F
  std::vector<double> piece_lipschitz_;    // per piece: Lipschitz constant of its support function
  std::vector<std::optional<Vec2>> foot_;  // kind-2b point per lander edge (find_foot_points)
  std::vector<std::size_t> foot_begin_;    // piece h's first entry in foot_
  std::vector<double> foot_offset_;        // find_foot_points' scratch: one piece's edge offsets
  std::vector<double> vertex_gap_;         // per hazard vertex: room to its non-adjacent edges
  std::vector<std::size_t> gap_begin_;     // hazard k's first entry in vertex_gap_
  std::vector<unsigned char> gap_ready_;   // hazard k's entries found (vertex_gaps)
  std::vector<Vec2> points_;               // of the relaxed obstacle, before the hull
  std::vector<Vec2> clip_;                 // erosion scratch
  ObstacleSet relaxed_;
};

}  // namespace landsite
