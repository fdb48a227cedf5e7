#include "exact/hazard_growth.hpp"

#include <algorithm>
#include <cmath>

namespace landsite {

HazardGrowth::HazardGrowth(const Scenario& scenario, const ObstacleCache& cache, WorkMeter& meter)
    : scenario_(scenario), cache_(cache), meter_(meter) {}

void HazardGrowth::set(std::vector<ConvexPolygon> base, std::vector<Vec2> growth,
                       double largest_piece_radius) {
  base_hazards_ = std::move(base);
  growth_ = std::move(growth);
  growth_normals_.resize(growth_.size());
  unit_normals(growth_, growth_normals_);
  set_coarse_growth(largest_piece_radius);
  std::size_t base_max = 0;
  for (const ConvexPolygon& k : base_hazards_) base_max = std::max(base_max, k.size());
  std::size_t piece_max = 0;
  for (const ConvexPolygon& p : scenario_.lander) piece_max = std::max(piece_max, p.size());
  base_obstacles_.reserve(cache_.obstacles().capacity(),
                          scenario_.lander.size() * base_hazards_.size());
  relaxed_.resize(4 * base_max + 5 * piece_max + 1);  // a relaxed obstacle's points, at most
  relaxed_normals_.resize(relaxed_.size());
}

std::span<const ConvexPolygon> HazardGrowth::relaxed_hazards() const noexcept {
  if (active()) return base_hazards_;
  return scenario_.hazards;
}

// Any convex polygon inside the growth gives a valid bound (R (+) E' lies in R (+) E for E' in
// E), only a looser one: by at most `deficit`, how far a dropped vertex lies beyond the edge
// that replaces it. On a wide interval the rotation already loosens the bound by about
// r_max w, the farthest lander vertex's sweep, so the coarse polygon (every other vertex: 8
// of the dispersion's 16, 12 of the margin's 24) costs little there and makes every relaxed
// obstacle that many vertices smaller; it is used where r_max w is at least 12 deficits (4, 8,
// 12, 16 and 32 tried on the paper map: 12 and 16 fared best, 2.6% fewer instructions for the
// robust solve, 5% for a margin). Narrow intervals keep the whole growth, so the bound still
// meets the exact solve as they shrink.
void HazardGrowth::set_coarse_growth(double largest_piece_radius) {
  coarse_growth_.clear();
  coarse_min_width_ = kInf;
  const std::size_t n = growth_.size();
  if (n < 8 || n % 2 != 0) return;
  double deficit = 0.0;
  for (std::size_t i = 0; i < n; i += 2) {
    const Vec2 a = growth_[i];
    const Vec2 b = growth_[(i + 2) % n];
    coarse_growth_.push_back(a);
    deficit = std::max(deficit, cross(b - a, a - growth_[i + 1]) / norm(b - a));
  }
  coarse_growth_normals_.resize(coarse_growth_.size());
  unit_normals(coarse_growth_, coarse_growth_normals_);
  if (largest_piece_radius > 0.0) coarse_min_width_ = 12.0 * deficit / largest_piece_radius;
}

void HazardGrowth::forget_base_obstacles() noexcept {
  base_obstacles_.clear();
  base_slot_.clear();
}

std::size_t HazardGrowth::base_obstacle(std::size_t i, std::size_t h, std::size_t k) {
  const std::size_t built = cache_.obstacles().size();
  if (base_slot_.size() < built) base_slot_.resize(built, kNoBase);
  if (base_slot_[i] != kNoBase) return base_slot_[i];
  base_slot_[i] = static_cast<std::uint32_t>(base_obstacles_.size());
  const ConvexPolygon& base = base_hazards_[k];
  const std::span<const Vec2> piece = cache_.piece(h);
  meter_.charge(8 * static_cast<std::int64_t>(base.size() + piece.size()));
  const std::size_t room = base.size() + piece.size();
  const auto slot = base_obstacles_.reserve_vertices(room);
  base_obstacles_.commit_with_normals(
      minkowski_sum(base.vertices(), base.normals(), piece, cache_.piece_normals(h), slot,
                    base_obstacles_.reserved_normals(room)),
      0);
  return base_slot_[i];
}

std::span<Vec2> HazardGrowth::hull_room(std::size_t points) {
  if (relaxed_.size() < points) relaxed_.resize(points);  // grows only: warm solves reuse it
  return relaxed_;
}

void HazardGrowth::commit(std::span<const Vec2> relaxed, std::uint32_t tag, ObstacleSet& to) {
  // R subset of H (+) A(theta) for every theta of the interval implies R (+) E subset of
  // (H (+) E) (+) A(theta): Minkowski sums keep inclusions (docs/certificate.md section 8.1);
  // so does R (+) E' for the coarse E' inside E (set_coarse_growth).
  const std::span<const Vec2> e = coarse_now_ ? coarse_growth_ : growth_;
  const std::span<const Vec2> e_normals = coarse_now_ ? coarse_growth_normals_ : growth_normals_;
  const std::size_t room = relaxed.size() + e.size();
  if (relaxed_normals_.size() < relaxed.size()) relaxed_normals_.resize(relaxed.size());
  const std::span<Vec2> normals{relaxed_normals_.data(), relaxed.size()};
  unit_normals(relaxed, normals);
  const std::span<Vec2> slot = to.reserve_vertices(room);
  to.commit_with_normals(
      minkowski_sum(relaxed, normals, e, e_normals, slot, to.reserved_normals(room)), tag);
}

}  // namespace landsite
