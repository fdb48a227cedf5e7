#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "generate/rng.hpp"
#include "landsite/generate.hpp"

namespace landsite {
namespace {

Unexpected usage(const char* item, const std::string& detail) {
  return make_error(ErrorCode::kUsage, item, detail);
}

ConvexPolygon polygon(std::vector<Vec2> pts) { return *ConvexPolygon::from_points(pts); }

std::optional<Unexpected> check(const BoulderFieldSettings& s) {
  const auto finite = [](Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); };
  if (!finite(s.region.min) || !finite(s.region.max) || !(s.region.min.x < s.region.max.x) ||
      !(s.region.min.y < s.region.max.y)) {
    return usage("region", "min must be smaller than max in both axes, all finite");
  }
  if (s.count < 0) return usage("count", "must be >= 0");
  if (!(s.alpha > 0.0) || !std::isfinite(s.alpha)) return usage("alpha", "must be > 0");
  if (!(s.r_min > 0.0) || !std::isfinite(s.r_min)) return usage("r_min", "must be > 0");
  if (!(s.r_max >= s.r_min) || !std::isfinite(s.r_max)) {
    return usage("r_max", "must be >= r_min and finite");
  }
  if (s.min_vertices < 3) return usage("min_vertices", "must be >= 3");
  if (s.max_vertices < s.min_vertices || s.max_vertices > 64) {
    return usage("max_vertices", "must be >= min_vertices and <= 64");
  }
  if (s.decimals < 0 || s.decimals > 12) return usage("decimals", "must be in 0..12");
  // Rounding must leave a boulder's shape intact: its smallest radius must span many steps.
  if (0.7 * s.r_min * std::pow(10.0, s.decimals) < 20.0) {
    return usage("decimals", "too few for r_min: the rounded boulders would lose their shape");
  }
  if (s.target && !finite(*s.target)) return usage("target", "must be two finite numbers");
  return std::nullopt;
}

}  // namespace

std::vector<ConvexPolygon> paper_lander() {
  return {
      polygon({{-0.4, -0.4}, {0.4, -0.4}, {0.4, 0.4}, {-0.4, 0.4}}),
      polygon({{0.3, 0.4}, {0.4, 0.3}, {0.875, 0.725}, {0.875, 0.875}, {0.725, 0.875}}),
      polygon({{-0.725, 0.875}, {-0.875, 0.875}, {-0.875, 0.725}, {-0.4, 0.3}, {-0.3, 0.4}}),
      polygon({{-0.3, -0.4}, {-0.4, -0.3}, {-0.875, -0.725}, {-0.875, -0.875}, {-0.725, -0.875}}),
      polygon({{0.725, -0.875}, {0.875, -0.875}, {0.875, -0.725}, {0.4, -0.3}, {0.3, -0.4}})};
}

Expected<BoulderField> generate_boulder_field(const BoulderFieldSettings& settings) {
  if (auto err = check(settings)) return std::move(*err);
  BoulderField field;
  Scenario& s = field.scenario;
  s.region = settings.region;
  s.lander = settings.lander.empty() ? paper_lander() : settings.lander;
  s.target = settings.target ? *settings.target : (s.region.min + s.region.max) * 0.5;
  s.name = !settings.name.empty()
               ? settings.name
               : fmt::format(
                     "boulder field: {:g} x {:g}, {} hazards, N(>r) ~ r^-{:g}, r in "
                     "[{:g}, {:g}], seed {}",
                     s.region.size().x, s.region.size().y, settings.count, settings.alpha,
                     settings.r_min, settings.r_max, settings.seed);
  Rng rng(settings.seed);
  const double a = settings.alpha;
  const double lo = std::pow(settings.r_min, -a);  // r_min^-a
  const double hi = std::pow(settings.r_max, -a);  // r_max^-a
  const double scale = std::pow(10.0, settings.decimals);
  const auto round = [scale](double v) { return std::round(v * scale) / scale; };
  s.hazards.reserve(static_cast<std::size_t>(settings.count));
  field.centres.reserve(s.hazards.capacity());
  field.radii.reserve(s.hazards.capacity());
  std::vector<Vec2> pts;
  while (static_cast<int>(s.hazards.size()) < settings.count) {
    // Inverse transform of the truncated power law: P(R > r) = (r^-a - hi) / (lo - hi).
    const double u = rng.uniform();
    const double r = std::pow(lo - u * (lo - hi), -1.0 / a);
    const Vec2 c{rng.uniform(s.region.min.x, s.region.max.x),
                 rng.uniform(s.region.min.y, s.region.max.y)};
    const int n = rng.integer(settings.min_vertices, settings.max_vertices);
    const double turn = rng.uniform(0.0, 2.0 * kPi);
    pts.clear();
    for (int j = 0; j < n; ++j) {
      // Jitter of at most a third of the spacing keeps the angles in order and the boulder
      // round-ish; radii in [0.7 r, r] make it irregular.
      const double angle = turn + 2.0 * kPi * (j + rng.uniform(-1.0 / 3.0, 1.0 / 3.0)) / n;
      const double rho = r * rng.uniform(0.7, 1.0);
      const Vec2 p = c + rotate(Vec2{rho, 0.0}, angle);
      pts.push_back({round(p.x), round(p.y)});
    }
    auto poly = ConvexPolygon::from_points(convex_hull(pts));
    if (!poly) continue;  // a degenerate draw (never seen with the checked settings): redraw
    s.hazards.push_back(std::move(*poly));
    field.centres.push_back(c);
    field.radii.push_back(r);
  }
  return field;
}

}  // namespace landsite
