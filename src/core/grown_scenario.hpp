#pragma once
// A scenario whose hazards are grown by a safety margin or by a dispersion's polygon
// (docs/certificate.md sections 7 and 8.1): the polygons come from the geometry layer's
// outward offsets (geometry/polygon_offset.hpp), the rest of the scenario is kept.

#include <span>

#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

/// The scenario with every hazard replaced by grow_polygon_by(hazard, growth); region, lander,
/// target and weights unchanged.
Scenario grow_hazards_by(const Scenario& scenario, std::span<const Vec2> growth);

/// The scenario with every hazard grown by `margin`: hazard (+) margin_polygon(margin,
/// margin_pad(hazards, margin)), the same polygon for every hazard (so that the exact solver's
/// bound can relax the hazards themselves, docs/certificate.md section 8.1); region, lander,
/// target and weights unchanged.
Scenario grow_hazards(const Scenario& scenario, double margin);

}  // namespace landsite
