#include "experiments/trials.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace landsite::experiments {

std::vector<Vec2> uniform_targets(const Box2& region, std::size_t count, std::uint64_t seed) {
  UniformRng rng(seed);
  const Vec2 size = region.size();
  std::vector<Vec2> targets;
  targets.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Two statements: the order of the two draws must not be left to the compiler.
    const double x = region.min.x + rng.next() * size.x;
    const double y = region.min.y + rng.next() * size.y;
    targets.push_back({x, y});
  }
  return targets;
}

std::size_t TrialGrid::index_of(Method method) const noexcept {
  return static_cast<std::size_t>(std::find(methods.begin(), methods.end(), method) -
                                  methods.begin());
}

Expected<std::vector<Method>> parse_method_list(std::string_view text) {
  std::vector<Method> methods;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string_view name = text.substr(start, comma - start);
    while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    const auto method = parse_method(name);
    if (!method) {
      return make_error(ErrorCode::kUsage, std::string(name),
                        "unknown method (" + method_names() + ")");
    }
    if (std::find(methods.begin(), methods.end(), *method) != methods.end()) {
      return make_error(ErrorCode::kUsage, std::string(name), "method named twice");
    }
    methods.push_back(*method);
    start = comma + 1;
  }
  if (methods.empty()) return make_error(ErrorCode::kUsage, "", "no method given");
  return methods;
}

Expected<std::uint64_t> parse_seed(std::string_view text) {
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    return make_error(ErrorCode::kUsage, std::string(text),
                      "is not a seed (a whole number from 0 to 18446744073709551615)");
  }
  return seed;
}

unsigned default_jobs() noexcept { return std::max(1U, std::thread::hardware_concurrency()); }

Expected<TrialGrid> run_trials(const Scenario& scenario, std::vector<Vec2> targets,
                               std::span<const Method> methods, const SolveSettings& settings,
                               unsigned jobs, const ProgressFn& progress) {
  if (jobs == 0) return make_error(ErrorCode::kUsage, "jobs", "must be at least 1");
  // No more threads than trials: a thread without a trial would build its Planner for nothing.
  const std::size_t threads = std::min<std::size_t>(jobs, std::max<std::size_t>(targets.size(), 1));
  std::vector<std::optional<Planner>> planners(threads);
  return run_trials(planners, scenario, std::move(targets), methods, settings, progress);
}

Expected<TrialGrid> run_trials(std::span<std::optional<Planner>> planners, const Scenario& scenario,
                               std::vector<Vec2> targets, std::span<const Method> methods,
                               const SolveSettings& settings, const ProgressFn& progress) {
  if (methods.empty()) return make_error(ErrorCode::kUsage, "methods", "no method given");
  if (planners.empty()) return make_error(ErrorCode::kUsage, "jobs", "must be at least 1");
  TrialGrid grid;
  grid.targets = std::move(targets);
  grid.methods.assign(methods.begin(), methods.end());
  const std::size_t n = grid.targets.size();
  const std::size_t m = grid.methods.size();
  grid.results.resize(n * m);
  const auto threads = static_cast<unsigned>(planners.size());

  // Each method gets the options it honours (the caller checked that each is used by one).
  std::vector<SolveSettings> per_method;
  for (std::size_t k = 0; k < m; ++k) per_method.push_back(settings_for(settings, grid.methods[k]));

  // Work is handed out one trial at a time (trials differ a lot in cost: a target inside a large
  // hazard takes the MIQP many more nodes); each result goes into its own slot.
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::condition_variable finished;
  std::string failure;
  unsigned running = threads;

  const auto worker = [&](unsigned slot) {
    try {
      for (;;) {
        if (failed.load(std::memory_order_relaxed)) break;
        const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
        if (i >= n) break;
        // Built on the first trial only: a thread left without work builds nothing.
        if (!planners[slot]) planners[slot].emplace(scenario);
        Planner& planner = *planners[slot];
        for (std::size_t k = 0; k < m; ++k) {
          grid.results[i * m + k] = planner.solve(grid.targets[i], per_method[k]);
        }
        done.fetch_add(1, std::memory_order_relaxed);
      }
    } catch (const std::exception& e) {
      const std::lock_guard lock(mutex);
      failed = true;
      if (failure.empty()) failure = e.what();
    }
    const std::lock_guard lock(mutex);
    --running;
    finished.notify_all();
  };

  std::vector<std::thread> pool;
  pool.reserve(threads);
  try {
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker, t);
  } catch (const std::exception& e) {
    // Could not start every thread: let the started ones finish the work, report nothing lost.
    const std::lock_guard lock(mutex);
    running -= threads - static_cast<unsigned>(pool.size());
    if (pool.empty())
      return make_error(ErrorCode::kIo, "jobs", std::string("cannot start a thread: ") + e.what());
  }
  {
    std::unique_lock lock(mutex);
    while (running > 0) {
      finished.wait_for(lock, std::chrono::milliseconds(100));
      if (progress && running > 0) {
        lock.unlock();
        progress(done.load(std::memory_order_relaxed), n);
        lock.lock();
      }
    }
  }
  for (std::thread& t : pool) t.join();
  if (failed) return make_error(ErrorCode::kIo, "", "a trial could not run: " + failure);
  if (progress) progress(n, n);
  return grid;
}

}  // namespace landsite::experiments
