#include "experiments/trials.hpp"

#include <algorithm>
#include <charconv>
#include <exception>
#include <thread>

#include "core/parallel.hpp"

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
  PlannerSet planners(scenario,
                      std::min<std::size_t>(jobs, std::max<std::size_t>(targets.size(), 1)));
  return run_trials(planners, std::move(targets), methods, settings, progress);
}

Expected<TrialGrid> run_trials(PlannerSet& planners, std::vector<Vec2> targets,
                               std::span<const Method> methods, const SolveSettings& settings,
                               const ProgressFn& progress) {
  if (methods.empty()) return make_error(ErrorCode::kUsage, "methods", "no method given");
  TrialGrid grid;
  grid.targets = std::move(targets);
  grid.methods.assign(methods.begin(), methods.end());
  const std::size_t m = grid.methods.size();
  grid.results.resize(grid.targets.size() * m);
  // Each method gets the options it honours (the caller checked that each is used by one).
  std::vector<SolveSettings> per_method;
  for (std::size_t k = 0; k < m; ++k) per_method.push_back(settings_for(settings, grid.methods[k]));
  // A trial is one target by every method (trials differ a lot in cost: a target inside a large
  // hazard takes the MIQP many more nodes); each result goes into its own slot.
  try {
    parallel_for(
        grid.targets.size(), planners.size(),
        [&](std::size_t worker, std::size_t i) {
          Planner& planner = planners.at(worker);
          for (std::size_t k = 0; k < m; ++k) {
            grid.results[i * m + k] = solve_record(planner, grid.targets[i], per_method[k]);
          }
        },
        progress);
  } catch (const std::exception& e) {
    return make_error(ErrorCode::kIo, "", std::string("a trial could not run: ") + e.what());
  }
  return grid;
}

}  // namespace landsite::experiments
