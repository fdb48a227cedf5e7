// Method "exact" (the certified optimum over every heading) on the bundled paper map: the
// paper's target, random targets (median per target, the figure of docs/scale.md; also robust,
// and the robust model solved as a plain map, docs/certificate.md 8.4), and its two
// kernels, the exact per-heading solve and the interval bound. Every answer is checked before
// anything is timed: each pose passes verify, each status is `optimal` with a bound within the
// tolerance, and the optimum is never worse than a dense sweep (720 exact headings). Also the tail
// over the 1000 Monte Carlo targets (intervals and time per target, p50 / p90 / p99 / max) and the
// large polygons of docs/scale.md.
//
// Machine of the figures in docs/: 2-core x86_64, Debian 12, GCC 12, Release.

#include <benchmark/benchmark.h>
#include <fmt/core.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/hazard_index.hpp"
#include "exact/heading_solver.hpp"
#include "experiments/trials.hpp"
#include "landsite/robust.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"

namespace landsite {
namespace {

// Reads examples/<name> (FORMATS.md "Scenario file") with nlohmann::json directly.
Scenario load_example(const std::string& name) {
  std::ifstream in(std::string(LANDSITE_SOURCE_DIR) + "/examples/" + name);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto vec = [](const nlohmann::json& p) {
    return Vec2{p[0].get<double>(), p[1].get<double>()};
  };
  const auto polygons = [&](const nlohmann::json& list) {
    std::vector<ConvexPolygon> out;
    for (const auto& poly : list) {
      std::vector<Vec2> pts;
      for (const auto& p : poly) pts.push_back(vec(p));
      out.push_back(std::move(ConvexPolygon::from_points(pts)).value());
    }
    return out;
  };
  Scenario s;
  s.region = {vec(j["region"]["min"]), vec(j["region"]["max"])};
  s.lander = polygons(j["lander"]);
  s.hazards = polygons(j["hazards"]);
  if (j.contains("target")) s.target = vec(j["target"]);
  return s;
}

// Empty when the certified result is consistent; checked against a dense sweep when asked.
std::string check(const Scenario& s, const SolveResult& r, Planner* sweep_with) {
  const double tol = 1e-6 * s.d_sr();
  if (!r.pose) return r.status == Status::kInfeasible ? "" : "no pose and no proof";
  if (r.status != Status::kOptimal) return "not certified optimal";
  const VerifyReport v = verify(s, *r.pose);
  if (!v.safe || !v.in_region) return "the returned pose is not safe";
  if (!(r.bound <= r.offset) || r.offset - r.bound > tol * (1 + 1e-9)) return "bad bound";
  if (sweep_with != nullptr) {
    SolveSettings dense;
    dense.method = Method::kSweep;
    dense.headings = 720;
    const SolveResult d = sweep_with->solve(r.target, dense);
    if (d.pose && (d.offset < r.offset - tol || d.offset < r.bound)) {
      return "a sweep heading beats the certified optimum";
    }
  }
  return "";
}

// CPU time of this thread, ms (on a shared machine the wall time also counts other processes).
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void BM_ExactPaperMapTarget(benchmark::State& state) {
  const Scenario s = load_example("paper_map.json");
  Planner planner(s);
  const SolveSettings settings;  // method exact by default
  const SolveResult first = planner.solve(*s.target, settings);
  if (const std::string e = check(s, first, &planner); !e.empty()) {
    state.SkipWithError(e.c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(planner.solve(*s.target, settings));
  state.counters["offset"] = first.offset;
  state.counters["nodes"] = *first.counter("nodes");
}
BENCHMARK(BM_ExactPaperMapTarget)->Unit(benchmark::kMicrosecond);

// The error bounds of docs/certificate.md 8.4: dispersion 0.2 x 0.1 at 30 degrees, heading
// error 2 degrees.
ErrorBounds bench_error_bounds() {
  ErrorBounds bounds;
  bounds.dispersion = {0.2, 0.1, 30.0 * kPi / 180.0};
  bounds.heading_error_rad = 2.0 * kPi / 180.0;
  return bounds;
}

// What BM_ExactPaperMapRandomTargets solves: the plain problem, the robust one, or the robust
// model (hazards grown by the ellipse polygon, pieces replaced by their rotation hulls) solved
// as a plain map, which prices the model apart from the solver's handling of it (8.4).
enum class RandomTargetsProblem { kPlain = 0, kRobust = 1, kRobustModelAsMap = 2 };

// Random targets over the whole region, each solved in turn; the counters give the median and
// the tail of the CPU time per target, and the median wall time that the solver reports.
// Argument: a RandomTargetsProblem. A robust pose is checked against the robust model.
void BM_ExactPaperMapRandomTargets(benchmark::State& state) {
  const auto problem = static_cast<RandomTargetsProblem>(state.range(0));
  const Scenario map = load_example("paper_map.json");
  const Scenario model = robust_scenario(map, bench_error_bounds());
  const Scenario& s = problem == RandomTargetsProblem::kRobustModelAsMap ? model : map;
  const Scenario& checked = problem == RandomTargetsProblem::kPlain ? map : model;
  Planner planner(s);
  Planner sweep_planner(checked);
  SolveSettings settings;
  if (problem == RandomTargetsProblem::kRobust) settings.error_bounds = bench_error_bounds();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> x(s.region.min.x, s.region.max.x);
  std::uniform_real_distribution<double> y(s.region.min.y, s.region.max.y);
  std::vector<Vec2> targets(400);
  for (Vec2& t : targets) t = {x(rng), y(rng)};
  std::vector<double> nodes;
  int blocked = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const SolveResult r = planner.solve(targets[i], settings);
    // The dense sweep costs ~100 times the certified solve: check a quarter of the targets.
    if (const std::string e = check(checked, r, i % 4 == 0 ? &sweep_planner : nullptr);
        !e.empty()) {
      state.SkipWithError(e.c_str());
      return;
    }
    nodes.push_back(*r.counter("nodes"));
    blocked += r.offset > 0.0 ? 1 : 0;
  }
  std::vector<double> ms;
  std::vector<double> wall;
  ms.reserve(100000);
  wall.reserve(100000);
  std::size_t i = 0;
  for (auto _ : state) {
    const double c0 = cpu_ms();
    const SolveResult r = planner.solve(targets[i++ % targets.size()], settings);
    ms.push_back(cpu_ms() - c0);
    wall.push_back(r.time_ms);
  }
  state.counters["wall_median_ms"] = percentile(wall, 0.5);
  state.counters["median_ms"] = percentile(ms, 0.5);
  state.counters["p90_ms"] = percentile(ms, 0.9);
  state.counters["max_ms"] = percentile(ms, 1.0);
  state.counters["median_nodes"] = percentile(nodes, 0.5);
  state.counters["blocked_pct"] = 100.0 * blocked / static_cast<double>(targets.size());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ExactPaperMapRandomTargets)
    ->Arg(static_cast<int>(RandomTargetsProblem::kPlain))
    ->Arg(static_cast<int>(RandomTargetsProblem::kRobust))
    ->Arg(static_cast<int>(RandomTargetsProblem::kRobustModelAsMap))
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);

void BM_ExactGridMapTarget(benchmark::State& state) {
  const Scenario s = load_example("grid_map.json");
  Planner planner(s);
  const SolveSettings settings;
  const SolveResult first = planner.solve(*s.target, settings);
  if (const std::string e = check(s, first, &planner); !e.empty()) {
    state.SkipWithError(e.c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(planner.solve(*s.target, settings));
  state.counters["nodes"] = *first.counter("nodes");
}
BENCHMARK(BM_ExactGridMapTarget)->Unit(benchmark::kMicrosecond);

// The two kernels of one branch-and-bound interval on the paper map near its target: building
// the obstacles at the middle heading, then the exact solve and the interval bound from them.
void BM_ExactIntervalKernels(benchmark::State& state) {
  const Scenario s = load_example("paper_map.json");
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  const Vec2 target = *s.target;
  const double half_width = std::ldexp(kPi / 4.0, -static_cast<int>(state.range(0)));
  // Checked: the bound never exceeds the exact answer at the middle heading.
  PreparedHeading prepared = solver.prepare(1.3, target, 1.0);
  const auto exact = prepared.solve(1.0);
  const auto bound = prepared.bound(half_width, 1.0);
  if (!exact || !bound || bound->distance > exact->distance) {
    state.SkipWithError("the interval bound is above the exact answer");
    return;
  }
  double theta = 1.3;
  for (auto _ : state) {
    theta += 1e-3;  // a fresh heading each time, as in the search
    PreparedHeading at_theta = solver.prepare(theta, target, 1.0);
    benchmark::DoNotOptimize(at_theta.solve(1.0));
    benchmark::DoNotOptimize(at_theta.bound(half_width, 1.0));
  }
  state.SetLabel("half-width pi/4 / 2^" + std::to_string(state.range(0)));
}
BENCHMARK(BM_ExactIntervalKernels)->Arg(0)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);

// The tail of the certified solve (docs/scale.md "Intervals per target on the Monte Carlo
// set"): the 1000 uniform targets of `landsite montecarlo` (seed 1) on the paper map, each solved
// once. Counters: p50 / p90 / p99 / max of the intervals (`nodes`) per target, a count that does
// not depend on the machine's load, and of the CPU time per target. Every answer is checked
// first: `optimal`, the bound within the tolerance, the pose through verify.
// LANDSITE_TAIL_CSV=FILE also writes one line per target (index, status, offset, bound, nodes,
// cpu ms, pose) so that two builds can be compared target by target; the histogram of
// docs/scale.md goes to stderr.
// Targets per power-of-two bin of intervals, as in docs/scale.md.
void print_histogram(const std::vector<double>& nodes) {
  std::vector<int> bins(16, 0);
  for (double n : nodes) {
    const int b = n <= 1 ? 0 : std::min(15, static_cast<int>(std::floor(std::log2(n))));
    ++bins[static_cast<std::size_t>(b)];
  }
  for (std::size_t b = 0; b < bins.size(); ++b) {
    if (bins[b] == 0) continue;
    const int lo = b == 0 ? 1 : 1 << b;
    const int hi = (2 << b) - 1;
    fmt::print(stderr, "{:>10} {:>5} {}\n",
               b == 0 ? std::string("1") : fmt::format("{}-{}", lo, hi), bins[b],
               std::string(static_cast<std::size_t>(bins[b] / 10), '#'));
  }
}

void BM_ExactMonteCarloTail(benchmark::State& state) {
  const Scenario s = load_example("paper_map.json");
  Planner planner(s);
  const SolveSettings settings;  // exact, tolerance 1e-6 D_sr
  const std::vector<Vec2> targets = experiments::uniform_targets(s.region, 1000, 1);
  std::vector<double> nodes;
  std::vector<double> ms;
  std::ofstream csv;
  if (const char* path = std::getenv("LANDSITE_TAIL_CSV")) csv.open(path);
  for (auto _ : state) {
    nodes.clear();
    ms.clear();
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const double c0 = cpu_ms();
      const SolveResult r = planner.solve(targets[i], settings);
      ms.push_back(cpu_ms() - c0);
      nodes.push_back(r.counter("nodes").value_or(0.0));
      const double tol = 1e-6 * s.d_sr();
      const bool ok = r.status == Status::kOptimal && r.pose && r.bound <= r.offset &&
                      r.offset - r.bound <= tol * (1 + 1e-9) && verify(s, *r.pose).safe &&
                      verify(s, *r.pose).in_region;
      if (!ok) {
        state.SkipWithError(fmt::format("target {}: not a verified optimum", i).c_str());
        return;
      }
      if (csv) {
        csv << fmt::format("{},{},{:.17g},{:.17g},{},{:.4f},{:.17g},{:.17g},{:.17g}\n", i,
                           to_string(r.status), r.offset, r.bound, nodes.back(), ms.back(),
                           r.pose->t.x, r.pose->t.y, r.pose->theta);
      }
    }
    if (csv) csv.close();
  }
  print_histogram(nodes);
  for (const auto& [name, q] : {std::pair{"p50", 0.5}, {"p90", 0.9}, {"p99", 0.99}, {"max", 1.0}}) {
    state.counters[std::string("nodes_") + name] = percentile(nodes, q);
    state.counters[std::string(name) + "_ms"] = percentile(ms, q);
  }
}
BENCHMARK(BM_ExactMonteCarloTail)->Iterations(1)->Unit(benchmark::kMillisecond);

ConvexPolygon regular_polygon(Vec2 centre, double radius, int sides) {
  std::vector<Vec2> pts;
  for (int i = 0; i < sides; ++i) {
    pts.push_back(centre + rotate(Vec2{radius, 0.0}, 2.0 * kPi * i / sides));
  }
  return *ConvexPolygon::from_points(pts);
}

// 0: the paper map plus a 10,000-gon hazard, at its own target; 1: the grid map with a lander
// that is one 2,000-gon.
void BM_ExactLargePolygon(benchmark::State& state) {
  Scenario s;
  if (state.range(0) == 0) {
    s = load_example("paper_map.json");
    s.hazards.push_back(regular_polygon({5.945, 7.852}, 0.614, 10000));
  } else {
    s = load_example("grid_map.json");
    s.lander = {regular_polygon({0.0, 0.0}, 0.9, 2000)};
  }
  Planner planner(s);
  SolveSettings settings;
  settings.time_limit_s = 60.0;
  SolveResult r;
  for (auto _ : state) {
    const double c0 = cpu_ms();
    r = planner.solve(*s.target, settings);
    state.counters["cpu_ms"] = cpu_ms() - c0;
  }
  if (r.pose && !verify(s, *r.pose).safe) state.SkipWithError("unsafe pose");
  state.counters["nodes"] = r.counter("nodes").value_or(0.0);
  state.counters["optimal"] = r.status == Status::kOptimal ? 1 : 0;
  state.counters["gap"] = r.pose ? r.offset - r.bound : kInf;
  state.SetLabel(state.range(0) == 0 ? "10,000-gon hazard" : "2,000-gon lander");
}
BENCHMARK(BM_ExactLargePolygon)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace landsite
