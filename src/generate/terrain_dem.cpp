#include "generate/terrain_dem.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "generate/rng.hpp"

namespace landsite {
namespace {

Unexpected usage(const char* item, std::string detail) {
  return make_error(ErrorCode::kUsage, item, std::move(detail));
}

std::optional<Unexpected> check(const DemSettings& s) {
  if (s.width < 2 || s.height < 2 || s.width > 32768 || s.height > 32768) {
    return usage("size",
                 fmt::format("{},{} is not two whole numbers in [2, 32768]", s.width, s.height));
  }
  if (!(s.cell > 0.0) || !std::isfinite(s.cell)) return usage("cell", "must be a length > 0");
  if (!(s.roughness >= 0.0) || !std::isfinite(s.roughness)) {
    return usage("roughness", "must be >= 0");
  }
  if (!(s.hurst > 0.0 && s.hurst < 1.0)) return usage("hurst", "must be in (0, 1)");
  if (!(s.crater_density >= 0.0) || !std::isfinite(s.crater_density)) {
    return usage("crater_density", "must be >= 0");
  }
  if (!(s.boulder_alpha > 0.0) || !std::isfinite(s.boulder_alpha)) {
    return usage("boulder_alpha", "must be > 0");
  }
  if (!(s.boulders_per_100m2 >= 0.0) || !std::isfinite(s.boulders_per_100m2)) {
    return usage("boulders_per_100m2", "must be >= 0");
  }
  return std::nullopt;
}

// Fractal Brownian surface by diamond-square (Fournier, Fussell, Carpenter 1982) on a
// (2^k + 1)-sided lattice covering the map: the displacement's amplitude falls by 2^-H per
// halving of the step, which gives a surface whose height differences grow as lag^H. Scaled
// to the requested standard deviation over the map.
std::vector<double> fractal_surface(int width, int height, double hurst, double sigma, Rng& rng) {
  int n = 1;
  while (n + 1 < std::max(width, height)) n *= 2;
  const int side = n + 1;
  std::vector<double> z(static_cast<std::size_t>(side) * side, 0.0);
  const auto at = [&](int x, int y) -> double& {
    return z[static_cast<std::size_t>(y) * side + static_cast<std::size_t>(x)];
  };
  const auto noise = [&](double amp) { return amp * (2.0 * rng.uniform() - 1.0); };
  for (const int y : {0, n}) {
    for (const int x : {0, n}) at(x, y) = noise(1.0);
  }
  double amp = 1.0;
  for (int step = n; step > 1; step /= 2) {
    const int half = step / 2;
    amp *= std::pow(0.5, hurst);
    for (int y = half; y < side; y += step) {  // diamond: square centres
      for (int x = half; x < side; x += step) {
        at(x, y) = 0.25 * (at(x - half, y - half) + at(x + half, y - half) +
                           at(x - half, y + half) + at(x + half, y + half)) +
                   noise(amp);
      }
    }
    for (int y = 0; y < side; y += half) {  // square: edge midpoints
      for (int x = (y / half) % 2 == 0 ? half : 0; x < side; x += step) {
        double sum = 0.0;
        int count = 0;
        for (const auto& [dx, dy] : {std::pair{-half, 0}, {half, 0}, {0, -half}, {0, half}}) {
          const int a = x + dx, b = y + dy;
          if (a < 0 || b < 0 || a >= side || b >= side) continue;
          sum += at(a, b);
          ++count;
        }
        at(x, y) = sum / count + noise(amp);
      }
    }
  }
  std::vector<double> out(static_cast<std::size_t>(width) * height);
  double mean = 0.0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      out[static_cast<std::size_t>(y) * width + x] = at(x, y);
      mean += at(x, y);
    }
  }
  mean /= static_cast<double>(out.size());
  double var = 0.0;
  for (const double v : out) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / static_cast<double>(out.size()));
  for (double& v : out) v = sd > 0.0 ? (v - mean) * sigma / sd : 0.0;
  return out;
}

// Inverse transform of a truncated power law: P(X > x) = (x^-a - hi^-a) / (lo^-a - hi^-a).
double power_law(Rng& rng, double lo, double hi, double a) {
  const double u = rng.uniform();
  const double la = std::pow(lo, -a), ha = std::pow(hi, -a);
  return std::pow(la - u * (la - ha), -1.0 / a);
}

