#include "experiments/paper_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "experiments/folder.hpp"
#include "experiments/montecarlo_report.hpp"
#include "experiments/paper.hpp"
#include "experiments/report_markdown.hpp"
#include "landsite/io.hpp"

namespace landsite::experiments {
namespace {

namespace fs = std::filesystem;

// The order of every table: the method table's rank.
int rank(Method m) { return method_info(m).rank; }

std::string names(std::span<const Method> methods) {
  std::string s;
  for (std::size_t k = 0; k < methods.size(); ++k) {
    s += (k == 0 ? "" : k + 1 == methods.size() ? " and " : ", ");
    s += to_string(methods[k]);
  }
  return s;
}

const MethodSummary* method_summary(const Summary& s, Method m) {
  for (const MethodSummary& ms : s.methods) {
    if (ms.method == m) return &ms;
  }
  return nullptr;
}

const GapSummary* gap_summary(const Summary& s, Method m) {
  for (const GapSummary& g : s.gaps) {
    if (g.method == m) return &g;
  }
  return nullptr;
}

const PairedSummary* pair_summary(const Summary& s, Method a, Method b) {
  for (const PairedSummary& p : s.paired) {
    if (p.a == a && p.b == b) return &p;
  }
  return nullptr;
}

std::string f3(double v) { return std::isfinite(v) ? fmt::format("{:.3f}", v) : "-"; }
std::string f1(double v) { return std::isfinite(v) ? fmt::format("{:.1f}", v) : "-"; }

// A time in ms, in the unit that reads best.
std::string duration(double ms) {
  if (!std::isfinite(ms)) return "-";
  if (ms >= 1000.0) return fmt::format("{:.2f} s", ms / 1000.0);
  if (ms >= 1.0) return fmt::format("{:.2f} ms", ms);
  return fmt::format("{:.1f} us", ms * 1000.0);
}

// A cell of "ours" for method m, or "not run".
template <class F>
std::string ours(const Summary& s, Method m, F&& cell) {
  const MethodSummary* ms = method_summary(s, m);
  return ms ? cell(*ms) : std::string("not run");
}

std::string comparison_table(const PaperRun& run) {
  const Summary& s = run.mc.summary;
  const std::size_t n = run.mc_config.trials;
  std::string md =
      "| quantity | paper: fine | ours: fine | paper: coarse | ours: coarse | ours: exact "
      "(certified) | ours: circle |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  md +=
      fmt::format("| trials | {} | {} | {} | {} | {} | {} |\n", paper::kTrials,
                  ours(s, Method::kFine, [&](auto&) { return std::to_string(n); }), paper::kTrials,
                  ours(s, Method::kCoarse, [&](auto&) { return std::to_string(n); }),
                  ours(s, Method::kExact, [&](auto&) { return std::to_string(n); }),
                  ours(s, Method::kCircle, [&](auto&) { return std::to_string(n); }));
  const auto no_pose = [](const MethodSummary& m) {
    return m.infeasible > 0 ? fmt::format("{} ({} proven infeasible)", m.no_solution + m.infeasible,
                                          m.infeasible)
                            : std::to_string(m.no_solution);
  };
  md += fmt::format("| no pose returned | {} | {} | {} | {} | {} | {} |\n", paper::kFineFailures,
                    ours(s, Method::kFine, no_pose), paper::kCoarseFailures,
                    ours(s, Method::kCoarse, no_pose), ours(s, Method::kExact, no_pose),
                    ours(s, Method::kCircle, no_pose));
  const auto mean = [](const MethodSummary& m) { return f3(m.offset_pct.mean); };
  md += fmt::format("| mean offset, % of D_sr | {:.1f} | {} | {:.1f} | {} | {} | {} |\n",
                    paper::kFineMeanPct, ours(s, Method::kFine, mean), paper::kCoarseMeanPct,
                    ours(s, Method::kCoarse, mean), ours(s, Method::kExact, mean),
                    ours(s, Method::kCircle, mean));
  const auto median = [](const MethodSummary& m) { return f3(m.offset_pct.median); };
  md += fmt::format("| median offset, % of D_sr | - | {} | - | {} | {} | {} |\n",
                    ours(s, Method::kFine, median), ours(s, Method::kCoarse, median),
                    ours(s, Method::kExact, median), ours(s, Method::kCircle, median));
  const auto max = [](const MethodSummary& m) { return f3(m.offset_pct.max); };
  md += fmt::format("| max offset, % of D_sr | {:.1f} | {} | {:.1f} | {} | {} | {} |\n",
                    paper::kFineMaxPct, ours(s, Method::kFine, max), paper::kCoarseMaxPct,
                    ours(s, Method::kCoarse, max), ours(s, Method::kExact, max),
                    ours(s, Method::kCircle, max));
  const auto time = [](const MethodSummary& m) { return duration(m.time_ms.mean); };
  md += fmt::format("| mean time per solve | {:.1f} s (a) | {} | {:.1f} s (a) | {} | {} | {} |\n",
                    paper::kFineMeanTimeS, ours(s, Method::kFine, time), paper::kCoarseMeanTimeS,
                    ours(s, Method::kCoarse, time), ours(s, Method::kExact, time),
                    ours(s, Method::kCircle, time));
  const auto p95 = [](const MethodSummary& m) { return duration(m.time_ms.p95); };
  md += fmt::format("| p95 time per solve | - | {} | - | {} | {} | {} |\n",
                    ours(s, Method::kFine, p95), ours(s, Method::kCoarse, p95),
                    ours(s, Method::kExact, p95), ours(s, Method::kCircle, p95));

  md += "\n| fine against coarse, trial by trial | paper | ours |\n| --- | ---: | ---: |\n";
  const PairedSummary* fc = pair_summary(s, Method::kFine, Method::kCoarse);
  const auto cell = [&](auto&& f) { return fc ? f(*fc) : std::string("not run"); };
  md += fmt::format("| trials where both returned a pose | {} | {} |\n",
                    paper::kTrials - paper::kCoarseFailures,
                    cell([](auto& p) { return std::to_string(p.both); }));
  md += fmt::format("| fine - coarse offset, mean, % of D_sr | {:.1f} | {} |\n",
                    paper::kFineMinusCoarseMeanPct,
                    cell([](auto& p) { return f3(p.offset_diff_pct.mean); }));
  md += fmt::format("| fine - coarse offset, most negative | {:.1f} | {} |\n",
                    paper::kFineMinusCoarseMinPct,
                    cell([](auto& p) { return f3(p.offset_diff_pct.min); }));
  md += fmt::format("| fine - coarse offset, most positive (coarse closer) | - | {} |\n",
                    cell([](auto& p) { return f3(p.offset_diff_pct.max); }));
  md += fmt::format("| trials fine closer / coarse closer / equal | - | {} |\n", cell([](auto& p) {
                      return fmt::format("{} / {} / {}", p.a_closer, p.b_closer, p.ties);
                    }));
  md += fmt::format("| time increase of fine over coarse, mean % | +{:.2f} | {} |\n",
                    paper::kTimeIncreaseMeanPct,
                    cell([](auto& p) { return f1(p.time_increase_pct.mean); }));
  md += fmt::format("| time increase, median % | - | {} |\n",
                    cell([](auto& p) { return f1(p.time_increase_pct.median); }));
  md += fmt::format("| time increase, min / max % | {:.2f} / {:.2f} | {} |\n",
                    paper::kTimeIncreaseMinPct, paper::kTimeIncreaseMaxPct, cell([](auto& p) {
                      return fmt::format("{} / {}", f1(p.time_increase_pct.min),
                                         f1(p.time_increase_pct.max));
                    }));
  // The mean of per-trial ratios (Fig. 10a) is pulled up by the trials where the denominator is
  // tiny; the ratio of the mean times says which method costs more in total.
  const MethodSummary* fine = method_summary(s, Method::kFine);
  const MethodSummary* coarse = method_summary(s, Method::kCoarse);
  md += fmt::format("| mean time of fine / mean time of coarse - 1, % | {:.1f} (a) | {} |\n",
                    100.0 * (paper::kFineMeanTimeS / paper::kCoarseMeanTimeS - 1.0),
                    fine && coarse && coarse->time_ms.mean > 0.0
                        ? f1(100.0 * (fine->time_ms.mean / coarse->time_ms.mean - 1.0))
                        : std::string("not run"));
  md += fmt::format(
      "\n(a) As printed in the paper's Sec. IV.C: \"the average solving time for the fine set and "
      "coarse set is {:.1f} and {:.1f} s, respectively\". This contradicts its own finding that "
      "fine takes 25% longer; the two numbers are probably swapped. Either way a solve took about "
      "30 s on a 2.8 GHz Core i7 with the authors' unoptimised code.\n",
      paper::kFineMeanTimeS, paper::kCoarseMeanTimeS);
  return md;
}

// What the certified optimum says about the two MIQP variants (and the others), in sentences
// built from the numbers, so that the text cannot drift from the tables.
std::string optimum_findings(const PaperRun& run) {
  const Summary& s = run.mc.summary;
  const MethodSummary* x = method_summary(s, Method::kExact);
  if (!x) {
    return "The certified optimum (method exact) was not run, so the gap of each method to it is "
           "unknown.\n";
  }
  std::string md;
  const std::size_t n = run.mc_config.trials;
  md += fmt::format(
      "- **The map's share.** exact proved the optimum within {:g} of D_sr in {} of {} trials{}. "
      "The optimal offset averages {}% of D_sr (median {}%, max {}%): that much of any method's "
      "offset is forced by the map, not by the method.\n",
      run.mc_config.settings.tolerance_or_default(), x->optimal, n,
      x->infeasible > 0 ? fmt::format(" and proved that no safe pose exists in {}", x->infeasible)
                        : std::string(),
      f3(x->offset_pct.mean), f3(x->offset_pct.median), f3(x->offset_pct.max));
  if (x->no_solution > 0) {
    md += fmt::format(
        "- exact stopped without a proof in {} trials (no_solution); they are left out of the gaps "
        "below.\n",
        x->no_solution);
  }
  for (Method m : {Method::kFine, Method::kCoarse, Method::kCircle, Method::kSweep}) {
    const GapSummary* g = gap_summary(s, m);
    const MethodSummary* ms = method_summary(s, m);
    if (!g || !ms) continue;
    const double share = g->compared > 0 ? 100.0 * g->at_optimum / g->compared : kNaN;
    std::string line = fmt::format(
        "- **{}**: at the optimum (within {:g}% of D_sr) in {} of {} trials ({}%); its offset "
        "exceeds the optimal one by {}% of D_sr on average (median {}%, p95 {}%, max {}%).",
        to_string(m), s.tie_tolerance_pct, g->at_optimum, g->compared, f1(share),
        f3(g->gap_pct.mean), f3(g->gap_pct.median), f3(g->gap_pct.p95), f3(g->gap_pct.max));
    if (std::isfinite(ms->offset_pct.mean) && ms->offset_pct.mean > 0.0 &&
        std::isfinite(g->gap_pct.mean)) {
      line += fmt::format(" Its mean gap is {}% of its own mean offset.",
                          f1(100.0 * g->gap_pct.mean / ms->offset_pct.mean));
    }
    if (g->missed > 0) {
      line += fmt::format(
          " It returned no pose in {} trials where exact found one: those failures are the "
          "method's (for the MIQP, the iteration limit Lambda of Sec. IV.D), not the map's.",
          g->missed);
    } else if (ms->no_solution + ms->infeasible > 0) {
      line += " Every trial where it returned no pose is one where no pose exists.";
    }
    if (g->below_bound > 0) {
      line += fmt::format(
          " **In {} trials its pose is closer than exact's proven lower bound: one of the two "
          "methods is wrong there.**",
          g->below_bound);
    }
    md += line + "\n";
  }
  const MethodSummary* fine = method_summary(s, Method::kFine);
  const MethodSummary* coarse = method_summary(s, Method::kCoarse);
  if (fine && coarse) {
    const auto compare = [](double ours_v, double paper_v) {
      return ours_v > paper_v ? "above" : ours_v < paper_v ? "below" : "equal to";
    };
    md += fmt::format(
        "- **Against the paper's numbers.** Our fine mean offset ({}%) is {} the paper's "
        "{:.1f}%, our coarse mean ({}%) {} its {:.1f}%, and coarse returned no pose {} times "
        "against the paper's {}. The maps are not the same, so these differences mix the map "
        "with the method; the certified optimum on our map ({}% mean) separates the two, and "
        "{}.\n",
        f3(fine->offset_pct.mean), compare(fine->offset_pct.mean, paper::kFineMeanPct),
        paper::kFineMeanPct, f3(coarse->offset_pct.mean),
        compare(coarse->offset_pct.mean, paper::kCoarseMeanPct), paper::kCoarseMeanPct,
        coarse->no_solution, paper::kCoarseFailures, f3(x->offset_pct.mean),
        x->offset_pct.mean < paper::kFineMeanPct
            ? fmt::format("it is below even the paper's fine mean ({:.1f}%). On another map that "
                          "proves nothing about the paper's solver, but it agrees with what the "
                          "gaps above show for ours",
                          paper::kFineMeanPct)
            : std::string("it is not below the paper's fine mean, so the two sets of numbers "
                          "cannot be told apart this way"));
  }
  // Fine against coarse on the same trials: where exact proved the optimum and both landed.
  const TrialGrid& grid = run.mc.grid;
  const std::size_t kx = grid.index_of(Method::kExact);
  const std::size_t kf = grid.index_of(Method::kFine);
  const std::size_t kc = grid.index_of(Method::kCoarse);
  if (kf < grid.methods.size() && kc < grid.methods.size()) {
    std::vector<double> gap_f;
    std::vector<double> gap_c;
    for (std::size_t i = 0; i < grid.targets.size(); ++i) {
      const SolveResult& rx = grid.at(i, kx);
      const SolveResult& rf = grid.at(i, kf);
      const SolveResult& rc = grid.at(i, kc);
      if (rx.status != Status::kOptimal || !has_pose(rf.status) || !has_pose(rc.status)) continue;
      gap_f.push_back(rf.offset_pct - rx.offset_pct);
      gap_c.push_back(rc.offset_pct - rx.offset_pct);
    }
    const Stats f = describe(gap_f);
    const Stats c = describe(gap_c);
    if (f.count > 0) {
      md += fmt::format(
          "- **Fine against coarse, measured from the optimum.** The paper could compare the two "
          "only with each other (fine - coarse = {:.1f}% of D_sr on average). On the {} trials "
          "where both landed, fine is {}% above the optimum on average and coarse {}%; their "
          "difference ({}%) is what the paper measured as fine - coarse, and {}\n",
          paper::kFineMinusCoarseMeanPct, f.count, f3(f.mean), f3(c.mean), f3(f.mean - c.mean),
          f.mean < c.mean && c.mean > 0.0
              ? fmt::format("fine closes {}% of coarse's distance to the optimum and leaves the "
                            "rest.",
                            f1(100.0 * (c.mean - f.mean) / c.mean))
              : std::string("fine is not closer to the optimum than coarse on this map."));
    }
  }
  return md;
}

}  // namespace

Expected<PaperRun> run_paper(const Scenario& map, const Scenario& grid_map,
                             const PaperConfig& config, const ProgressFn& progress) {
  PaperRun run;
  std::vector<Method> wanted = config.methods;
  std::stable_sort(wanted.begin(), wanted.end(),
                   [](Method a, Method b) { return rank(a) < rank(b); });
  const std::vector<Method> methods = wanted;
  run.mc_config.scenario_path = config.map_path;
  run.mc_config.trials = config.trials;
  run.mc_config.seed = config.seed;
  run.mc_config.methods = methods;
  run.mc_config.settings = config.settings;
  run.mc_config.jobs = config.jobs;
  auto mc = run_monte_carlo(map, run.mc_config, progress);
  if (!mc) return Unexpected{mc.error()};
  run.mc = std::move(*mc);

  run.grid_config.scenario_path = config.grid_path;
  run.grid_config.methods = methods;
  run.grid_config.settings = config.settings;
  auto grid = run_grid(grid_map, run.grid_config);
  if (!grid) return Unexpected{grid.error()};
  run.grid = std::move(*grid);

  run.table1_config.scenario_path = config.map_path;
  run.table1_config.methods = methods;
  run.table1_config.settings = config.settings;
  run.table1_config.seed = config.seed;
  run.table1_config.jobs = config.jobs;
  auto table = run_table1(map, run.table1_config, &run.mc.grid);
  if (!table) return Unexpected{table.error()};
  run.table1 = std::move(*table);
  return run;
}

Expected<void> write_paper_files(const Scenario& map, const Scenario& grid_map,
                                 const PaperConfig& config, const PaperRun& run,
                                 const fs::path& folder) {
  for (const char* sub : {"montecarlo", "grid", "table1"}) {
    std::error_code ec;
    fs::create_directory(folder / sub, ec);
    if (ec)
      return make_error(ErrorCode::kIo, (folder / sub).string(), "cannot create: " + ec.message());
  }
  if (auto err = write_monte_carlo_files(map, run.mc_config, run.mc, folder / "montecarlo"); !err) {
    return err;
  }
  if (auto err = write_grid_files(grid_map, run.grid_config, run.grid, folder / "grid"); !err) {
    return err;
  }
  if (auto err = write_table1_files(map, run.table1_config, run.table1, folder / "table1"); !err) {
    return err;
  }
  return write_file_atomically(folder / "results.md",
                               results_markdown(map, grid_map, config, run, ""));
}

std::string results_markdown(const Scenario& map, const Scenario& grid_map,
                             const PaperConfig& config, const PaperRun& run,
                             const std::string& prefix) {
  const Summary& s = run.mc.summary;
  std::string md;
  md += "# Results: the paper's experiments on this implementation\n\n";
  md +=
      "Generated by `scripts/reproduce-results` from one run of "
      "`landsite experiment paper`; every number below was measured in that run. Do not edit "
      "by hand: run the script again.\n\n";
  md += fmt::format("- machine: {}\n", describe_machine());
  if (!config.source_label.empty()) md += fmt::format("- source: {}\n", config.source_label);
  md += fmt::format("- methods measured: {}\n", names(run.mc_config.methods));
  md +=
      "  (exact: the certified optimum over every heading, branch and bound on heading "
      "intervals, beyond the paper; fine and coarse: the paper's MIQP with the fine search set "
      "of hazard face normals and the coarse one of the S axes; circle: the non-conforming "
      "baseline, the nearest place where the lander's enclosing circle fits)\n";
  md += fmt::format(
      "- map: `{}` ({} hazards, D_sr = {:g}): built to the paper's description (20 x 20 units, 14 "
      "convex hazards, a four-legged lander of five polygons within 1.75 x 1.75); the paper's own "
      "map is not published, so offsets compare in kind and size, not digit for digit.\n",
      config.map_path, map.hazards.size(), map.d_sr());
  md += fmt::format(
      "- run: {} trials, seed {}, {} threads (one Planner each), {:.1f} s wall time for {} "
      "solves; load average {} when it started (the cores are shared with other processes, so "
      "timings are indicative)\n\n",
      run.mc_config.trials, run.mc_config.seed, run.mc_config.jobs, run.mc.wall_s,
      run.mc_config.trials * run.mc_config.methods.size(), run.mc.load_average);

  md += "## Monte Carlo on the 20 x 20 map (paper Sec. IV.C-D, Figs. 9 and 10)\n\n";
  md += fmt::format(
      "{} targets uniform in the region, each solved by every method with the paper's parameters "
      "(18 reference angles of 20 degrees, Lambda = 20 x tree depth, zeta = 1/2, tau = 1.11e-13, "
      "D_i = D_sr = {:g}). Offsets are |FL| in % of D_sr, over the trials where the method "
      "returned a pose; \"no pose returned\" is the paper's \"failure to return a solution\".\n\n",
      run.mc_config.trials, map.d_sr());
  md += comparison_table(run);
  md += "\n### What the certified optimum shows\n\n";
  md += optimum_findings(run);
  const MethodSummary* slowest = nullptr;
  for (const MethodSummary& ms : s.methods) {
    if (!slowest || ms.time_ms.mean > slowest->time_ms.mean) slowest = &ms;
  }
  if (slowest && std::isfinite(slowest->time_ms.mean) && slowest->time_ms.mean > 0.0) {
    md += fmt::format(
        "- **Time.** The slowest method here ({}) averages {} per solve, about {:.0f} times "
        "shorter than the paper's ~30 s (other machine, other code: an order of magnitude, not a "
        "benchmark).\n",
        to_string(slowest->method), duration(slowest->time_ms.mean),
        30000.0 / slowest->time_ms.mean);
  }
  md += "\n### All statistics\n\n";
  md += summary_tables_markdown(s);
  md += "\n";
  md += fmt::format("![offsets per method]({0}montecarlo/offsets.png)\n\n", prefix);
  for (const PairedSummary& p : s.paired) {
    md += fmt::format("![{1} against {2}]({0}montecarlo/paired_{1}_{2}.png)\n\n", prefix,
                      to_string(p.a), to_string(p.b));
  }
  if (!s.gaps.empty())
    md += fmt::format("![gap to the optimum]({}montecarlo/gaps.png)\n\n", prefix);
  bool any_failure = false;
  for (const MethodSummary& ms : s.methods) any_failure |= ms.with_pose < ms.trials;
  if (any_failure) {
    md += fmt::format("![targets without a pose]({}montecarlo/failures.png)\n\n", prefix);
  }
  md += fmt::format(
      "The full run (every trial in `trials.csv`, the telling trials drawn like Fig. 8) is in "
      "[`{0}montecarlo/report.md`]({0}montecarlo/report.md).\n\n",
      prefix);

  md += "## Conforming footprint against its circle (paper Sec. IV.A, Fig. 7)\n\n";
  md += fmt::format("On `{}` ({}; {} hazards).\n\n", config.grid_path, grid_map.name,
                    grid_map.hazards.size());
  md += grid_markdown(grid_map, run.grid, prefix + "grid/");
  md += "\n## Hand-picked trials (paper Sec. IV.B, Table 1 and Fig. 8)\n\n";
  md += "Offsets in % of D_sr.\n\n";
  md += table1_markdown(run.table1, prefix + "table1/");
  md += "\n## Settings\n\n";
  md += settings_markdown(config.settings);
  return md;
}

}  // namespace landsite::experiments
