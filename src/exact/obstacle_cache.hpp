#pragma once
// The exact configuration-space obstacles C_hk(theta) = hazard_k (+) (-R(theta) lander_h) at one
// heading (docs/certificate.md section 2, Fact 1), built lazily (section 4, "Lazy relaxation"):
// prepare() turns the lander's pieces to the heading and lists the (piece, hazard) pairs within
// reach with the box of their obstacle, the sum of the boxes of the hazard and the turned piece;
// a pair's obstacle is built only once a query asks about a point that its box holds.

#include <cstdint>
#include <span>
#include <vector>

#include "core/hazard_index.hpp"
#include "exact/obstacle_set.hpp"
#include "exact/work_meter.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

class ObstacleCache {
 public:
  /// Tags of keep-out obstacles start here (hazard tags are below piece_count * hazard_count).
  static constexpr std::uint32_t kKeepOutTag = 0xF0000000u;

  /// All three must outlive the cache; `meter` counts the work of the builds.
  ObstacleCache(const Scenario& scenario, const HazardIndex& index, WorkMeter& meter);

  /// Address space for `vertices` obstacle vertices and `pairs` pairs (docs/certificate.md
  /// section 4, "Time limit": no vector doubles inside a solve).
  void reserve(std::size_t vertices, std::size_t pairs);
  /// Writes the pages of `vertices` obstacle vertices now (a polygon of hundreds of vertices).
  void prefault(std::size_t vertices) { obstacles_.prefault(vertices); }

  /// Extra convex regions that F must stay out of (the keep-out polygons of ranked
  /// alternatives), copied into every prepared set; the span must outlive its use.
  void set_keep_outs(std::span<const ConvexPolygon> keep_outs) noexcept { keep_outs_ = keep_outs; }

  /// Turns the pieces to theta_rad and lists the pairs of the hazards whose boxes meet
  /// `query_box` and whose obstacle's box is W-closer than `limit` to `target`; the keep-outs
  /// within reach go into obstacles() at once. Forgets what was built before.
  void prepare(double theta_rad, const Box2& query_box, Vec2 target, double limit);
  /// Builds every listed pair whose box holds p deeper than `depth`; true when one of them holds
  /// p deeper than `depth`. Once the meter stops, the pairs not built stay listed.
  bool build_holding(Vec2 p, double depth);
  /// Builds every listed pair (for tests and pictures).
  void build_all();
  /// prepare() and build_all() into `out` instead of obstacles() (for tests and pictures); what
  /// was prepared is lost.
  void build_into(double theta_rad, const Box2& query_box, Vec2 target, double limit,
                  ObstacleSet& out);

  /// The obstacles built at the prepared heading so far; the tag of C_hk is
  /// h * hazard_count + k, of keep-out i kKeepOutTag + i.
  [[nodiscard]] const ObstacleSet& obstacles() const noexcept { return obstacles_; }
  /// -R(theta) lander_h at the prepared heading, and its outward unit normals.
  [[nodiscard]] std::span<const Vec2> piece(std::size_t h) const noexcept { return rotated_[h]; }
  [[nodiscard]] std::span<const Vec2> piece_normals(std::size_t h) const noexcept {
    return rotated_normals_[h];
  }
  [[nodiscard]] std::size_t piece_count() const noexcept { return rotated_.size(); }
  /// The piece and the hazard of the obstacle tagged `tag` (below kKeepOutTag).
  [[nodiscard]] std::size_t piece_of(std::uint32_t tag) const noexcept {
    return tag / hazard_count();
  }
  [[nodiscard]] std::size_t hazard_of(std::uint32_t tag) const noexcept {
    return tag % hazard_count();
  }

  /// The largest vertex radius of the lander about F.
  [[nodiscard]] double lander_radius() const noexcept { return lander_radius_; }

  /// The box around target that holds every hazard able to block a point within W-distance
  /// `limit`: target +/- (limit / sqrt(q) + lander radius).
  [[nodiscard]] Box2 reach_box(Vec2 target, double limit) const noexcept;

 private:
  // A (piece, hazard) pair within the limit whose obstacle is not built yet, and its box.
  struct PendingPair {
    std::uint32_t h, k;
    Box2 box;
  };
  [[nodiscard]] std::uint32_t hazard_count() const noexcept {
    return static_cast<std::uint32_t>(scenario_.hazards.size());
  }
  // Lists the pairs of prepare() in pending_; the keep-outs go to `out` at once.
  void collect_pairs(double theta_rad, const Box2& query_box, Vec2 target, double limit,
                     ObstacleSet& out);
  void turn_pieces(double theta_rad);
  void append_obstacle(const PendingPair& pair, ObstacleSet& out);

  const Scenario& scenario_;
  const HazardIndex& index_;
  WorkMeter& meter_;
  double lander_radius_;
  std::vector<std::vector<Vec2>> rotated_;          // -R(theta) lander_h, per piece
  std::vector<std::vector<Vec2>> rotated_normals_;  // its outward unit normals
  std::vector<Box2> piece_box_;                     // bounding box of rotated_[h]
  std::vector<std::uint32_t> near_;                 // hazards whose boxes meet the query box
  std::span<const ConvexPolygon> keep_outs_;
  ObstacleSet obstacles_;             // exact, at the prepared heading: those built so far
  std::vector<PendingPair> pending_;  // the rest
};

}  // namespace landsite
