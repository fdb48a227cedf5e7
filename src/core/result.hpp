#pragma once
// Filling a SolveResult the same way for every method: the pose goes through verify, and only a
// pose that passed it is stored (docs/design.md "Invariants": no pose leaves the library as safe
// unless it passed).

#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/verify.hpp"

namespace landsite {

/// theta wrapped into (-pi, pi].
double wrap_angle(double theta_rad) noexcept;

/// Runs verify on `pose`; when it is safe and in the region, stores the pose (theta wrapped),
/// offset, offset_pct and clearance in `result` and returns true. Otherwise leaves `result`
/// unchanged and returns false.
bool accept_if_verified(SolveResult& result, const Scenario& scenario, const Pose2& pose);

}  // namespace landsite
