// The worker pool (parallel.hpp).

#include "core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace landsite {
namespace {

// What the workers share: the next item, the count of those done, and the first failure.
class ItemQueue {
 public:
  explicit ItemQueue(std::size_t count) : count_(count) {}

  // Runs items until none is left or one failed.
  void drain(std::size_t worker,
             const std::function<void(std::size_t worker, std::size_t item)>& work) {
    try {
      for (;;) {
        if (failed_.load(std::memory_order_relaxed)) break;
        const std::size_t item = next_.fetch_add(1, std::memory_order_relaxed);
        if (item >= count_) break;
        work(worker, item);
        done_.fetch_add(1, std::memory_order_relaxed);
      }
    } catch (...) {
      const std::lock_guard lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
      failed_ = true;
    }
    const std::lock_guard lock(mutex_);
    ++stopped_;
    stopped_changed_.notify_all();
  }

  // Reports progress until `workers` workers have stopped.
  void report_until_stopped(std::size_t workers, const ParallelProgress& progress) {
    std::unique_lock lock(mutex_);
    while (stopped_ < workers) {
      stopped_changed_.wait_for(lock, std::chrono::milliseconds(100));
      if (stopped_ < workers) {
        lock.unlock();
        progress(done_.load(std::memory_order_relaxed), count_);
        lock.lock();
      }
    }
  }

  void rethrow_failure() const {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  std::size_t count_;
  std::atomic<std::size_t> next_{0};
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> failed_{false};
  std::mutex mutex_;
  std::condition_variable stopped_changed_;
  std::size_t stopped_ = 0;
  std::exception_ptr failure_;
};

}  // namespace

void parallel_for(std::size_t count, std::size_t workers,
                  const std::function<void(std::size_t worker, std::size_t item)>& work,
                  const ParallelProgress& progress) {
  workers = std::clamp<std::size_t>(workers, 1, std::max<std::size_t>(count, 1));
  ItemQueue queue(count);
  const std::size_t first_thread = progress ? 0 : 1;  // worker 0 is the caller without progress
  std::vector<std::thread> threads;
  threads.reserve(workers - first_thread);
  try {
    for (std::size_t w = first_thread; w < workers; ++w) {
      threads.emplace_back([&queue, &work, w] { queue.drain(w, work); });
    }
  } catch (const std::system_error&) {
    // Out of threads: the started ones, and the caller if none started, do every item.
  }
  if (!progress || threads.empty()) {
    queue.drain(0, work);
  } else {
    queue.report_until_stopped(threads.size(), progress);
  }
  for (std::thread& t : threads) t.join();
  queue.rethrow_failure();
  if (progress) progress(count, count);
}

}  // namespace landsite
