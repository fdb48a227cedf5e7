// The paper's MIQP: one node QP, whole fine and coarse solves on paper_map (18 reference
// angles), and the Monte Carlo of Sec. IV.C (1000 uniform random targets, fixed seed) for the
// faithful mode and each beyond-the-paper switch (docs/miqp.md). Every benchmark checks its
// answer before it times anything.
//
//   landsite_bench --benchmark_filter=Miqp
//   landsite_bench --benchmark_filter=MiqpMonteCarlo   (the figures of docs/miqp.md)

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "core/hazard_index.hpp"
#include "landsite/io.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "miqp/branch_and_bound.hpp"
#include "miqp/formulation.hpp"
#include "miqp/miqp_solver.hpp"
#include "miqp/node_qp.hpp"

namespace landsite {
namespace {

const Scenario& paper_map() {
  static const Scenario s = [] {
    auto loaded = load_scenario(std::string(LANDSITE_SOURCE_DIR) + "/examples/paper_map.json");
    if (!loaded) std::abort();
    return loaded->scenario;
  }();
  return s;
}

std::vector<Vec2> random_targets(const Scenario& s, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<> ux(s.region.min.x, s.region.max.x);
  std::uniform_real_distribution<> uy(s.region.min.y, s.region.max.y);
  std::vector<Vec2> out;
  for (int i = 0; i < count; ++i) {
    const double x = ux(rng);
    out.push_back({x, uy(rng)});
  }
  return out;
}

// One node QP of the fine B&B on paper_map: a parent node (the root plus the first direction
// of the first levels) and a child whose new row the parent's solution violates, warm-started
// from the parent as Alg. 3 does. The view is built by hand from the instance.
void BM_MiqpNodeQp(benchmark::State& state) {
  const Scenario& s = paper_map();
  const MiqpGeometry g = preprocess(s);
  std::vector<std::uint32_t> hazards(s.hazards.size());
  for (std::uint32_t k = 0; k < hazards.size(); ++k) hazards[k] = k;
  FormulationOptions o;
  o.search_set = SearchSet::kFine;
  o.big_m = o.upper_bound = s.d_sr();
  o.position_box = s.region;
  o.target = {6.0, 8.5};
  MiqpInstance inst;
  build_instance(g, o, hazards, inst);
  // Row bounds with the chosen binaries active; find a child whose new row cuts the parent.
  std::vector<Vec3> a;
  std::vector<double> lo, hi;
  for (const MiqpRow& r : inst.rows) {
    a.push_back(r.a);
    lo.push_back(r.l - inst.big_m * inst.tau);
    hi.push_back(r.u + inst.big_m * inst.tau);
  }
  std::vector<std::uint32_t> rows(inst.rows.size());
  for (std::uint32_t r = 0; r < rows.size(); ++r) rows[r] = r;
  QpView view;
  view.weights = s.weights;
  view.target = o.target;
  view.lo_box = inst.lo;
  view.hi_box = inst.hi;
  view.a = a.data();
  view.lo = lo.data();
  view.hi = hi.data();
  view.rows = rows;
  view.tol = 1e-11 * s.d_sr();
  QpSolution parent = solve_node_qp(view, {o.target.x, o.target.y, 0.0}, {});
  std::uint32_t child_row = 0;
  bool found = false;
  for (std::uint32_t d = 0; d < inst.levels.size() && !found; ++d) {
    const MiqpPair& p = inst.pairs[inst.levels[d]];
    const MiqpBinary& b = inst.binaries[inst.lateral[p.binary_begin]];
    const std::uint32_t r = b.row_begin;
    const double active_lo = inst.rows[r].l + inst.big_m * (1.0 - inst.tau);
    if (dot(a[r], parent.z) >= active_lo) {  // already satisfied: becomes part of the parent
      lo[r] = active_lo;
      hi[r] = inst.rows[r].u + inst.big_m * (1.0 + inst.tau);
      continue;
    }
    child_row = r;
    found = true;
  }
  if (!found) {
    state.SkipWithError("no violated child row");
    return;
  }
  parent = solve_node_qp(view, parent.z, parent.working);
  lo[child_row] = inst.rows[child_row].l + inst.big_m * (1.0 - inst.tau);
  hi[child_row] = inst.rows[child_row].u + inst.big_m * (1.0 + inst.tau);
  // Check: the warm child equals the cold child.
  const QpSolution warm = solve_node_qp(view, parent.z, parent.working);
  const QpSolution cold = solve_node_qp(view, {o.target.x, o.target.y, 0.0}, {});
  if (warm.status != cold.status || std::abs(warm.cost - cold.cost) > 1e-9 * (1 + cold.cost)) {
    state.SkipWithError("warm and cold child solves disagree");
    return;
  }
  for (auto _ : state) {
    QpSolution r = solve_node_qp(view, parent.z, parent.working);
    benchmark::DoNotOptimize(r);
  }
  state.counters["rows"] = static_cast<double>(rows.size());
  state.counters["iterations"] = warm.iterations;
}
BENCHMARK(BM_MiqpNodeQp);

SolveSettings method_settings(Method m) {
  SolveSettings st;
  st.method = m;
  return st;
}

// A whole solve (18 reference angles) at targets cycling through a fixed random set; the
// answer is verified before timing.
void BM_MiqpSolve(benchmark::State& state) {
  const Scenario& s = paper_map();
  const Method m = state.range(0) == 0 ? Method::kFine : Method::kCoarse;
  const SolveSettings st = method_settings(m);
  Planner planner(s);
  const std::vector<Vec2> targets = random_targets(s, 64, 7);
  for (Vec2 t : targets) {
    const SolveResult r = planner.solve(t, st);
    if (r.pose && !verify(s, *r.pose).safe) {
      state.SkipWithError("unsafe pose");
      return;
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    SolveResult r = planner.solve(targets[i++ % targets.size()], st);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(m == Method::kFine ? "fine" : "coarse");
}
BENCHMARK(BM_MiqpSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Sec. IV.C: 1000 uniform random targets (seed 2021), every one solved once; the counters are
// the figures of docs/miqp.md. Variant: 0 faithful, 1 --axes complete, 2 --prune,
// 3 --constraint-form vertex, 4 all three.
void BM_MiqpMonteCarlo(benchmark::State& state) {
  const Scenario& s = paper_map();
  SolveSettings st = method_settings(state.range(0) == 0 ? Method::kFine : Method::kCoarse);
  const int variant = static_cast<int>(state.range(1));
  st.miqp.complete_axes = variant == 1 || variant == 4;
  st.miqp.prune = variant == 2 || variant == 4;
  st.miqp.vertex_form = variant == 3 || variant == 4;
  Planner planner(s);
  const std::vector<Vec2> targets = random_targets(s, 1000, 2021);
  double sum_pct = 0.0;
  double max_pct = 0.0;
  int failures = 0;
  int unsafe = 0;
  int repaired = 0;
  std::vector<double> times;
  for (auto _ : state) {
    sum_pct = max_pct = 0.0;
    failures = unsafe = repaired = 0;
    times.clear();
    for (Vec2 t : targets) {
      const SolveResult r = planner.solve(t, st);
      times.push_back(r.time_ms);
      if (!r.pose) {
        ++failures;
        continue;
      }
      if (!verify(s, *r.pose).safe) ++unsafe;
      sum_pct += r.offset_pct;
      max_pct = std::max(max_pct, r.offset_pct);
      if (r.counter("repaired").value_or(0.0) > 0.0) ++repaired;
    }
  }
  if (unsafe > 0) {
    state.SkipWithError("unsafe pose returned");
    return;
  }
  std::sort(times.begin(), times.end());
  const int solved = static_cast<int>(targets.size()) - failures;
  state.counters["mean_pct"] = solved > 0 ? sum_pct / solved : 0.0;
  state.counters["max_pct"] = max_pct;
  state.counters["failures"] = failures;
  state.counters["repaired"] = repaired;
  state.counters["median_ms"] = times[times.size() / 2];
  state.counters["mean_ms"] = [&] {
    double t = 0.0;
    for (double v : times) t += v;
    return t / static_cast<double>(times.size());
  }();
  static const char* const kVariant[] = {"faithful", "complete-axes", "prune", "vertex", "all"};
  state.SetLabel(std::string(state.range(0) == 0 ? "fine " : "coarse ") + kVariant[variant]);
}
BENCHMARK(BM_MiqpMonteCarlo)
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace landsite
