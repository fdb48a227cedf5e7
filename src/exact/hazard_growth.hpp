#pragma once
// Hazards grown by one convex polygon E about the origin, the same for every hazard (a safety
// margin's polygon, or a dispersion ellipse's: docs/certificate.md section 8.1): hazard k is
// base[k] (+) E. The interval bound then relaxes base[k] (+) A(theta), whose few vertices keep
// its per-vertex points complete, and adds E to the result (commit); the exact obstacles stay
// those of the scenario's hazards.

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "exact/obstacle_cache.hpp"
#include "exact/obstacle_set.hpp"
#include "exact/work_meter.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

class HazardGrowth {
 public:
  /// All three must outlive the growth; the base obstacles are built from the cache's pieces.
  HazardGrowth(const Scenario& scenario, const ObstacleCache& cache, WorkMeter& meter);

  /// Declares hazard k to be base[k] (+) growth (a convex CCW polygon about the origin);
  /// `largest_piece_radius` (the largest r_h) decides where the coarse growth is used.
  void set(std::vector<ConvexPolygon> base, std::vector<Vec2> growth, double largest_piece_radius);
  /// True once set() declared a growth.
  [[nodiscard]] bool active() const noexcept { return !growth_.empty(); }
  /// The hazards that the interval bound relaxes: the base hazards when active, else the
  /// scenario's.
  [[nodiscard]] std::span<const ConvexPolygon> relaxed_hazards() const noexcept;

  /// A new prepared heading: the base obstacles of the last one are forgotten.
  void forget_base_obstacles() noexcept;
  /// The index in base_obstacles() of base[k] (+) A_h(theta_m) for exact obstacle i of the
  /// cache (tagged with h and k), built the first time a bound of this heading asks for it.
  std::size_t base_obstacle(std::size_t i, std::size_t h, std::size_t k);
  [[nodiscard]] const ObstacleSet& base_obstacles() const noexcept { return base_obstacles_; }

  /// Chooses the growth that the next bound adds: the coarse one on a wide interval.
  void choose_for(double half_width) noexcept {
    coarse_now_ = 2.0 * std::abs(half_width) >= coarse_min_width_;
  }
  /// Room for the hull of `points` points, before it is committed.
  std::span<Vec2> hull_room(std::size_t points);
  /// Appends relaxed (+) the chosen growth to `to`, tagged `tag`; `relaxed` is a relaxation of
  /// a base obstacle (convex, CCW).
  void commit(std::span<const Vec2> relaxed, std::uint32_t tag, ObstacleSet& to);

 private:
  void set_coarse_growth(double largest_piece_radius);

  const Scenario& scenario_;
  const ObstacleCache& cache_;
  WorkMeter& meter_;
  std::vector<ConvexPolygon> base_hazards_;  // hazard k is base (+) growth
  std::vector<Vec2> growth_;
  std::vector<Vec2> growth_normals_;
  // Every other vertex of growth_, inside it, for the bounds of wide intervals
  // (set_coarse_growth): used when the interval is at least coarse_min_width_ wide.
  std::vector<Vec2> coarse_growth_;
  std::vector<Vec2> coarse_growth_normals_;
  double coarse_min_width_ = kInf;
  bool coarse_now_ = false;     // choose_for: the next bound adds coarse_growth_
  ObstacleSet base_obstacles_;  // base hazard (+) A(theta_m), built as obstacles are relaxed
  static constexpr std::uint32_t kNoBase = 0xFFFFFFFFu;
  std::vector<std::uint32_t> base_slot_;  // per exact obstacle: its base, or kNoBase
  std::vector<Vec2> relaxed_;             // hull of a relaxed base obstacle (hull_room)
  std::vector<Vec2> relaxed_normals_;     // commit's scratch
};

}  // namespace landsite
