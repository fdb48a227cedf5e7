#include "exact/symmetry.hpp"

#include <algorithm>
#include <vector>

namespace landsite {
namespace {

// Largest vertex distance between `rotated` and `piece` over the best cyclic alignment, or
// kInf when the vertex counts differ.
double match(std::span<const Vec2> rotated, std::span<const Vec2> piece) {
  if (rotated.size() != piece.size()) return kInf;
  const std::size_t n = piece.size();
  double best = kInf;
  for (std::size_t shift = 0; shift < n; ++shift) {
    double worst = 0.0;
    for (std::size_t i = 0; i < n && worst < best; ++i) {
      worst = std::max(worst, norm(rotated[i] - piece[(i + shift) % n]));
    }
    best = std::min(best, worst);
  }
  return best;
}

}  // namespace

LanderSymmetry rotational_symmetry(std::span<const ConvexPolygon> lander, double tol) {
  std::vector<Vec2> rotated;
  for (int m = 12; m >= 2; --m) {
    const double phi = 2.0 * kPi / m;
    double mismatch = 0.0;
    bool all = true;
    for (const ConvexPolygon& piece : lander) {
      rotated.clear();
      for (Vec2 v : piece.vertices()) rotated.push_back(rotate(v, phi));
      double best = kInf;
      for (const ConvexPolygon& other : lander)
        best = std::min(best, match(rotated, other.vertices()));
      if (!(best <= tol)) {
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
