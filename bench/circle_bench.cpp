// Method "circle" (the lander's enclosing circle, exact nearest safe centre): whole solves on
// the bundled paper and grid maps, on random boulder fields of 10^2 to 10^5 hazards at a fixed
// density (the cost must follow the hazards near the target, not the map's size), and the arc
// kernel with an elliptic norm. Every answer is checked before anything is timed: a returned
// pose must pass verify and the result must be the same without the spatial index.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "circle/circle_solver.hpp"
#include "circle/rounded_geometry.hpp"
#include "core/hazard_index.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"

namespace landsite {
namespace {

ConvexPolygon polygon(const std::vector<Vec2>& pts) {
  return std::move(ConvexPolygon::from_points(pts)).value();
}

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
      out.push_back(polygon(pts));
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

// A boulder field: `count` random convex hazards (hulls of 7 points in a disc of radius
// 0.2..1.0) in a square region sized for 0.25 hazards per unit area, with the paper's lander.
Scenario boulder_field(int count, unsigned seed) {
  const Scenario paper = load_example("paper_map.json");
  std::mt19937 rng(seed);
  const double side = std::sqrt(count / 0.25);
  std::uniform_real_distribution<double> coord(0.0, side);
  std::uniform_real_distribution<double> size(0.2, 1.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi);
  std::uniform_real_distribution<double> unit(0.3, 1.0);
  Scenario s;
  s.region = {{0.0, 0.0}, {side, side}};
  s.lander = paper.lander;
  s.hazards.reserve(count);
  for (int k = 0; k < count; ++k) {
    const Vec2 c{coord(rng), coord(rng)};
    const double r = size(rng);
    std::vector<Vec2> pts;
    for (int i = 0; i < 7; ++i) pts.push_back(c + rotate(Vec2{r * unit(rng), 0.0}, angle(rng)));
    s.hazards.push_back(polygon(convex_hull(pts)));
  }
  return s;
}

std::vector<Vec2> random_targets(const Box2& region, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(region.min.x, region.max.x);
  std::uniform_real_distribution<double> uy(region.min.y, region.max.y);
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) out.push_back({ux(rng), uy(rng)});
  return out;
}

// One scenario with its index and circle solver, set up once.
struct Rig {
  explicit Rig(Scenario sc)
      : s(std::move(sc)),
        index(s.hazards),
        scan_index(s.hazards, HazardIndex::Mode::kScan),
        solver({s, index}),
        scanning({s, scan_index}) {}
  Scenario s;
  HazardIndex index;
  HazardIndex scan_index;
  CircleSolver solver;
  CircleSolver scanning;
};

SolveSettings circle_settings() {
  SolveSettings st;
  st.method = Method::kCircle;
  return st;
}

// The checks before timing; a failure stops the benchmark with an error.
bool answers_check(Rig& rig, const std::vector<Vec2>& targets, std::size_t full_checks,
                   benchmark::State& state) {
  SolveSettings st = circle_settings();
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const SolveResult res = rig.solver.solve(targets[i], st);
    if (res.status == Status::kOptimal) {
      if (!res.pose || !verify(rig.s, *res.pose).safe) {
        state.SkipWithError("a returned pose failed verify");
        return false;
      }
    } else if (res.status != Status::kInfeasible) {
      state.SkipWithError("a circle solve ended without an answer");
      return false;
    }
    if (i < full_checks) {
      const SolveResult plain = rig.scanning.solve(targets[i], st);
      if (plain.status != res.status || (res.pose && plain.pose->t != res.pose->t)) {
        state.SkipWithError("results differ with and without the spatial index");
        return false;
      }
    }
  }
  return true;
}

void run_targets(Rig& rig, const std::vector<Vec2>& targets, benchmark::State& state) {
  const SolveSettings st = circle_settings();
  std::size_t i = 0;
  double near = 0.0;
  for (auto _ : state) {
    SolveResult res = rig.solver.solve(targets[i], st);
    benchmark::DoNotOptimize(res);
    near += res.counter("hazards_near").value_or(0.0);
    if (++i == targets.size()) i = 0;
  }
  state.counters["hazards_near"] =
      benchmark::Counter(near / static_cast<double>(state.iterations()));
  state.counters["hazards"] = static_cast<double>(rig.s.hazards.size());
}

void BM_CirclePaperMapRandomTargets(benchmark::State& state) {
  Rig rig(load_example("paper_map.json"));
  const auto targets = random_targets(rig.s.region, 1000, 42);
  if (!answers_check(rig, targets, targets.size(), state)) return;
  run_targets(rig, targets, state);
}
BENCHMARK(BM_CirclePaperMapRandomTargets)->Unit(benchmark::kMicrosecond);

void BM_CircleGridMapTarget(benchmark::State& state) {
  Rig rig(load_example("grid_map.json"));
  const std::vector<Vec2> targets = {*rig.s.target};
  if (!answers_check(rig, targets, 1, state)) return;
  run_targets(rig, targets, state);
}
BENCHMARK(BM_CircleGridMapTarget)->Unit(benchmark::kMicrosecond);

// Time per target against the map's size at a fixed hazard density: flat if the solve follows
// the hazards near the target.
void BM_CircleBoulderField(benchmark::State& state) {
  static std::unique_ptr<Rig> rig;  // the largest field takes a while to build: keep the last
  static int built = -1;
  const int count = static_cast<int>(state.range(0));
  if (built != count) {
    rig = std::make_unique<Rig>(boulder_field(count, 7));
    built = count;
  }
  const auto targets = random_targets(rig->s.region, 500, 43);
  // The no-index reference scans every hazard; check it on a few targets only.
  if (!answers_check(*rig, targets, count <= 1000 ? 100 : 5, state)) return;
  run_targets(*rig, targets, state);
}
BENCHMARK(BM_CircleBoulderField)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

// The same without verify and the clearance report (each scans or queries the whole map on its
// own terms): only the nearest-free-centre search, which should not grow with the map.
void BM_CircleBoulderFieldSearchOnly(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  Rig rig(boulder_field(count, 7));
  const auto targets = random_targets(rig.s.region, 500, 43);
  if (!answers_check(rig, targets, 0, state)) return;
  const double r = rig.s.lander_radius();
  std::size_t i = 0;
  for (auto _ : state) {
    auto found = rig.solver.nearest_centre(targets[i], r);
    benchmark::DoNotOptimize(found);
    if (++i == targets.size()) i = 0;
  }
  state.counters["hazards"] = static_cast<double>(count);
}
BENCHMARK(BM_CircleBoulderFieldSearchOnly)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

// The arc kernel with Q = diag(1, 5): the bracketed roots of rounded_geometry.hpp.
void BM_CircleArcMinima(benchmark::State& state) {
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> span(0.1, 3.0);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  struct Case {
    circle::Arc arc;
    Vec2 target;
  };
  std::vector<Case> cases;
  for (int i = 0; i < 1024; ++i) {
    const double a = angle(rng);
    const double b = a + span(rng);
    cases.push_back({{{0.0, 0.0}, {std::cos(a), std::sin(a)}, {std::cos(b), std::sin(b)}},
                     {coord(rng), coord(rng)}});
  }
  std::array<Vec2, circle::kMaxArcMinima> out;
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i];
    benchmark::DoNotOptimize(circle::arc_local_minima(c.arc, 1.0, {1.0, 5.0}, c.target, out));
    benchmark::DoNotOptimize(out);
    i = (i + 1) & 1023;
  }
}
BENCHMARK(BM_CircleArcMinima);

}  // namespace
}  // namespace landsite
