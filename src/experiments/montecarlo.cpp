#include "experiments/montecarlo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "experiments/folder.hpp"
#include "experiments/plots.hpp"
#include "landsite/io.hpp"
#include "landsite/render.hpp"

namespace landsite::experiments {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// Shortest text that reads back to the same double; empty for a missing value.
std::string number(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

Json stats_json(const Stats& s) {
  // nlohmann writes NaN as null: an empty sample has no mean.
  return Json{{"count", s.count}, {"mean", s.mean}, {"median", s.median},
              {"p95", s.p95},     {"min", s.min},   {"max", s.max}};
}

// An optional setting: its value, or null for "the default".
template <class T>
Json optional_json(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json settings_json(const SolveSettings& s) {
  const MiqpSettings m = s.miqp_or_default();
  Json miqp{{"reference_angles", m.reference_angles},
            {"reference_angle_deg", optional_json(m.reference_angle_deg)},
            {"iteration_factor", m.iteration_factor},
            {"zeta", m.zeta},
            {"tau", m.tau},
            {"big_m", optional_json(m.big_m)},
            {"upper_bound", optional_json(m.upper_bound)},
            {"attitude_half_range_rad", optional_json(m.attitude_half_range_rad)},
            {"complete_axes", m.complete_axes},
            {"prune", m.prune},
            {"vertex_form", m.vertex_form}};
  return Json{{"headings", s.headings_or_default()},
              {"time_limit_s", s.time_limit_or_default()},
              {"tolerance", s.tolerance_or_default()},
              {"margin", s.margin},
              {"footprint_radius", optional_json(s.footprint_radius)},
              {"alternatives", s.alternatives},
              {"separation", optional_json(s.separation)},
              {"miqp", miqp}};
}

std::string pct(double v, int digits = 3) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-";
}

std::string method_name(Method m) { return std::string(to_string(m)); }

// Figures of the run; returns the Markdown that shows them.
struct Figure {
  std::string file;
  std::string caption;
};

Expected<std::vector<Figure>> write_figures(const Scenario& scenario, const MonteCarloRun& run,
                                            const fs::path& folder) {
  const TrialGrid& grid = run.grid;
  const Summary& summary = run.summary;
  std::vector<Figure> figures;

  // Fig. 9: one histogram per method, all on the same bins so that they compare at a glance.
  std::vector<double> all_offsets;
  std::vector<HistogramPanel> offset_panels;
  for (std::size_t k = 0; k < grid.methods.size(); ++k) {
    HistogramPanel p;
    for (std::size_t i = 0; i < grid.targets.size(); ++i) {
      const SolveResult& r = grid.at(i, k);
      if (has_pose(r.status)) p.values.push_back(r.offset_pct);
    }
    all_offsets.insert(all_offsets.end(), p.values.begin(), p.values.end());
    const MethodSummary& ms = summary.methods[k];
    p.title = fmt::format("{}: offset |FL| of {} trials with a pose", method_name(ms.method),
                          ms.with_pose);
    p.x_label = "offset, % of D_sr";
    p.rgb = method_colour(ms.method);
    p.notes = {fmt::format("mean {}%", pct(ms.offset_pct.mean)),
               fmt::format("median {}%", pct(ms.offset_pct.median)),
               fmt::format("max {}%", pct(ms.offset_pct.max)),
               fmt::format("no solution: {}", ms.no_solution)};
    if (ms.infeasible > 0) p.notes.push_back(fmt::format("infeasible: {}", ms.infeasible));
    offset_panels.push_back(std::move(p));
  }
  const BinSpec shared = choose_bins(all_offsets, 40, true);
  for (HistogramPanel& p : offset_panels) p.bins = shared;
  if (auto err = write_histograms_png(folder / "offsets.png",
                                      "Offset from the target per method (cf. paper Fig. 9)",
                                      offset_panels)) {
    return Unexpected{*err};
  }
  figures.push_back({"offsets.png", "Offsets per method (cf. the paper's Fig. 9)."});

  // Fig. 10: time increase (a) and offset difference (b) of a over b, trial by trial.
  for (const PairedSummary& ps : summary.paired) {
    const std::size_t ka = grid.index_of(ps.a);
    const std::size_t kb = grid.index_of(ps.b);
    HistogramPanel time_panel;
    HistogramPanel diff_panel;
    for (std::size_t i = 0; i < grid.targets.size(); ++i) {
      const SolveResult& a = grid.at(i, ka);
      const SolveResult& b = grid.at(i, kb);
      if (!has_pose(a.status) || !has_pose(b.status)) continue;
      diff_panel.values.push_back(a.offset_pct - b.offset_pct);
      if (b.time_ms > 0.0) time_panel.values.push_back(100.0 * (a.time_ms / b.time_ms - 1.0));
    }
    const std::string a = method_name(ps.a);
    const std::string b = method_name(ps.b);
    time_panel.title = fmt::format("(a) solve time of {} relative to {}", a, b);
    time_panel.x_label = fmt::format("100 (t_{} / t_{} - 1), %", a, b);
    time_panel.rgb = 0x7f7f7f;
    time_panel.zero_line = true;
    time_panel.clip_tails = true;
    time_panel.notes = {fmt::format("mean {}%", pct(ps.time_increase_pct.mean, 1)),
                        fmt::format("median {}%", pct(ps.time_increase_pct.median, 1)),
                        fmt::format("min {}%", pct(ps.time_increase_pct.min, 1)),
                        fmt::format("max {}%", pct(ps.time_increase_pct.max, 1))};
    diff_panel.title = fmt::format(
        "(b) offset of {} minus offset of {} ({} trials, both found one)", a, b, ps.both);
    diff_panel.x_label = fmt::format("offset_{} - offset_{}, % of D_sr (< 0: {} closer)", a, b, a);
    diff_panel.rgb = method_colour(ps.a);
    diff_panel.zero_line = true;
    diff_panel.notes = {
        fmt::format("mean {}", pct(ps.offset_diff_pct.mean)),
        fmt::format("min {}", pct(ps.offset_diff_pct.min)),
        fmt::format("max {}", pct(ps.offset_diff_pct.max)),
        fmt::format("{} closer: {}, {} closer: {}", a, ps.a_closer, b, ps.b_closer)};
    const std::vector<HistogramPanel> panels{time_panel, diff_panel};
    const std::string file = fmt::format("paired_{}_{}.png", a, b);
    if (auto err = write_histograms_png(
            folder / file, fmt::format("{} against {}, trial by trial (cf. paper Fig. 10)", a, b),
            panels)) {
      return Unexpected{*err};
    }
    figures.push_back(
        {file, fmt::format("{} against {} per trial (cf. the paper's Fig. 10).", a, b)});
  }

  // Beyond the paper: every method's distance from the certified optimum.
  if (!summary.gaps.empty()) {
    const std::size_t kx = grid.index_of(Method::kExact);
    std::vector<HistogramPanel> panels;
    for (const GapSummary& gs : summary.gaps) {
      const std::size_t k = grid.index_of(gs.method);
      HistogramPanel p;
      for (std::size_t i = 0; i < grid.targets.size(); ++i) {
        const SolveResult& r = grid.at(i, k);
        const SolveResult& x = grid.at(i, kx);
        if (x.status == Status::kOptimal && has_pose(r.status)) {
          // exact's offset is optimal within the tolerance, so another method may undercut it by
          // that much: drawn as 0, so that rounding does not open a bin below the optimum.
          const double gap = r.offset_pct - x.offset_pct;
          p.values.push_back(gap < 0.0 && gap >= -summary.tie_tolerance_pct ? 0.0 : gap);
        }
      }
      p.title = fmt::format("{}: offset above the certified optimum ({} trials)",
                            method_name(gs.method), gs.compared);
      p.x_label = "offset - optimal offset, % of D_sr";
      p.rgb = method_colour(gs.method);
      p.notes = {fmt::format("at the optimum: {} of {}", gs.at_optimum, gs.compared),
                 fmt::format("mean gap {}", pct(gs.gap_pct.mean)),
                 fmt::format("max gap {}", pct(gs.gap_pct.max)),
                 fmt::format("no pose where one exists: {}", gs.missed)};
      panels.push_back(std::move(p));
    }
    if (auto err = write_histograms_png(folder / "gaps.png",
                                        "Gap to the certified optimum (method exact)", panels)) {
      return Unexpected{*err};
    }
    figures.push_back({"gaps.png", "Each method's gap to the certified optimum."});
  }

  // Sec. IV.D: where the methods returned nothing.
  std::vector<MarkedTargets> groups;
  for (std::size_t k = 0; k < grid.methods.size(); ++k) {
    MarkedTargets g;
    g.label = method_name(grid.methods[k]) + ": no pose";
    g.rgb = method_colour(grid.methods[k]);
    for (std::size_t i = 0; i < grid.targets.size(); ++i) {
      if (!has_pose(grid.at(i, k).status)) g.targets.push_back(grid.targets[i]);
    }
    if (!g.targets.empty()) groups.push_back(std::move(g));
  }
  if (!groups.empty()) {
    if (auto err = write_target_map_png(folder / "failures.png", scenario,
                                        "Targets that got no pose (cf. paper Sec. IV.D)", groups)) {
      return Unexpected{*err};
    }
    figures.push_back({"failures.png", "Where each method returned no pose."});
  }
  return figures;
}

}  // namespace

unsigned method_colour(Method method) noexcept { return method_info(method).rgb; }

Expected<MonteCarloRun> run_monte_carlo(const Scenario& scenario, const MonteCarloConfig& config,
                                        const ProgressFn& progress) {
  if (config.trials == 0) return make_error(ErrorCode::kUsage, "trials", "must be at least 1");
  const std::string load = load_average();
  const auto start = std::chrono::steady_clock::now();
  auto grid = run_trials(scenario, uniform_targets(scenario.region, config.trials, config.seed),
                         config.methods, config.settings, config.jobs, progress);
  if (!grid) return Unexpected{grid.error()};
  MonteCarloRun run;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.load_average = load;
  run.summary = summarize(*grid, scenario.d_sr(), 100.0 * config.settings.tolerance_or_default());
  run.grid = std::move(*grid);
  return run;
}

std::string trials_csv(const TrialGrid& grid) {
  std::vector<std::string> counters;
  for (const SolveResult& r : grid.results) {
    for (std::size_t c = 0; c < r.counter_count; ++c) {
      if (std::find(counters.begin(), counters.end(), r.counters[c].name) == counters.end()) {
        counters.emplace_back(r.counters[c].name);
      }
    }
  }
  std::string out =
      "trial,target_x,target_y,method,status,x,y,theta,offset,offset_pct,clearance,time_ms,bound";
  for (const std::string& c : counters) {
    out += ',';
    out += c;
  }
  out += "\n";
  for (std::size_t i = 0; i < grid.targets.size(); ++i) {
    for (std::size_t k = 0; k < grid.methods.size(); ++k) {
      const SolveResult& r = grid.at(i, k);
      out += fmt::format("{},{},{},{},{}", i, number(grid.targets[i].x), number(grid.targets[i].y),
                         to_string(r.method), to_string(r.status));
      if (r.pose) {
        out += fmt::format(",{},{},{},{},{},{}", number(r.pose->t.x), number(r.pose->t.y),
                           number(r.pose->theta), number(r.offset), number(r.offset_pct),
                           number(r.clearance));
      } else {
        out += ",,,,,,";
      }
      out += fmt::format(",{:.3f},{}", r.time_ms, number(r.bound));
      for (const std::string& c : counters) {
        const auto v = r.counter(c);
        out += ',';
        if (v) out += number(*v);
      }
      out += "\n";
    }
  }
  return out;
}

std::string summary_json(const Scenario& scenario, const MonteCarloConfig& config,
                         const MonteCarloRun& run) {
  const Summary& s = run.summary;
  Json methods = Json::array();
  for (Method m : config.methods) methods.push_back(method_name(m));
  Json per_method = Json::object();
  for (const MethodSummary& ms : s.methods) {
    per_method[method_name(ms.method)] = Json{{"trials", ms.trials},
                                              {"with_pose", ms.with_pose},
                                              {"optimal", ms.optimal},
                                              {"infeasible", ms.infeasible},
                                              {"no_solution", ms.no_solution},
                                              {"offset_pct", stats_json(ms.offset_pct)},
                                              {"time_ms", stats_json(ms.time_ms)}};
  }
  Json paired = Json::array();
  for (const PairedSummary& ps : s.paired) {
    paired.push_back(Json{{"a", method_name(ps.a)},
                          {"b", method_name(ps.b)},
                          {"both", ps.both},
                          {"only_a", ps.only_a},
                          {"only_b", ps.only_b},
                          {"a_closer", ps.a_closer},
                          {"b_closer", ps.b_closer},
                          {"ties", ps.ties},
                          {"offset_diff_pct", stats_json(ps.offset_diff_pct)},
                          {"time_increase_pct", stats_json(ps.time_increase_pct)}});
  }
  Json gaps = Json::object();
  for (const GapSummary& gs : s.gaps) {
    gaps[method_name(gs.method)] =
        Json{{"certified", gs.certified},        {"compared", gs.compared},
             {"at_optimum", gs.at_optimum},      {"missed", gs.missed},
             {"proven_none", gs.proven_none},    {"below_bound", gs.below_bound},
             {"gap_pct", stats_json(gs.gap_pct)}};
  }
  const Box2& r = scenario.region;
  Json doc{
      {"generator", "landsite montecarlo"},
      {"scenario", Json{{"file", config.scenario_path},
                        {"name", scenario.name},
                        {"region", Json{{"min", {r.min.x, r.min.y}}, {"max", {r.max.x, r.max.y}}}},
                        {"d_sr", scenario.d_sr()},
                        {"hazards", scenario.hazards.size()},
                        {"lander_pieces", scenario.lander.size()},
                        {"lander_radius", scenario.lander_radius()}}},
      {"trials", config.trials},
      {"seed", config.seed},
      {"targets",
       "uniform in the region: x then y, min + u (max - min), u = (mt19937_64() >> 11) "
       "2^-53"},
      {"methods", methods},
      {"settings", settings_json(config.settings)},
      {"machine", describe_machine()},
      // Only these two fields depend on how the run was executed (threads, load).
      {"time_measurement",
       Json{{"jobs", config.jobs}, {"wall_s", run.wall_s}, {"load_average", run.load_average}}},
      {"tie_tolerance_pct", s.tie_tolerance_pct},
      {"per_method", per_method},
      {"paired", paired},
      {"gap_to_optimum", gaps}};
  return doc.dump(2) + "\n";
}

std::vector<TellingTrial> telling_trials(const TrialGrid& grid, const Summary& summary,
                                         std::size_t max_count) {
  std::vector<TellingTrial> out;
  const auto add = [&](std::size_t trial, std::string why) {
    if (out.size() >= max_count) return;
    for (const TellingTrial& t : out) {
      if (t.trial == trial) return;
    }
    out.push_back({trial, std::move(why)});
  };
  const double tie = summary.tie_tolerance_pct;
  // The extremes of a paired difference a - b: where a is best and worst relative to b.
  const auto pair_extremes = [&](const PairedSummary& ps) {
    const std::size_t ka = grid.index_of(ps.a);
    const std::size_t kb = grid.index_of(ps.b);
    std::size_t lo_i = 0, hi_i = 0;
    double lo = kInf, hi = -kInf;
    for (std::size_t i = 0; i < grid.targets.size(); ++i) {
      const SolveResult& a = grid.at(i, ka);
      const SolveResult& b = grid.at(i, kb);
      if (!has_pose(a.status) || !has_pose(b.status)) continue;
      const double d = a.offset_pct - b.offset_pct;
      if (d < lo) lo = d, lo_i = i;
      if (d > hi) hi = d, hi_i = i;
    }
    const std::string a = method_name(ps.a), b = method_name(ps.b);
    if (lo < -tie)
      add(lo_i,
          fmt::format("{} closest relative to {}: {} - {} = {:.3f}% of D_sr", a, b, a, b, lo));
    if (hi > tie)
      add(hi_i,
          fmt::format("{} closest relative to {}: {} - {} = {:.3f}% of D_sr", b, a, a, b, hi));
  };
  if (!summary.paired.empty()) pair_extremes(summary.paired.front());
  const std::size_t kx = grid.index_of(Method::kExact);
  for (const GapSummary& gs : summary.gaps) {
    const std::size_t k = grid.index_of(gs.method);
    std::size_t best_i = 0;
    double best = -kInf;
    for (std::size_t i = 0; i < grid.targets.size(); ++i) {
      const SolveResult& r = grid.at(i, k);
      const SolveResult& x = grid.at(i, kx);
      if (x.status != Status::kOptimal || !has_pose(r.status)) continue;
      const double gap = r.offset_pct - x.offset_pct;
      if (gap > best) best = gap, best_i = i;
    }
    if (best > tie) {
      add(best_i, fmt::format("largest gap of {} to the certified optimum: {:.3f}% of D_sr",
                              method_name(gs.method), best));
    }
  }
  for (std::size_t k = 0; k < grid.methods.size(); ++k) {
    for (std::size_t i = 0; i < grid.targets.size(); ++i) {
      if (has_pose(grid.at(i, k).status)) continue;
      bool other = false;
      for (std::size_t j = 0; j < grid.methods.size(); ++j) other |= has_pose(grid.at(i, j).status);
      if (other) {
        add(i, fmt::format("{} found no pose ({}), another method did",
                           method_name(grid.methods[k]), to_string(grid.at(i, k).status)));
        break;
      }
    }
  }
  for (std::size_t p = 1; p < summary.paired.size(); ++p) pair_extremes(summary.paired[p]);
  return out;
}

std::string summary_tables_markdown(const Summary& s) {
  std::string md;
  md +=
      "| method | with pose | optimal | no solution | infeasible | mean offset % | median % | "
      "max % | mean time ms | median ms | p95 ms |\n"
      "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const MethodSummary& m : s.methods) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      to_string(m.method), m.with_pose, m.optimal, m.no_solution, m.infeasible,
                      pct(m.offset_pct.mean), pct(m.offset_pct.median), pct(m.offset_pct.max),
                      pct(m.time_ms.mean), pct(m.time_ms.median), pct(m.time_ms.p95));
  }
  if (!s.paired.empty()) {
    md +=
        "\nPaired, trial by trial, over the trials where both methods found a pose (a - b: "
        "negative means a is closer; time increase 100 (t_a / t_b - 1), the paper's Fig. 10):\n\n"
        "| a - b | both | a closer | b closer | ties | only a | only b | mean diff % | median % | "
        "min % | max % | mean time increase % | median % | min % | max % |\n"
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
        "| ---: | ---: |\n";
    for (const PairedSummary& p : s.paired) {
      md += fmt::format(
          "| {} - {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
          to_string(p.a), to_string(p.b), p.both, p.a_closer, p.b_closer, p.ties, p.only_a,
          p.only_b, pct(p.offset_diff_pct.mean), pct(p.offset_diff_pct.median),
          pct(p.offset_diff_pct.min), pct(p.offset_diff_pct.max), pct(p.time_increase_pct.mean, 1),
          pct(p.time_increase_pct.median, 1), pct(p.time_increase_pct.min, 1),
          pct(p.time_increase_pct.max, 1));
    }
  }
  if (!s.gaps.empty()) {
    md += fmt::format(
        "\nGap to the certified optimum (method exact, trials where it proved optimality; "
        "\"at optimum\": within {:g}% of D_sr):\n\n"
        "| method | certified | compared | at optimum | no pose where one exists | mean gap % | "
        "median % | p95 % | max % | below exact's bound |\n"
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
        s.tie_tolerance_pct);
    for (const GapSummary& g : s.gaps) {
      md +=
          fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", to_string(g.method),
                      g.certified, g.compared, g.at_optimum, g.missed, pct(g.gap_pct.mean),
                      pct(g.gap_pct.median), pct(g.gap_pct.p95), pct(g.gap_pct.max), g.below_bound);
    }
  }
  return md;
}

