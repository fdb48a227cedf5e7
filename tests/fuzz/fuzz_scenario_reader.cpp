// libFuzzer harness: the scenario reader (parse_scenario) on arbitrary bytes. Invariants: it
// never crashes, throws or trips a sanitizer; a text it accepts is a valid scenario (validate
// holds, every polygon convex and counter-clockwise); a text it rejects gets an error that names
// a reason in a bounded number of bytes (FORMATS.md "Scenario file"; a megabyte of garbage must
// not give a megabyte of stderr).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.hpp"
#include "landsite/io.hpp"

namespace landsite::fuzz {
namespace {

void check_polygon(const ConvexPolygon& p) {
  const auto v = p.vertices();
  FUZZ_CHECK(v.size() >= 3);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i];
    const Vec2 b = v[(i + 1) % v.size()];
    const Vec2 c = v[(i + 2) % v.size()];
    // No reflex turn (counter-clockwise), up to the rounding of a cross product.
    FUZZ_CHECK(cross(b - a, c - b) >= -1e-9 * norm(b - a) * norm(c - b));
  }
}

}  // namespace
}  // namespace landsite::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace landsite;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const Expected<LoadedScenario> loaded = parse_scenario(text);
  if (!loaded) {
    fuzz::check_error(loaded.error());
    return 0;
  }
  const Scenario& s = loaded->scenario;
  FUZZ_CHECK(validate(s).has_value());
  for (const ConvexPolygon& p : s.lander) fuzz::check_polygon(p);
  for (const ConvexPolygon& p : s.hazards) fuzz::check_polygon(p);
  return 0;
}
