#pragma once
// The pose vector of the MIQP's node QPs: (F_x, F_y, theta). Lengths and an angle share one
// vector because the rows of Eq. 10c mix them (a3 is a length per radian).

#include <cmath>

namespace landsite {

/// (x, y, t): F_x, F_y (scenario units) and theta_F/R (radians).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double t = 0.0;

  constexpr Vec3 operator+(Vec3 o) const noexcept { return {x + o.x, y + o.y, t + o.t}; }
  constexpr Vec3 operator-(Vec3 o) const noexcept { return {x - o.x, y - o.y, t - o.t}; }
  constexpr Vec3 operator-() const noexcept { return {-x, -y, -t}; }
  constexpr Vec3 operator*(double s) const noexcept { return {x * s, y * s, t * s}; }
  constexpr bool operator==(const Vec3&) const = default;
};

constexpr Vec3 operator*(double s, Vec3 v) noexcept { return v * s; }
constexpr double dot(Vec3 a, Vec3 b) noexcept { return a.x * b.x + a.y * b.y + a.t * b.t; }
constexpr Vec3 cross(Vec3 a, Vec3 b) noexcept {
  return {a.y * b.t - a.t * b.y, a.t * b.x - a.x * b.t, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3 a) noexcept { return std::sqrt(dot(a, a)); }

}  // namespace landsite
