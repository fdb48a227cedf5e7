// The paper's MIQP: one node QP, whole fine and coarse solves on paper_map (18 reference
// angles), and the Monte Carlo of Sec. IV.C (1000 uniform random targets, fixed seed) for the
// faithful mode and each beyond-the-paper switch (docs/miqp.md). Every benchmark checks its
// answer before it times anything.
//
//   landsite_bench --benchmark_filter=Miqp
//   landsite_bench --benchmark_filter='MiqpPaperComparison|MiqpMonteCarlo'  (docs/miqp.md)

#include <benchmark/benchmark.h>
#include <time.h>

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

// CPU time of the calling thread, in milliseconds: the figures below do not depend on how
// busy the (shared) machine is.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Trial {
  bool solved = false;
  double offset_pct = 0.0;
  double cpu_ms = 0.0;
  bool repaired = false;
  double qp_limits = 0.0;  // node QPs stopped by the solver's cycling guard
};

// Solves every target once and checks each pose with verify (a benchmark that returned an
// unsafe pose reports an error instead of figures).
std::vector<Trial> run_trials(Planner& planner, const SolveSettings& st,
                              const std::vector<Vec2>& targets, bool& unsafe) {
  std::vector<Trial> out;
  for (Vec2 t : targets) {
    const double t0 = thread_cpu_ms();
    const SolveResult r = planner.solve(t, st);
    Trial trial;
    trial.cpu_ms = thread_cpu_ms() - t0;
    trial.qp_limits = r.counter("qp_limits").value_or(0.0);
    if (r.pose) {
      trial.solved = true;
      trial.offset_pct = r.offset_pct;
      trial.repaired = r.counter("repaired").value_or(0.0) > 0.0;
      if (!verify(planner.scenario(), *r.pose).safe) unsafe = true;
    }
    out.push_back(trial);
  }
  return out;
}

struct Summary {
  double mean_pct = 0.0, max_pct = 0.0, median_ms = 0.0, mean_ms = 0.0, qp_limits = 0.0;
  int failures = 0, repaired = 0;
};

Summary summarise(const std::vector<Trial>& trials) {
  Summary s;
  std::vector<double> ms;
  int solved = 0;
  for (const Trial& t : trials) {
    ms.push_back(t.cpu_ms);
    s.mean_ms += t.cpu_ms;
    s.qp_limits += t.qp_limits;
    if (!t.solved) {
      ++s.failures;
      continue;
    }
    ++solved;
    s.mean_pct += t.offset_pct;
    s.max_pct = std::max(s.max_pct, t.offset_pct);
    s.repaired += t.repaired ? 1 : 0;
  }
  std::sort(ms.begin(), ms.end());
  s.median_ms = ms[ms.size() / 2];
  s.mean_ms /= static_cast<double>(trials.size());
  s.mean_pct = solved > 0 ? s.mean_pct / solved : 0.0;
  return s;
}

constexpr int kTrials = 1000;
constexpr unsigned kSeed = 2021;

