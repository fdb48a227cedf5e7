#pragma once
// The statistics behind the public probability functions (landsite/robust.hpp), for the
// robust layer, the experiments and the tests: not part of the public API.

#include <cstdint>

#include "landsite/robust.hpp"

namespace landsite {

/// Phi^-1(p), p in (0, 1): Acklam's rational approximation refined by one Halley step on
/// erfc (relative error near 1e-15).
double normal_quantile(double p) noexcept;

/// The 95 % Wilson score interval of `safe` successes in `samples` trials.
Assessment wilson_interval(std::uint64_t safe, std::uint64_t samples) noexcept;

}  // namespace landsite
