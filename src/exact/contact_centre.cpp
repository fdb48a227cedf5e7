#include "exact/contact_centre.hpp"

#include <algorithm>
#include <cmath>

namespace landsite {

namespace {

// An obstacle whose boundary is near p, with the edge that is nearest.
struct Contact {
  double gap = kInf;
  std::size_t obstacle = 0;
  std::size_t edge = 0;
};

// The contact point relative to F and the contact normal of one C_hk edge: a hazard edge
// against a lander vertex a (the point -a), or a lander edge against a hazard vertex.
struct ContactLine {
  Vec2 point;
  Vec2 normal;
};

ContactLine contact_line(const Scenario& scenario, const ObstacleCache& cache, const Contact& c,
                         Vec2 p) {
  const ObstacleSet& obstacles = cache.obstacles();
  const std::uint32_t tag = obstacles.tag(c.obstacle);
  ContactLine line;
  line.normal = obstacles.normals(c.obstacle)[c.edge];
  const ConvexPolygon& hazard = scenario.hazards[cache.hazard_of(tag)];
  const std::span<const Vec2> av = cache.piece(cache.piece_of(tag));
  double facing = -kInf;
  for (const Vec2 hn : hazard.normals()) facing = std::max(facing, dot(hn, line.normal));
  if (facing > 1.0 - 1e-9) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < av.size(); ++i) {
      if (dot(av[i], line.normal) > dot(av[best], line.normal)) best = i;
    }
    line.point = -av[best];
  } else {
    const auto hv = hazard.vertices();
    std::size_t best = 0;
    for (std::size_t i = 1; i < hv.size(); ++i) {
      if (dot(hv[i], line.normal) > dot(hv[best], line.normal)) best = i;
    }
    line.point = hv[best] - p;
  }
  return line;
}

}  // namespace

// Kind 3 (docs/certificate.md section 3): the relaxed obstacles about c contain G for no safe
// pose; G lies in the region grown by |u| <= |c| 2 sin(w / 2); and |F - L|_W is the W-distance
// from G to L + u(delta), a point of an arc that lies within |c| (1 - cos w) of the segment
// L +/- sin(w) perp(c). So the distance from the free set to that segment, less
// sqrt(max q) |c| (1 - cos w), bounds every safe pose of the interval.
TurnAboutCentre TurnAboutCentre::about(Vec2 centre, double w, Vec2 weights) noexcept {
  const double c = norm(centre);
  const double w_max = std::sqrt(std::max(weights.x, weights.y));
  TurnAboutCentre t;
  t.centre = centre;
  t.sag = w_max * c * 2.0 * std::sin(0.5 * w) * std::sin(0.5 * w) * (1.0 + 1e-12);
  t.grow = c * 2.0 * std::sin(0.5 * w) * (1.0 + 1e-12);
  t.sweep = perp(centre) * std::sin(w);
  return t;
}

std::optional<Vec2> contact_centre(const Scenario& scenario, const ObstacleCache& cache, Vec2 p) {
  const ObstacleSet& obstacles = cache.obstacles();
  Contact first;
  Contact second;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (obstacles.tag(i) >= ObstacleCache::kKeepOutTag) continue;
    const auto v = obstacles.vertices(i);
    const auto n = obstacles.normals(i);
    double best = -kInf;
    std::size_t edge = 0;
    for (std::size_t e = 0; e < v.size(); ++e) {
      const double s = dot(n[e], p - v[e]);
      if (s > best) {
        best = s;
        edge = e;
      }
    }
    const Contact c{std::abs(best), i, edge};
    if (c.gap < first.gap) {
      second = first;
      first = c;
    } else if (c.gap < second.gap) {
      second = c;
    }
  }
  if (!std::isfinite(second.gap)) return std::nullopt;
  const ContactLine l1 = contact_line(scenario, cache, first, p);
  const ContactLine l2 = contact_line(scenario, cache, second, p);
  const double det = cross(l1.normal, l2.normal);
  if (std::abs(det) < 1e-3) return std::nullopt;
  // r1 + t n1 = r2 + s n2: cross with n2.
  const double t = cross(l2.point - l1.point, l2.normal) / det;
  const Vec2 centre = l1.point + l1.normal * t;
  if (!(norm(centre) <= 100.0 * cache.lander_radius())) return std::nullopt;
  return centre;
}

}  // namespace landsite