std::string settings_markdown(const SolveSettings& s) {
  std::string md;
  const MiqpSettings m = s.miqp_or_default();
  md += fmt::format("- sweep: {} headings\n", s.headings_or_default());
  md += fmt::format("- time limit per solve: {:g} s\n", s.time_limit_or_default());
  md += fmt::format("- optimality tolerance: {:g} of D_sr\n", s.tolerance_or_default());
  md += fmt::format("- hazard margin: {:g}\n", s.margin);
  md += fmt::format("- circle radius: {}\n", s.footprint_radius
                                                 ? fmt::format("{:g}", *s.footprint_radius)
                                                 : std::string("the lander's enclosing radius"));
  md += fmt::format(
      "- MIQP (fine, coarse): {} reference angles{}, Lambda = {:g} x tree depth, zeta = {:g}, "
      "tau = {:g}, big-M D_i = {}, axes {}, constraint form {}, pruning {}\n",
      m.reference_angles,
      m.reference_angle_deg ? fmt::format(" (only {:g} deg)", *m.reference_angle_deg)
                            : std::string(),
      m.iteration_factor, m.zeta, m.tau,
      m.big_m ? fmt::format("{:g}", *m.big_m) : std::string("D_sr"),
      m.complete_axes ? "complete (with the lander's normals)" : "paper",
      m.vertex_form ? "vertex" : "paper", m.prune ? "on" : "off");
  return md;
}

