#pragma once
// The deadline inside the exact layer's long loops (docs/certificate.md section 4, "Time
// limit"). One per-heading solve on a large map or against a polygon of thousands of vertices
// builds, erodes and scans tens of thousands of edges and candidates; reading the clock between
// intervals or headings only let such a solve run tens of milliseconds past a limit. The loops
// count their work in units of roughly equal cost (a few nanoseconds: an edge's candidates are
// a few units, a vertex of a Minkowski merge eight) and read the clock once per
// kWorkPerClockRead units, some 10-40 microseconds of work against 25 ns a reading, so the
// reading costs nothing measurable. A step that runs without readings (a kernel over a polygon
// of thousands of vertices: a merge, a hull) is charged before it starts, and is not started
// when, at the time per unit measured so far, it would end past the deadline.

#include <chrono>
#include <cstdint>

#include "core/solve_context.hpp"
#include "geometry/work_budget.hpp"

namespace landsite {

// The geometry kernels that run long (the erosion by clipping) charge it as their WorkBudget;
// final, so that the solver's own calls are not virtual.
class WorkMeter final : public WorkBudget {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::int64_t kWorkPerClockRead = 4096;

  /// Starts counting against `deadline`: no work done, not expired. The time per unit measured
  /// in earlier runs is kept (the first long step of a run is predicted with it).
  void start(const Deadline& deadline) noexcept {
    deadline_ = deadline;
    work_ = 0;
    next_read_ = kWorkPerClockRead;
    expired_ = false;
    started_ = deadline.timed() ? Clock::now() : Clock::time_point{};
  }

  /// Charges `units` of work that is about to be done. Reads the clock when a reading's worth
  /// has been done since the last reading, or at once before a step of a reading's worth or
  /// more (which then must end by the deadline at the measured pace). True once the deadline
  /// has passed, or would pass during that step, and from then on: the loop stops, and what it
  /// was computing proves nothing.
  bool charge(std::int64_t units) noexcept override {
    if (expired_) return true;
    const std::int64_t done = work_;
    work_ += units;
    if (units >= kWorkPerClockRead) return read(done, units);
    if (work_ >= next_read_) return read(done, 0);
    return false;
  }

  [[nodiscard]] bool expired() const noexcept { return expired_; }
  /// Units counted since start() (for tests that count work instead of time).
  [[nodiscard]] std::int64_t work() const noexcept { return work_; }

 private:
  bool read(std::int64_t done, std::int64_t ahead) noexcept {
    next_read_ = work_ + kWorkPerClockRead;
    if (!deadline_.timed()) return expired_ = deadline_.passed();
    const Clock::time_point now = Clock::now();
    // The pace of this run so far (it includes the few steps that are not counted, so it errs
    // on the slow side), twice over: a long step's own pace varies with its kind and memory.
    if (done >= kWorkPerClockRead) {
      ns_per_unit_ = std::chrono::duration<double, std::nano>(now - started_).count() /
                     static_cast<double>(done);
    }
    const auto step = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double, std::nano>(2.0 * ns_per_unit_ * static_cast<double>(ahead)));
    expired_ = now + step > deadline_.at();
    return expired_;
  }

  Deadline deadline_;
  std::int64_t work_ = 0;
  std::int64_t next_read_ = kWorkPerClockRead;
  bool expired_ = false;
  Clock::time_point started_{};
  double ns_per_unit_ = 0.0;  // measured pace; 0 until a run has done a reading's worth
};

}  // namespace landsite
