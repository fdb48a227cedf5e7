#pragma once
// What the Planner hands every solver besides the target and the settings (docs/design.md
// "The option layer"): one deadline, computed once per solve, and the keep-outs that F must
// stay outside (ranked alternatives are found as the method's answer with more obstacles).

#include <chrono>
#include <span>

#include "landsite/geometry.hpp"

namespace landsite {

/// A point in time after which a search stops and returns the best it has.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// No deadline.
  Deadline() = default;
  /// `seconds` after `start`; limits beyond a year are no limit (and would overflow the
  /// clock's representation).
  static Deadline after(double seconds, Clock::time_point start = Clock::now()) noexcept {
    Deadline d;
    if (seconds < 3.2e7) {
      d.at_ = start + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(seconds > 0.0 ? seconds : 0.0));
    }
    return d;
  }
  [[nodiscard]] bool passed() const noexcept { return Clock::now() > at_; }
  [[nodiscard]] Clock::time_point at() const noexcept { return at_; }

 private:
  Clock::time_point at_ = Clock::time_point::max();
};

/// F must keep at least `radius` from `centre`: the keep-out about a pose already ranked.
/// `polygon` is the regular kKeepOutSides-gon circumscribing that disc, the configuration-
/// space obstacle of the exact solvers (every point outside its interior is at least `radius`
/// from the centre; it excludes at most radius (1 / cos(pi / 64) - 1) < 0.0013 radius more).
struct KeepOut {
  static constexpr int kKeepOutSides = 64;
  Vec2 centre;
  double radius = 0.0;
  ConvexPolygon polygon;
};

/// Read by a solver during one solve.
struct SolveContext {
  Deadline deadline;
  std::span<const KeepOut> keep_outs;  ///< empty for a plain solve
};

}  // namespace landsite
