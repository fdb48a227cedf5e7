// Scale: the certified solve (method exact) on power-law boulder fields of 10^2 to 10^5
// hazards (landsite_generate: N(>r) ~ r^-2.5, r in [0.1, 2], the paper's lander) at the fixed
// density of the 200 x 200 map with 12,000 hazards (0.3 hazards per unit area), so that the
// map grows with the count while the neighbourhood of a target stays alike: the time per target
// must follow the hazards near the target, not the map's size (docs/scale.md). A second series
// keeps the 200 x 200 map and raises the count, so the neighbourhood gets denser.
//
// Before timing, every target's answer is checked: status optimal (or infeasible, proven) with
// a bound within the tolerance, the pose passes verify, and for a few targets the result is
// identical without the spatial index. Counters: the CPU time of a solve per target (median,
// 90th percentile, maximum; the median also over the targets that are not safe themselves),
// the median wall time as the solver reports it, the search nodes, the CPU time of one full
// verify (the one part that scans the whole map), and the process's peak resident memory so
// far (run one benchmark alone, e.g. --benchmark_filter='BM_ExactScale/12000', to read it for
// that map).
//
// Machine of the figures in docs/scale.md: 2-core x86_64, Debian 12, GCC 12, Release.

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "landsite/generate.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "solve/reference_planner.hpp"

namespace landsite {
namespace {

constexpr double kDensity = 12000.0 / (200.0 * 200.0);

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// CPU time of this thread, ms: on a shared machine the wall time of a solve also counts the
// time other processes held the core.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

Scenario field(int count, double side) {
  BoulderFieldSettings g;
  g.count = count;
  g.region = {{0.0, 0.0}, {side, side}};
  g.seed = 20240501;
  return std::move(generate_boulder_field(g)).value().scenario;
}

std::string check(const Scenario& s, const SolveResult& r) {
  if (!r.pose) return r.status == Status::kInfeasible ? "" : "no pose and no proof";
  if (r.status != Status::kOptimal) return "not certified optimal";
  const VerifyReport v = verify(s, *r.pose);
  if (!v.safe || !v.in_region) return "the returned pose is not safe";
  if (!(r.bound <= r.offset) || r.offset - r.bound > 1e-6 * s.d_sr() * (1 + 1e-9)) {
    return "bad bound";
  }
  return "";
}

void run(benchmark::State& state, int count, double side) {
  const Scenario s = field(count, side);
  Planner planner(s);
  Planner scanning = make_scanning_planner(s);
  const SolveSettings settings;  // method exact by default
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(s.region.min.x, s.region.max.x);
  std::uniform_real_distribution<double> y(s.region.min.y, s.region.max.y);
  std::vector<Vec2> targets(300);
  for (Vec2& t : targets) t = {x(rng), y(rng)};
  std::vector<double> nodes;
  std::vector<char> blocked;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const SolveResult r = planner.solve(targets[i], settings);
    if (const std::string e = check(s, r); !e.empty()) {
      state.SkipWithError(e.c_str());
      return;
    }
    if (i < 4) {
      const SolveResult b = scanning.solve(targets[i], settings);
      if (b.offset != r.offset || b.bound != r.bound) {
        state.SkipWithError("different result without the spatial index");
        return;
      }
    }
    nodes.push_back(*r.counter("nodes"));
    blocked.push_back(r.offset > 0.0 ? 1 : 0);
  }
  std::vector<double> all;
  std::vector<double> cpu;
  std::vector<double> hard;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % targets.size();
    const double c0 = cpu_ms();
    const SolveResult r = planner.solve(targets[k], settings);
    cpu.push_back(cpu_ms() - c0);
    all.push_back(r.time_ms);
    if (blocked[k]) hard.push_back(cpu.back());
  }
  const double v0 = cpu_ms();
  for (int j = 0; j < 20; ++j) benchmark::DoNotOptimize(verify(s, Pose2{targets[j], 0.3}));
  const double verify_ms = (cpu_ms() - v0) / 20.0;
  state.counters["hazards"] = count;
  state.counters["wall_median_ms"] = percentile(all, 0.5);
  state.counters["median_ms"] = percentile(cpu, 0.5);
  state.counters["p90_ms"] = percentile(cpu, 0.9);
  state.counters["max_ms"] = percentile(cpu, 1.0);
  state.counters["blocked_median_ms"] = percentile(hard, 0.5);
  state.counters["blocked_pct"] =
      100.0 * static_cast<double>(std::count(blocked.begin(), blocked.end(), 1)) /
      static_cast<double>(blocked.size());
  state.counters["median_nodes"] = percentile(nodes, 0.5);
  state.counters["verify_ms"] = verify_ms;
  state.counters["peak_rss_MB"] = peak_rss_mb();
  state.SetItemsProcessed(state.iterations());
}

// Fixed density: the map grows with the count (200 x 200 at 12,000).
void BM_ExactScale(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  run(state, count, std::sqrt(count / kDensity));
}
BENCHMARK(BM_ExactScale)
    ->Arg(100)
    ->Arg(300)
    ->Arg(1000)
    ->Arg(3000)
    ->Arg(12000)
    ->Arg(30000)
    ->Arg(100000)
    ->Iterations(600)  // each target twice
    ->Unit(benchmark::kMillisecond);

// Fixed 200 x 200 map: more hazards near every target.
void BM_ExactScaleFixedMap(benchmark::State& state) {
  run(state, static_cast<int>(state.range(0)), 200.0);
}
BENCHMARK(BM_ExactScaleFixedMap)
    ->Arg(1000)
    ->Arg(3000)
    ->Arg(12000)
    ->Arg(24000)
    ->Iterations(600)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace landsite
