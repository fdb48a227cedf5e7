// Whole solves with method "sweep" (the exact nearest safe point at each of N even headings) on
// the bundled paper map: at its own target, and over 1000 random targets in the region (fixed
// seed). The Planner is set up once (index, workspaces), as a caller solving many targets does.
// Before timing, every answer is checked: a returned pose must pass verify with the true
// rotation, lie in the region and have the stated offset.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"

namespace landsite {
namespace {

// A copy of examples/paper_map.json (20 x 20 units, 14 hazards, four-legged lander).
Scenario paper_map() {
  const auto poly = [](std::vector<Vec2> pts) {
    return std::move(ConvexPolygon::from_points(pts)).value();
  };
  Scenario s;
  s.name = "paper-like map: 20 x 20 units, 14 hazards, four-legged lander";
  s.region = {{0, 0}, {20, 20}};
  s.lander = {
      poly({{-0.4, -0.4}, {0.4, -0.4}, {0.4, 0.4}, {-0.4, 0.4}}),
      poly({{0.3, 0.4}, {0.4, 0.3}, {0.875, 0.725}, {0.875, 0.875}, {0.725, 0.875}}),
      poly({{-0.725, 0.875}, {-0.875, 0.875}, {-0.875, 0.725}, {-0.4, 0.3}, {-0.3, 0.4}}),
      poly({{-0.3, -0.4}, {-0.4, -0.3}, {-0.875, -0.725}, {-0.875, -0.875}, {-0.725, -0.875}}),
      poly({{0.725, -0.875}, {0.875, -0.875}, {0.875, -0.725}, {0.4, -0.3}, {0.3, -0.4}}),
  };
  s.hazards = {
      poly({{0.5, 0.5}, {7.0, 0.8}, {6.2, 5.8}, {1.0, 6.5}}),
      poly({{8.2, 0.6}, {13.8, 1.2}, {12.9, 4.6}, {8.8, 4.0}}),
      poly({{15.0, 0.8}, {19.6, 1.5}, {19.2, 8.5}, {14.6, 6.9}}),
      poly({{0.6, 8.4}, {5.2, 7.8}, {6.0, 12.2}, {1.2, 13.0}}),
      poly({{12.2, 15.0}, {19.4, 14.2}, {19.6, 19.5}, {13.6, 19.3}}),
      poly({{11.5107, 9.391},
            {10.0435, 10.7502},
            {8.1328, 10.1592},
            {7.6893, 8.209},
            {9.1565, 6.8498},
            {11.0672, 7.4408}}),
      poly({{15.5189, 12.21},
            {13.4048, 12.2998},
            {12.666, 10.317},
            {14.3236, 9.0016},
            {16.0867, 10.1716}}),
      poly({{9.35, 15.9399}, {6.8601, 16.95}, {5.85, 14.4601}, {8.3399, 13.45}}),
      poly({{4.792, 17.3597},
            {3.8577, 18.6586},
            {2.2657, 18.4989},
            {1.608, 17.0403},
            {2.5423, 15.7414},
            {4.1343, 15.9011}}),
      poly({{11.8831, 18.8986},
            {10.0877, 19.4221},
            {8.7239, 18.5331},
            {9.6764, 17.4602},
            {11.6289, 17.6861}}),
      poly({{7.188, 6.7192},
            {6.6683, 7.1961},
            {6.0542, 6.8492},
            {6.1943, 6.1579},
            {6.8951, 6.0776}}),
      poly({{12.7, 12.6},
            {12.35, 13.2062},
            {11.65, 13.2062},
            {11.3, 12.6},
            {11.65, 11.9938},
            {12.35, 11.9938}}),
      poly({{18.4119, 12.3154}, {17.2846, 12.4119}, {17.1881, 11.2846}, {18.3154, 11.1881}}),
      poly({{5.2268, 14.6456},
            {4.6463, 14.5534},
            {4.5546, 13.9728},
            {5.0784, 13.7062},
            {5.4939, 14.122}}),
  };
  s.target = Vec2{6.0, 8.5};
  return s;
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
  const Scenario s = paper_map();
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
  const Scenario s = paper_map();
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
