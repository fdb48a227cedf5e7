#pragma once
// Shape generators for the decomposition benchmarks and tests (fixed seeds): random simple
// polygons, spirals, combs, grids of holes, collinear runs, near-touching holes, rectilinear
// staircases.

#include <cmath>
#include <random>
#include <vector>

#include "landsite/shape.hpp"

namespace landsite::testing {

/// A star-shaped simple polygon: n vertices at increasing angles, random radii in [r0, r1].
inline std::vector<Vec2> random_star(std::mt19937& rng, std::size_t n, Vec2 c, double r0,
                                     double r1) {
  std::uniform_real_distribution<double> radius(r0, r1);
  std::uniform_real_distribution<double> jitter(0.05, 0.95);
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * (static_cast<double>(i) + jitter(rng)) / static_cast<double>(n);
    out.push_back(c + radius(rng) * Vec2{std::cos(a), std::sin(a)});
  }
  return out;
}

/// A rectangular spiral corridor of `turns` quarter turns, width w (walls of width w too).
inline std::vector<Vec2> spiral(int turns, double w) {
  // The centre line walks right, up, left, down with growing lengths; the outline is the
  // corridor of half-width w/2 about it, left side forward then right side back.
  std::vector<Vec2> line{{0, 0}};
  const Vec2 dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int k = 0; k < turns; ++k) {
    const double len = 2.0 * w * (1 + k / 2);
    line.push_back(line.back() + dirs[k % 4] * len);
  }
  std::vector<Vec2> left;
  std::vector<Vec2> right;
  const double h = 0.25 * w;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Vec2 din = i > 0 ? (line[i] - line[i - 1]) / norm(line[i] - line[i - 1])
                           : (line[1] - line[0]) / norm(line[1] - line[0]);
    const Vec2 dout =
        i + 1 < line.size() ? (line[i + 1] - line[i]) / norm(line[i + 1] - line[i]) : din;
    // Offset corner of two perpendicular (or equal) directions.
    const Vec2 n_in = perp(din);
    const Vec2 n_out = perp(dout);
    const Vec2 off = (din == dout) ? n_in * h : (n_in + n_out) * h;
    const Vec2 end_shift = i == 0 ? -din * h : (i + 1 == line.size() ? dout * h : Vec2{});
    left.push_back(line[i] + off + end_shift);
    right.push_back(line[i] - off + end_shift);
  }
  std::vector<Vec2> out(left.begin(), left.end());
  out.insert(out.end(), right.rbegin(), right.rend());
  return out;
}

/// A comb: a base bar with `teeth` teeth pointing up (4 teeth + 2 vertices per tooth).
inline std::vector<Vec2> comb(int teeth, double tooth_w, double gap, double height) {
  std::vector<Vec2> out{{0, 0}};
  const double pitch = tooth_w + gap;
  const double total = teeth * pitch - gap;
  out.push_back({total, 0});
  for (int k = teeth - 1; k >= 0; --k) {
    const double x0 = k * pitch;
    out.push_back({x0 + tooth_w, 1.0 + height});
    out.push_back({x0, 1.0 + height});
    if (k > 0) {
      out.push_back({x0, 1.0});
      out.push_back({x0 - gap, 1.0});
    }
  }
  return out;
}

/// A square [0, size]^2 with a k x k grid of square holes of side `hole` (pitch size/k).
inline Shape holes_grid(int k, double size, double hole) {
  Shape s;
  s.outer = {{0, 0}, {size, 0}, {size, size}, {0, size}};
  const double pitch = size / k;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      const Vec2 c{(i + 0.5) * pitch, (j + 0.5) * pitch};
      const double h = 0.5 * hole;
      s.holes.push_back({c + Vec2{-h, -h}, c + Vec2{h, -h}, c + Vec2{h, h}, c + Vec2{-h, h}});
    }
  }
  return s;
}

/// A rectilinear staircase with `steps` steps of unit size (optimal partition: `steps` pieces).
inline std::vector<Vec2> staircase(int steps) {
  std::vector<Vec2> out{{0, 0}, {static_cast<double>(steps), 0}};
  for (int k = steps; k >= 1; --k) {
    out.push_back({static_cast<double>(k), static_cast<double>(steps - k + 1)});
    out.push_back({static_cast<double>(k - 1), static_cast<double>(steps - k + 1)});
  }
  return out;
}

}  // namespace landsite::testing
