#include "exact/symmetry.hpp"

#include <algorithm>
#include <functional>
#include <vector>

namespace landsite {
namespace {

// Largest vertex distance between `rotated` and `piece` over the cyclic alignments that put
// rotated[0] within `tol` of a vertex of `piece` (any alignment within tol must be one of
// those), or kInf when there is none or the vertex counts differ. O(n) per such alignment.
double match(std::span<const Vec2> rotated, std::span<const Vec2> piece, double tol) {
  if (rotated.size() != piece.size()) return kInf;
  const std::size_t n = piece.size();
  double best = kInf;
  for (std::size_t shift = 0; shift < n; ++shift) {
    if (!(norm(rotated[0] - piece[shift]) <= tol)) continue;
    double worst = 0.0;
    for (std::size_t i = 0; i < n && worst < best; ++i) {
      worst = std::max(worst, norm(rotated[i] - piece[(i + shift) % n]));
    }
    best = std::min(best, worst);
  }
  return best;
}

// The orders worth trying, largest first: 2..12 (legs about the centre) and every divisor
// above 12 of a piece's vertex count (a piece mapped onto itself by a rotation of order m has
// m | n: a regular n-gon has order n).
std::vector<int> candidate_orders(std::span<const ConvexPolygon> lander) {
  std::vector<int> orders;
  for (int m = 2; m <= 12; ++m) orders.push_back(m);
  for (const ConvexPolygon& piece : lander) {
    const int n = static_cast<int>(piece.size());
    for (int m = 13; m <= n; ++m) {
      if (n % m == 0) orders.push_back(m);
    }
  }
  std::sort(orders.begin(), orders.end(), std::greater<>());
  orders.erase(std::unique(orders.begin(), orders.end()), orders.end());
  return orders;
}

}  // namespace

LanderSymmetry rotational_symmetry(std::span<const ConvexPolygon> lander, double tol) {
  std::vector<Vec2> rotated;
  for (const int m : candidate_orders(lander)) {
    // The pose (F, theta + k 2 pi / m) differs from (F, theta) by up to m * mismatch over the
    // period (the solver's bound slack): the tolerance per vertex shrinks with the order, so
    // that slack stays at most 12 tol whatever m.
    const double vertex_tol = tol * std::min(1.0, 12.0 / m);
    const double phi = 2.0 * kPi / m;
    double mismatch = 0.0;
    bool all = true;
    for (const ConvexPolygon& piece : lander) {
      rotated.clear();
      for (Vec2 v : piece.vertices()) rotated.push_back(rotate(v, phi));
      double best = kInf;
      for (const ConvexPolygon& other : lander) {
        best = std::min(best, match(rotated, other.vertices(), vertex_tol));
      }
      if (!(best <= vertex_tol)) {
        all = false;
        break;
      }
      mismatch = std::max(mismatch, best);
    }
    if (all) return {m, mismatch};
  }
  return {};
}

}  // namespace landsite
