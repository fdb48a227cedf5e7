#pragma once
// Method "circle": the non-conforming baseline of the paper (Sec. IV-A, Figs. 7 and 8). The
// lander is replaced by its enclosing circle about F, radius r = the largest distance from F
// to a lander vertex (Scenario::lander_radius), or SolveSettings::footprint_radius when > 0.
// Beyond the paper, which only draws that circle centred on the conforming solution: here the
// circle gets its own optimal placement, so that the two footprints can be compared by offset.
//
//   minimise |F - L|_W  over F in the region,  subject to  dist(F, H_k) >= r  for every hazard k.
//
// The answer is exact (free_centre.hpp: offset segments and arcs handled exactly, the arc
// minimisation bounded in rounded_geometry.hpp), so a found centre is `optimal` for the circle
// problem; having no heading, the pose is (F, theta = 0). With the enclosing radius every lander
// point lies inside the circle, so a circle-safe centre is safe for the real footprint at any
// heading; the pose still goes through verify like every other. `infeasible` means that no
// centre in the region is free for the circle (the conforming footprint may still land). The
// record adds `footprint_radius` (r) and `circle_clearance` (distance from F to the nearest
// hazard minus r, >= 0 up to the tolerance). No `bound` is reported: the circle's optimum is
// not a lower bound on the conforming footprint's.
//
// Keep-outs (SolveContext: F at least `radius` from `centre`) become more rounded obstacles:
// the regular polygon circumscribing the disc of radius max(radius - r, 0) about the centre,
// rounded by r, contains the keep-out disc, so a free centre keeps its distance. (When
// radius < r it keeps r, more than asked: the circle cannot tell the two apart.)

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "circle/free_centre.hpp"
#include "core/solver.hpp"

namespace landsite {

class CircleSolver final : public Solver {
 public:
  explicit CircleSolver(const SolverInputs& in);

  /// The W-nearest free centre for a circle of radius r > 0, searching outward in doubling radii
  /// until one is found or the whole region is covered (then nullopt proves that no centre in
  /// the region is free). Stops early, with nullopt and timed_out set, once `deadline` passes
  /// between two rounds. `keep_outs` are further obstacles for the centre (rounded by r too).
  std::optional<circle::FreeCentre> nearest_centre(Vec2 target, double r,
                                                   const Deadline& deadline = {},
                                                   std::span<const ConvexPolygon> keep_outs = {});

  /// Euclidean distance from p to the nearest hazard (signed: negative inside one; +inf without
  /// hazards), through the spatial index.
  double hazard_distance(Vec2 p);

  /// Statistics of the last nearest_centre call.
  struct Stats {
    int rounds = 0;              ///< local solves (search radii tried)
    std::size_t hazards = 0;     ///< hazards within reach in the last round
    std::size_t candidates = 0;  ///< candidate centres generated in the last round
    bool timed_out = false;
  };
  [[nodiscard]] const Stats& stats() const noexcept { return stats_; }

 private:
  /// The circle method's result for `target` (see the file comment).
  SolveResult solve_target(Vec2 target, const SolveSettings& settings,
                           const SolveContext& ctx) override;

  const Scenario& scenario_;
  const HazardIndex& index_;
  std::vector<std::uint32_t> near_;
  /// nearest_free_centre over the hazards of near_ and the keep-outs.
  std::optional<circle::FreeCentre> nearest_centre_outside(std::span<const ConvexPolygon> keep_outs,
                                                           const circle::CentreQuery& q);

  std::vector<ConvexPolygon> obstacles_;       // near hazards and keep-outs (alternatives)
  std::vector<std::uint32_t> obstacle_index_;  // 0, 1, ... over obstacles_
  circle::CentreWorkspace ws_;
  Stats stats_;
};

}  // namespace landsite