// A simple crater: a parabolic bowl of depth d below the surroundings with a raised rim of
// height 0.036 D (Pike 1977, lunar simple craters) that falls off as (R/r)^3 and reaches 0 at
// r = 4R.
double crater_height(const Crater& c, double r) {
  const double radius = 0.5 * c.diameter;
  const double rim = 0.036 * c.diameter;
  if (r <= radius) {
    const double q = r / radius;
    return -c.depth + (c.depth + rim) * q * q;
  }
  const double tail = 1.0 / 64.0;
  return r >= 4.0 * radius ? 0.0 : rim * (std::pow(radius / r, 3.0) - tail) / (1.0 - tail);
}

// Stamps f(point) over the cells whose centres lie in `box`.
template <class F>
void stamp(ElevationGrid& dem, const Box2& box, F&& f) {
  const GridGeometry& g = dem.geometry;
  const int c0 = std::max(0, static_cast<int>(std::floor(box.min.x / g.dx)));
  const int c1 = std::min(g.width - 1, static_cast<int>(std::ceil(box.max.x / g.dx)));
  const double top = g.y0;
  const int r0 = std::max(0, static_cast<int>(std::floor((top - box.max.y) / -g.dy)));
  const int r1 = std::min(g.height - 1, static_cast<int>(std::ceil((top - box.min.y) / -g.dy)));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) dem.heights[g.index(c, r)] += f(g.cell_centre(c, r));
  }
}

}  // namespace

Expected<Dem> generate_dem(const DemSettings& s) {
  if (auto err = check(s)) return *err;
  Rng rng(s.seed);
  Dem dem;
  GridGeometry& g = dem.grid.geometry;
  g = GridGeometry{s.width, s.height, 0.0, s.height * s.cell, s.cell, -s.cell};
  dem.grid.heights = fractal_surface(s.width, s.height, s.hurst, s.roughness, rng);
  const double map_w = s.width * s.cell, map_h = s.height * s.cell;
  const double area = map_w * map_h;

  // Craters: cumulative N(>D) ~ D^-2 between D_max / 8 (at least ten cells) and 0.4 of the
  // map's short side.
  const double d_max = 0.4 * std::min(map_w, map_h);
  const double d_min = std::min(d_max, std::max(10.0 * s.cell, d_max / 8.0));
  const auto crater_count =
      static_cast<int>(std::lround(s.crater_density * area / (d_max * d_max)));
  for (int k = 0; k < crater_count; ++k) {
    Crater c;
    c.diameter = power_law(rng, d_min, d_max, 2.0);
    c.depth = rng.uniform(0.10, 0.13) * c.diameter;
    c.centre = {rng.uniform(0.0, map_w), rng.uniform(0.0, map_h)};
    dem.craters.push_back(c);
    const double reach = 2.0 * c.diameter;
    stamp(dem.grid, Box2{c.centre, c.centre}.inflated(reach),
          [&](Vec2 p) { return crater_height(c, norm(p - c.centre)); });
  }

  // Boulders: N(>D) = k D^-alpha, from two cells long to 5% of the short side (at most 8 m).
  const double b_min = 2.0 * s.cell;
  const double b_max = std::max(b_min, std::min(8.0, 0.05 * std::min(map_w, map_h)));
  const double expected = s.boulders_per_100m2 * area / 100.0 * std::pow(b_min, -s.boulder_alpha);
  const auto boulder_count = static_cast<long>(std::lround(expected));
  for (long k = 0; k < boulder_count; ++k) {
    Boulder b;
    b.length = power_law(rng, b_min, b_max, s.boulder_alpha);
    b.width = b.length * rng.uniform(0.6, 1.0);
    b.height = 0.5 * b.length * rng.uniform(0.8, 1.2);
    b.angle = rng.uniform(0.0, kPi);
    b.centre = {rng.uniform(0.0, map_w), rng.uniform(0.0, map_h)};
    dem.boulders.push_back(b);
    const double ca = std::cos(b.angle), sa = std::sin(b.angle);
    const double ax = 0.5 * b.length, ay = 0.5 * b.width;
    stamp(dem.grid, Box2{b.centre, b.centre}.inflated(ax), [&](Vec2 p) {
      const Vec2 q = p - b.centre;
      const double u = (ca * q.x + sa * q.y) / ax, v = (-sa * q.x + ca * q.y) / ay;
      const double inside = 1.0 - u * u - v * v;
      return inside > 0.0 ? b.height * std::sqrt(inside) : 0.0;
    });
  }
  return dem;
}

}  // namespace landsite