std::optional<Error> write_monte_carlo_files(const Scenario& scenario,
                                             const MonteCarloConfig& config,
                                             const MonteCarloRun& run, const fs::path& folder) {
  if (auto err = write_file_atomically(folder / "trials.csv", trials_csv(run.grid))) return err;
  if (auto err =
          write_file_atomically(folder / "summary.json", summary_json(scenario, config, run))) {
    return err;
  }
  auto figures = write_figures(scenario, run, folder);
  if (!figures) return figures.error();

  // Fig. 8: the most telling trials, every method's footprint and its enclosing circle.
  const TrialGrid& grid = run.grid;
  const std::vector<TellingTrial> telling = telling_trials(grid, run.summary, config.drawn_trials);
  std::string drawn_md;
  for (const TellingTrial& t : telling) {
    RenderOptions ro;
    ro.target = grid.targets[t.trial];
    ro.title = fmt::format("trial {}: L = ({:.3f}, {:.3f})", t.trial, ro.target->x, ro.target->y);
    std::string offsets;
    // Drawn last to first, so that the first method (exact, when run) lies on top.
    for (std::size_t k = grid.methods.size(); k-- > 0;) {
      const SolveResult& r = grid.at(t.trial, k);
      if (has_pose(r.status)) {
        ro.poses.push_back({*r.pose, fmt::format("{} {:.2f}%", to_string(r.method), r.offset_pct),
                            true, method_colour(r.method)});
      }
    }
    for (std::size_t k = 0; k < grid.methods.size(); ++k) {
      const SolveResult& r = grid.at(t.trial, k);
      if (!offsets.empty()) offsets += ", ";
      if (has_pose(r.status)) {
        offsets += fmt::format("{} {:.3f}%", to_string(r.method), r.offset_pct);
      } else {
        offsets += fmt::format("{} {}", to_string(r.method), to_string(r.status));
      }
    }
    const std::string file = fmt::format("trial_{:04d}.png", t.trial);
    if (auto err = render_to_file(scenario, ro, folder / file)) return err;
    drawn_md += fmt::format("### Trial {}: {}\n\nL = ({:.4f}, {:.4f}); {}.\n\n![trial {}]({})\n\n",
                            t.trial, t.why, ro.target->x, ro.target->y, offsets, t.trial, file);
  }

  std::string md;
  md += fmt::format("# Monte Carlo: {}\n\n",
                    scenario.name.empty() ? config.scenario_path : scenario.name);
  md += fmt::format(
      "{} targets L uniform in the region [{:g}, {:g}] x [{:g}, {:g}] (seed {}), each solved by "
      "{} (the paper's Sec. IV.C). Offsets are |FL| in % of D_sr = {:g}; failures are trials "
      "with status no_solution (the paper's \"failures to return a solution\").\n\n",
      config.trials, scenario.region.min.x, scenario.region.max.x, scenario.region.min.y,
      scenario.region.max.y, config.seed,
      [&] {
        std::string list;
        for (std::size_t k = 0; k < config.methods.size(); ++k) {
          list += (k == 0 ? "" : k + 1 == config.methods.size() ? " and " : ", ");
          list += method_name(config.methods[k]);
        }
        return list;
      }(),
      scenario.d_sr());
  md += fmt::format("- scenario: `{}` ({} hazards, {} lander pieces, enclosing radius {:.4g})\n",
                    config.scenario_path, scenario.hazards.size(), scenario.lander.size(),
                    scenario.lander_radius());
  md += fmt::format("- machine: {}\n", describe_machine());
  md += fmt::format(
      "- run: {} threads, one Planner each; {:.1f} s wall time for {} solves. Solve times are "
      "per solve, measured while {} solves ran at once; load average {} when the run started "
      "(other processes share the cores).\n",
      config.jobs, run.wall_s, config.trials * config.methods.size(), config.jobs,
      run.load_average);
  md += settings_markdown(config.settings);
  md += "\n## Results\n\n";
  md += summary_tables_markdown(run.summary);
  md += "\n## Figures\n\n";
  for (const Figure& f : *figures)
    md += fmt::format("{}\n\n![{}]({})\n\n", f.caption, f.file, f.file);
  if (!drawn_md.empty()) {
    md += "## Telling trials (cf. the paper's Fig. 8)\n\n";
    md +=
        "Each footprint is drawn with its true rotation, with the lander's enclosing circle "
        "about F; the red X is the target.\n\n";
    md += drawn_md;
  }
  md +=
      "## Files\n\n- `trials.csv`: one row per trial and method\n- `summary.json`: the "
      "statistics above, machine readable\n";
  return write_file_atomically(folder / "report.md", md);
}

}  // namespace landsite::experiments
