// libFuzzer harness: the targets reader (parse_targets) on arbitrary bytes. Invariants: no crash
// or sanitizer report; every accepted target is finite and within the accepted magnitude (the
// bound of FORMATS.md "Targets file"); a rejection names a reason in a bounded message.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "landsite/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace landsite;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const Expected<std::vector<Vec2>> targets = parse_targets(text);
  if (!targets) {
    fuzz::check_error(targets.error());
    return 0;
  }
  FUZZ_CHECK(!targets->empty());
  for (const Vec2 t : *targets) {
    FUZZ_CHECK(std::isfinite(t.x) && std::isfinite(t.y));
    FUZZ_CHECK(std::abs(t.x) <= 1e75 && std::abs(t.y) <= 1e75);
  }
  return 0;
}
