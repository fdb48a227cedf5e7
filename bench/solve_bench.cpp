// Whole solves with method "sweep" (the exact nearest safe point at each of N even headings) on
// the bundled paper map (examples/paper_map.json): at its own target, and over 1000 random targets
// in the region (fixed seed). The Planner is set up once (index, workspaces), as a caller solving
// many targets does. Before timing, every answer is checked: a returned pose must pass verify with
// the true rotation, lie in the region and have the stated offset.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"

namespace landsite {
namespace {

// The bundled example, read through the scenario loader as the command line reads it.
Expected<LoadedScenario> paper_map() {
  return load_scenario(std::filesystem::path(LANDSITE_SOURCE_DIR) / "examples" / "paper_map.json");
}

// Empty when the result is consistent: a pose passes verify, lies in the region and has the
// offset it claims; no pose means status no_solution.
std::string check(const Scenario& s, const SolveResult& r) {
  if (!r.pose)
    return r.status == Status::kNoSolution ? "" : "no pose but status is not no_solution";
  if (r.status != Status::kFeasible) return "a sweep pose must be 'feasible'";
  const VerifyReport v = verify(s, *r.pose);
  if (!v.safe) return "the returned pose overlaps a hazard";
  if (!v.in_region) return "the returned pose is outside the region";
  if (std::abs(weighted_offset(s.weights, r.pose->t, r.target) - r.offset) > 1e-12) {
    return "the offset does not match the pose";
  }
  if (r.clearance < 0.0) return "negative clearance";
  return "";
}

SolveSettings sweep_settings(benchmark::State& state) {
  SolveSettings settings;
  settings.method = Method::kSweep;
  settings.headings = static_cast<int>(state.range(0));
  return settings;
}

void BM_SweepPaperMapTarget(benchmark::State& state) {
  const auto loaded = paper_map();
  if (!loaded || !loaded->scenario.target) {
    state.SkipWithError(loaded ? "the paper map has no target" : loaded.error().message().c_str());
    return;
  }
  const Scenario& s = loaded->scenario;
  Planner planner(s);
  const SolveSettings settings = sweep_settings(state);
  const SolveResult first = planner.solve(*s.target, settings);
  if (const std::string e = check(s, first); !e.empty() || !first.pose) {
    state.SkipWithError(e.empty() ? "no safe pose at the paper map's target" : e.c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(planner.solve(*s.target, settings));
  state.counters["offset"] = first.offset;
  state.counters["theta_deg"] = first.pose->theta * 180.0 / kPi;
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SweepPaperMapTarget)->Arg(360)->Arg(36)->Unit(benchmark::kMicrosecond);

void BM_SweepPaperMapRandomTargets(benchmark::State& state) {
  const auto loaded = paper_map();
  if (!loaded) {
    state.SkipWithError(loaded.error().message().c_str());
    return;
  }
  const Scenario& s = loaded->scenario;
  Planner planner(s);
  const SolveSettings settings = sweep_settings(state);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> x(s.region.min.x, s.region.max.x);
  std::uniform_real_distribution<double> y(s.region.min.y, s.region.max.y);
  std::vector<Vec2> targets(1000);
  for (Vec2& t : targets) t = {x(rng), y(rng)};
  int found = 0;
  for (Vec2 t : targets) {
    const SolveResult r = planner.solve(t, settings);
    if (const std::string e = check(s, r); !e.empty()) {
      state.SkipWithError(e.c_str());
      return;
    }
    found += r.pose ? 1 : 0;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.solve(targets[i++ % targets.size()], settings));
  }
  state.counters["with_pose_pct"] = 100.0 * found / static_cast<double>(targets.size());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SweepPaperMapRandomTargets)
    ->Arg(360)
    ->Arg(36)
    ->Iterations(1000)  // each target once
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace landsite
