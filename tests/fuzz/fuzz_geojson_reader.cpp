// libFuzzer harness: the GeoJSON scenario reader (parse_scenario_geojson) on arbitrary bytes.
// Invariants: no crash, throw or sanitizer report; a rejection names a reason in a bounded
// message; an accepted text is a valid scenario, and the writer's text of it
// (scenario_to_geojson) reads back as the same scenario (FORMATS.md "GeoJSON"): the same
// region, name, weights and target, and hazards and lander of the same shapes, each covering
// the same area.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "landsite/io.hpp"

namespace landsite::fuzz {
namespace {

// The area of every shape of a list: the sum of its convex pieces' areas.
std::vector<double> shape_areas(const std::vector<ConvexPolygon>& pieces,
                                const std::vector<std::size_t>& shape_of, std::size_t shapes) {
  std::vector<double> area(shapes == 0 ? pieces.size() : shapes, 0.0);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    area[i < shape_of.size() ? shape_of[i] : i] += pieces[i].area();
  }
  return area;
}

void check_same_areas(const std::vector<double>& a, const std::vector<double>& b) {
  FUZZ_CHECK(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    // Both are sums of the same shape's triangulation, which may start at another vertex once
    // the writer has reoriented the rings (RFC 7946): equal up to rounding.
    FUZZ_CHECK(std::abs(a[k] - b[k]) <= 1e-9 * std::max(std::abs(a[k]), std::abs(b[k])));
  }
}

void check_round_trip(const Scenario& s) {
  const std::string text = scenario_to_geojson(s);
  const Expected<LoadedScenario> again = parse_scenario_geojson(text);
  if (!again) std::fprintf(stderr, "re-read: %s\n", again.error().message().c_str());
  FUZZ_CHECK(again.has_value());
  const Scenario& t = again->scenario;
  FUZZ_CHECK(t.region.min == s.region.min && t.region.max == s.region.max);
  FUZZ_CHECK(t.name == s.name);
  FUZZ_CHECK(t.weights == s.weights);
  FUZZ_CHECK(t.target == s.target);
  check_same_areas(shape_areas(t.hazards, t.hazard_shape_of, t.hazard_shapes.size()),
                   shape_areas(s.hazards, s.hazard_shape_of, s.hazard_shapes.size()));
  check_same_areas(shape_areas(t.lander, t.lander_shape_of, t.lander_shapes.size()),
                   shape_areas(s.lander, s.lander_shape_of, s.lander_shapes.size()));
}

}  // namespace
}  // namespace landsite::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace landsite;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const Expected<LoadedScenario> loaded = parse_scenario_geojson(text);
  if (!loaded) {
    fuzz::check_error(loaded.error());
    return 0;
  }
  const Scenario& s = loaded->scenario;
  FUZZ_CHECK(validate(s).has_value());
  for (const std::string& w : loaded->warnings) FUZZ_CHECK(w.size() <= 1000);
  fuzz::check_round_trip(s);
  return 0;
}
