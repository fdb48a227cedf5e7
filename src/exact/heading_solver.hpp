#pragma once
// The exact solver at one heading (DESIGN.md "Exact solver"): lander piece h overlaps hazard k
// exactly when F lies in the interior of the configuration-space obstacle
// C_hk(theta) = hazard_k (+) (-R(theta) lander_h), a convex polygon; the nearest safe F is the
// nearest free point of the region outside every C_hk.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/hazard_index.hpp"
#include "exact/free_point.hpp"
#include "exact/obstacle_set.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

class HeadingSolver {
 public:
  /// Both must outlive the solver. Sizes the workspaces for the scenario.
  HeadingSolver(const Scenario& scenario, const HazardIndex& index);

  /// The safe F closest to `target` (weighted norm) at heading theta_rad with W-distance
  /// < limit, or nullopt when there is none. With limit = kInf it searches outward in doubling
  /// radii until it finds one or has covered the whole region (then nullopt proves that no
  /// safe F exists at this heading).
  std::optional<FreePoint> solve(double theta_rad, Vec2 target, double limit = kInf,
                                 bool use_index = true);

  /// The obstacles of the last local solve (for pictures and tests).
  [[nodiscard]] const ObstacleSet& obstacles() const noexcept { return obstacles_; }

  /// Builds C_hk(theta) for the hazards whose boxes meet `query_box` into `out`; the tag of
  /// C_hk is h * hazard_count + k. Obstacles whose box is at W-distance >= limit from target
  /// are skipped.
  void build_obstacles(double theta_rad, const Box2& query_box, Vec2 target, double limit,
                       bool use_index, ObstacleSet& out);

  /// The box around target that holds every hazard able to block a point within W-distance
  /// `limit`: target +/- (limit / sqrt(q) + lander radius).
  [[nodiscard]] Box2 reach_box(Vec2 target, double limit) const noexcept;

 private:
  std::optional<FreePoint> solve_within(double theta_rad, Vec2 target, double limit,
                                        bool use_index);

  const Scenario& scenario_;
  const HazardIndex& index_;
  double lander_radius_;
  std::vector<std::vector<Vec2>> rotated_;  // -R(theta) lander_h, per piece
  std::vector<Box2> piece_box_;             // bounding box of rotated_[h]
  std::vector<std::uint32_t> near_;
  ObstacleSet obstacles_;
  FreePointWorkspace free_ws_;
};

}  // namespace landsite
