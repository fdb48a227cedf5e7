#pragma once
// Planners of one scenario lent to one request at a time (a Planner is not thread-safe), for a
// front end whose threads are not its own (the server's HTTP workers; docs/design.md "Front
// ends"). The pool grows to the number of requests that ran at once, so each thread ends up
// with its own Planner; they go with the scenario they were built for.

#include <memory>
#include <mutex>
#include <vector>

#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::frontend {

class PlannerPool {
 public:
  /// `scenario` must outlive the pool.
  explicit PlannerPool(const Scenario& scenario) : scenario_(scenario) {}

  /// An idle planner, or a new one (set up outside the lock: it indexes the hazards).
  std::unique_ptr<Planner> acquire() {
    {
      const std::lock_guard lock(mutex_);
      if (!idle_.empty()) {
        auto planner = std::move(idle_.back());
        idle_.pop_back();
        return planner;
      }
    }
    return std::make_unique<Planner>(scenario_);
  }

  void release(std::unique_ptr<Planner> planner) {
    const std::lock_guard lock(mutex_);
    idle_.push_back(std::move(planner));
  }

 private:
  const Scenario& scenario_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Planner>> idle_;
};

}  // namespace landsite::frontend
