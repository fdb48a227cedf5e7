#pragma once
// What the Planner hands every solver besides the target and the settings (docs/design.md
// "The option layer"): one deadline, computed once per solve, and the keep-outs that F must
// stay outside (ranked alternatives are found as the method's answer with more obstacles).

#include <algorithm>
#include <chrono>
#include <cstdint>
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
  /// A deadline that passes at a reading of passed() instead of a time: the first `readings`
  /// readings answer false, every later one true (`readings` is the caller's and counts down).
  /// Tests of code that reads passed() use it to stop a search after a counted amount of work,
  /// whatever the machine's speed; at() is then no limit, so code that compares at() with the
  /// clock itself (miqp, circle) does not see it.
  static Deadline after_readings(std::int64_t& readings) noexcept {
    Deadline d;
    d.readings_ = &readings;
    return d;
  }
  /// The same deadline `reserve` earlier (time to keep for work that must follow the stopped
  /// search, such as the final verify); a deadline of readings or none is unchanged.
  [[nodiscard]] Deadline earlier_by(Clock::duration reserve) const noexcept {
    Deadline d = *this;
    if (readings_ == nullptr && at_ != Clock::time_point::max() && reserve > Clock::duration{}) {
      d.at_ = at_ - std::min(reserve, at_.time_since_epoch());
    }
    return d;
  }
  [[nodiscard]] bool passed() const noexcept {
    if (readings_ != nullptr) return (*readings_)-- <= 0;
    return Clock::now() > at_;
  }
  [[nodiscard]] Clock::time_point at() const noexcept { return at_; }
  /// True for a deadline of time, false for none or one of readings.
  [[nodiscard]] bool timed() const noexcept {
    return readings_ == nullptr && at_ != Clock::time_point::max();
  }

 private:
  Clock::time_point at_ = Clock::time_point::max();
  std::int64_t* readings_ = nullptr;
};

/// The time to keep for a step that must follow a stopped search (a final verify), from the
/// step's measured durations: the largest recent one, an older one counting for less with each
/// new measurement (a verify costs what the hazards near its pose cost, and varies).
inline Deadline::Clock::duration updated_reserve(Deadline::Clock::duration reserve,
                                                 Deadline::Clock::duration measured) noexcept {
  return std::max(measured, reserve - reserve / 4);
}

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
