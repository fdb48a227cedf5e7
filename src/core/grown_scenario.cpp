#include "core/grown_scenario.hpp"

#include "geometry/polygon_offset.hpp"

namespace landsite {

Scenario grow_hazards_by(const Scenario& scenario, std::span<const Vec2> growth) {
  Scenario out = scenario;
  for (ConvexPolygon& h : out.hazards) h = grow_polygon_by(h, growth);
  return out;
}

Scenario grow_hazards(const Scenario& scenario, double margin) {
  if (!(margin > 0.0)) return scenario;
  return grow_hazards_by(scenario, margin_polygon(margin, margin_pad(scenario.hazards, margin)));
}

}  // namespace landsite
