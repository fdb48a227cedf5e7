#include "experiments/montecarlo_figures.hpp"

#include <fmt/format.h>

#include "experiments/plots.hpp"
#include "experiments/report_markdown.hpp"
#include "landsite/methods.hpp"
#include "landsite/render.hpp"

namespace landsite::experiments {
namespace {

namespace fs = std::filesystem;

std::string method_name(Method m) { return std::string(to_string(m)); }

}  // namespace

Expected<std::vector<Figure>> write_monte_carlo_figures(const Scenario& scenario,
                                                        const TrialGrid& grid,
                                                        const Summary& summary,
                                                        const fs::path& folder) {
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
    p.notes = {fmt::format("mean {}%", format_fixed(ms.offset_pct.mean)),
               fmt::format("median {}%", format_fixed(ms.offset_pct.median)),
               fmt::format("max {}%", format_fixed(ms.offset_pct.max)),
               fmt::format("no solution: {}", ms.no_solution)};
    if (ms.infeasible > 0) p.notes.push_back(fmt::format("infeasible: {}", ms.infeasible));
    offset_panels.push_back(std::move(p));
  }
  const BinSpec shared = choose_bins(all_offsets, 40, true);
  for (HistogramPanel& p : offset_panels) p.bins = shared;
  if (auto err = write_histograms_png(folder / "offsets.png",
                                      "Offset from the target per method (cf. paper Fig. 9)",
                                      offset_panels);
      !err) {
    return Unexpected{err.error()};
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
    time_panel.notes = {fmt::format("mean {}%", format_fixed(ps.time_increase_pct.mean, 1)),
                        fmt::format("median {}%", format_fixed(ps.time_increase_pct.median, 1)),
                        fmt::format("min {}%", format_fixed(ps.time_increase_pct.min, 1)),
                        fmt::format("max {}%", format_fixed(ps.time_increase_pct.max, 1))};
    diff_panel.title = fmt::format(
        "(b) offset of {} minus offset of {} ({} trials, both found one)", a, b, ps.both);
    diff_panel.x_label = fmt::format("offset_{} - offset_{}, % of D_sr (< 0: {} closer)", a, b, a);
    diff_panel.rgb = method_colour(ps.a);
    diff_panel.zero_line = true;
    diff_panel.notes = {
        fmt::format("mean {}", format_fixed(ps.offset_diff_pct.mean)),
        fmt::format("min {}", format_fixed(ps.offset_diff_pct.min)),
        fmt::format("max {}", format_fixed(ps.offset_diff_pct.max)),
        fmt::format("{} closer: {}, {} closer: {}", a, ps.a_closer, b, ps.b_closer)};
    const std::vector<HistogramPanel> panels{time_panel, diff_panel};
    const std::string file = fmt::format("paired_{}_{}.png", a, b);
    if (auto err = write_histograms_png(
            folder / file, fmt::format("{} against {}, trial by trial (cf. paper Fig. 10)", a, b),
            panels);
        !err) {
      return Unexpected{err.error()};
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
                 fmt::format("mean gap {}", format_fixed(gs.gap_pct.mean)),
                 fmt::format("max gap {}", format_fixed(gs.gap_pct.max)),
                 fmt::format("no pose where one exists: {}", gs.missed)};
      panels.push_back(std::move(p));
    }
    if (auto err = write_histograms_png(folder / "gaps.png",
                                        "Gap to the certified optimum (method exact)", panels);
        !err) {
      return Unexpected{err.error()};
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
                                        "Targets that got no pose (cf. paper Sec. IV.D)", groups);
        !err) {
      return Unexpected{err.error()};
    }
    figures.push_back({"failures.png", "Where each method returned no pose."});
  }
  return figures;
}

unsigned method_colour(Method method) noexcept { return method_info(method).rgb; }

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

Expected<std::string> draw_telling_trials(const Scenario& scenario, const TrialGrid& grid,
                                          const std::vector<TellingTrial>& telling,
                                          const fs::path& folder) {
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
    if (auto err = render_to_file(scenario, ro, folder / file); !err)
      return Unexpected{err.error()};
    drawn_md += fmt::format("### Trial {}: {}\n\nL = ({:.4f}, {:.4f}); {}.\n\n![trial {}]({})\n\n",
                            t.trial, t.why, ro.target->x, ro.target->y, offsets, t.trial, file);
  }

  return drawn_md;
}

}  // namespace landsite::experiments
