#pragma once
// The deadline of a long geometry kernel, kept by its caller (the exact solver's work meter,
// docs/certificate.md section 4, "Time limit"): the kernel charges its work before each step and
// stops, its answer then proving nothing, once a charge says so. An interface, so that the
// geometry layer needs nothing of the caller's clock.

#include <cstdint>

namespace landsite {

class WorkBudget {
 public:
  /// Charges `units` of work about to be done; true when the kernel must stop.
  virtual bool charge(std::int64_t units) noexcept = 0;

 protected:
  WorkBudget() = default;
  WorkBudget(const WorkBudget&) = default;
  WorkBudget& operator=(const WorkBudget&) = default;
  ~WorkBudget() = default;
};

}  // namespace landsite