// Sec. IV.C as the paper ran it: fine and coarse on the same 1000 uniform random targets of
// paper_map (seed 2021), paired per trial (Figs. 9-10), and the certified optimum of the exact
// method for the gap the paper could not measure.
void BM_MiqpPaperComparison(benchmark::State& state) {
  const Scenario& s = paper_map();
  Planner planner(s);
  const std::vector<Vec2> targets = random_targets(s, kTrials, kSeed);
  bool unsafe = false;
  std::vector<Trial> fine, coarse, exact;
  for (auto _ : state) {
    fine = run_trials(planner, method_settings(Method::kFine), targets, unsafe);
    coarse = run_trials(planner, method_settings(Method::kCoarse), targets, unsafe);
    exact = run_trials(planner, method_settings(Method::kExact), targets, unsafe);
  }
  if (unsafe) {
    state.SkipWithError("unsafe pose returned");
    return;
  }
  const Summary f = summarise(fine);
  const Summary c = summarise(coarse);
  const Summary e = summarise(exact);
  double diff_sum = 0.0, diff_min = 0.0, gap_fine = 0.0, gap_coarse = 0.0;
  int paired = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (fine[i].solved && exact[i].solved) gap_fine += fine[i].offset_pct - exact[i].offset_pct;
    if (coarse[i].solved && exact[i].solved) {
      gap_coarse += coarse[i].offset_pct - exact[i].offset_pct;
    }
    if (!fine[i].solved || !coarse[i].solved) continue;
    const double d = fine[i].offset_pct - coarse[i].offset_pct;  // Fig. 10b: < 0, fine closer
    diff_sum += d;
    diff_min = std::min(diff_min, d);
    ++paired;
  }
  state.counters["fine_mean_pct"] = f.mean_pct;
  state.counters["fine_max_pct"] = f.max_pct;
  state.counters["fine_failures"] = f.failures;
  state.counters["fine_repaired"] = f.repaired;
  state.counters["fine_median_ms"] = f.median_ms;
  state.counters["fine_mean_ms"] = f.mean_ms;
  state.counters["qp_limits"] = f.qp_limits + c.qp_limits;
  state.counters["coarse_mean_pct"] = c.mean_pct;
  state.counters["coarse_max_pct"] = c.max_pct;
  state.counters["coarse_failures"] = c.failures;
  state.counters["coarse_repaired"] = c.repaired;
  state.counters["coarse_median_ms"] = c.median_ms;
  state.counters["coarse_mean_ms"] = c.mean_ms;
  state.counters["paired_mean_diff_pct"] = paired > 0 ? diff_sum / paired : 0.0;
  state.counters["paired_best_diff_pct"] = diff_min;
  state.counters["fine_over_coarse_time"] = f.mean_ms / c.mean_ms;
  state.counters["exact_mean_pct"] = e.mean_pct;
  state.counters["exact_failures"] = e.failures;
  state.counters["fine_gap_pct"] = gap_fine / std::max(1, kTrials - f.failures);
  state.counters["coarse_gap_pct"] = gap_coarse / std::max(1, kTrials - c.failures);
}
BENCHMARK(BM_MiqpPaperComparison)->Iterations(1)->Unit(benchmark::kSecond);

// The beyond-the-paper switches on the same 1000 targets, one at a time and all together.
// Variant: 0 faithful, 1 --axes complete, 2 --prune, 3 --constraint-form vertex, 4 all three,
// 5 big-M D_i = D_sr (Eq. 10c) = 1.5 x the region's longest side (so that no row bites with
// its binary at 0; docs/miqp.md), 6 all three switches and that big-M.
void BM_MiqpMonteCarlo(benchmark::State& state) {
  const Scenario& s = paper_map();
  SolveSettings st = method_settings(state.range(0) == 0 ? Method::kFine : Method::kCoarse);
  const int variant = static_cast<int>(state.range(1));
  MiqpSettings& mq = st.miqp_settings();
  mq.complete_axes = variant == 1 || variant == 4 || variant == 6;
  mq.prune = variant == 2 || variant == 4 || variant == 6;
  mq.vertex_form = variant == 3 || variant == 4 || variant == 6;
  if (variant >= 5) mq.big_m = mq.upper_bound = 1.5 * s.d_sr();
  Planner planner(s);
  const std::vector<Vec2> targets = random_targets(s, kTrials, kSeed);
  bool unsafe = false;
  std::vector<Trial> trials;
  for (auto _ : state) trials = run_trials(planner, st, targets, unsafe);
  if (unsafe) {
    state.SkipWithError("unsafe pose returned");
    return;
  }
  const Summary m = summarise(trials);
  state.counters["mean_pct"] = m.mean_pct;
  state.counters["max_pct"] = m.max_pct;
  state.counters["failures"] = m.failures;
  state.counters["repaired"] = m.repaired;
  state.counters["qp_limits"] = m.qp_limits;
  state.counters["median_ms"] = m.median_ms;
  state.counters["mean_ms"] = m.mean_ms;
  static const char* const kVariant[] = {
      "faithful",       "complete-axes",      "prune", "vertex", "all",
      "big-M 1.5 D_sr", "all, big-M 1.5 D_sr"};
  state.SetLabel(std::string(state.range(0) == 0 ? "fine " : "coarse ") + kVariant[variant]);
}
BENCHMARK(BM_MiqpMonteCarlo)
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4, 5, 6}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace landsite
