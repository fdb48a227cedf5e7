#include "experiments/hand_picked.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "experiments/montecarlo_figures.hpp"
#include "experiments/paper.hpp"
#include "experiments/report_markdown.hpp"
#include "experiments/summary.hpp"
#include "landsite/io.hpp"
#include "landsite/render.hpp"

namespace landsite::experiments {
namespace {

namespace fs = std::filesystem;

std::string offset_text(const SolveResult& r) {
  return has_pose(r.status) ? fmt::format("{:.3f}", r.offset_pct)
                            : std::string(to_string(r.status));
}

const SolveResult* result_of(const PickedTrial& t, Method m) {
  for (std::size_t k = 0; k < t.methods.size(); ++k) {
    if (t.methods[k] == m) return &t.results[k];
  }
  return nullptr;
}

// One picture of a trial: every method's footprint (true rotation) and enclosing circle.
Expected<void> draw_trial(const Scenario& scenario, const PickedTrial& t, const std::string& title,
                          const fs::path& path) {
  RenderOptions ro;
  ro.target = t.target;
  ro.title = title;
  // Last to first, so that the first method (exact, when run) lies on top.
  for (auto it = t.results.rbegin(); it != t.results.rend(); ++it) {
    const SolveResult& r = *it;
    if (!has_pose(r.status)) continue;
    ro.poses.push_back({*r.pose, fmt::format("{} {:.2f}%", to_string(r.method), r.offset_pct), true,
                        method_colour(r.method)});
  }
  return render_to_file(scenario, ro, path);
}

std::string records_jsonl(const Scenario& scenario, std::span<const PickedTrial> trials) {
  std::string out;
  for (const PickedTrial& t : trials) {
    for (const SolveResult& r : t.results) out += result_to_json(r, scenario) + "\n";
  }
  return out;
}

std::string methods_text(std::span<const Method> methods) {
  std::string s;
  for (std::size_t k = 0; k < methods.size(); ++k) {
    if (k > 0) s += ", ";
    s += to_string(methods[k]);
  }
  return s;
}

}  // namespace

double distance_to_hazards(const Scenario& scenario, Vec2 p) noexcept {
  double best = kInf;
  for (const ConvexPolygon& h : scenario.hazards) {
    if (contains(h, p)) return 0.0;
    const auto v = h.vertices();
    for (std::size_t i = 0; i < v.size(); ++i) {
      best = std::min(best, distance_to_segment(v[i], v[(i + 1) % v.size()], p));
    }
  }
  return best;
}

PickedTrial solve_picked(Planner& planner, std::string label, std::string role, Vec2 target,
                         std::span<const Method> methods, const SolveSettings& settings) {
  PickedTrial t;
  t.label = std::move(label);
  t.role = std::move(role);
  t.target = target;
  t.methods.assign(methods.begin(), methods.end());
  for (Method m : methods) {
    t.results.push_back(planner.solve(target, settings_for(settings, m)));
    const SolveResult& r = t.results.back();
    t.hazard_distance.push_back(r.pose ? distance_to_hazards(planner.scenario(), r.pose->t) : kInf);
  }
  return t;
}

Expected<PickedTrial> run_grid(const Scenario& scenario, const GridConfig& config) {
  const std::optional<Vec2> target = config.target ? config.target : scenario.target;
  if (!target) {
    return make_error(ErrorCode::kUsage, "target",
                      "the scenario has none: give one (--target X,Y)");
  }
  if (config.methods.empty()) return make_error(ErrorCode::kUsage, "methods", "no method given");
  Planner planner(scenario);
  return solve_picked(planner, "grid",
                      "a grid of small hazards whose gaps are narrower than the lander's "
                      "enclosing circle (paper Fig. 7)",
                      *target, config.methods, config.settings);
}

std::string grid_markdown(const Scenario& scenario, const PickedTrial& t,
                          const std::string& image_prefix) {
  const double r = scenario.lander_radius();
  std::string md = fmt::format(
      "Target L = ({:g}, {:g}); D_sr = {:g}; the lander's enclosing circle has radius {:.4f}.\n\n"
      "| method | status | offset % of D_sr | offset | F to nearest hazard | circle about F |\n"
      "| --- | --- | ---: | ---: | ---: | --- |\n",
      t.target.x, t.target.y, scenario.d_sr(), r);
  for (std::size_t k = 0; k < t.results.size(); ++k) {
    const SolveResult& res = t.results[k];
    if (!has_pose(res.status)) {
      md += fmt::format("| {} | {} | - | - | - | - |\n", to_string(res.method),
                        to_string(res.status));
      continue;
    }
    const double d = t.hazard_distance[k];
    md += fmt::format("| {} | {} | {:.3f} | {:.4f} | {:.4f} | {} |\n", to_string(res.method),
                      to_string(res.status), res.offset_pct, res.offset, d,
                      d < r - scenario.tolerance() ? "overlaps a hazard" : "clear");
  }
  // The claim of Fig. 7, stated only when the numbers show it.
  const SolveResult* circle = result_of(t, Method::kCircle);
  double best_conforming = kInf;
  std::string best_name;
  bool conforming_inside_circle_zone = false;
  for (std::size_t k = 0; k < t.results.size(); ++k) {
    const SolveResult& res = t.results[k];
    if (res.method == Method::kCircle || !has_pose(res.status)) continue;
    if (res.offset_pct < best_conforming) {
      best_conforming = res.offset_pct;
      best_name = std::string(to_string(res.method));
      conforming_inside_circle_zone = t.hazard_distance[k] < r - scenario.tolerance();
    }
  }
  md += "\n";
  if (circle && std::isfinite(best_conforming)) {
    if (has_pose(circle->status)) {
      md += fmt::format(
          "The conforming footprint ({}) lands {:.3f}% of D_sr from the target; the nearest place "
          "where the enclosing circle fits is {:.3f}% away, {:.1f} times farther.",
          best_name, best_conforming, circle->offset_pct,
          best_conforming > 0.0 ? circle->offset_pct / best_conforming : kInf);
    } else {
      md += fmt::format(
          "The conforming footprint ({}) lands {:.3f}% of D_sr from the target; the enclosing "
          "circle fits nowhere in the region (status {}).",
          best_name, best_conforming, to_string(circle->status));
    }
    if (conforming_inside_circle_zone) {
      md +=
          " At the conforming pose the circle about F would overlap a hazard: only the real "
          "footprint fits there.";
    }
    md += "\n\n";
  }
  md += fmt::format("![grid experiment]({}grid.png)\n", image_prefix);
  return md;
}

Expected<void> write_grid_files(const Scenario& scenario, const GridConfig& config,
                                const PickedTrial& trial, const fs::path& folder) {
  if (auto err = draw_trial(scenario, trial,
                            fmt::format("Conforming footprint and circle, L = ({:g}, {:g})",
                                        trial.target.x, trial.target.y),
                            folder / "grid.png");
      !err) {
    return err;
  }
  if (auto err = write_file_atomically(folder / "results.jsonl",
                                       records_jsonl(scenario, std::span(&trial, 1)));
      !err) {
    return err;
  }
  std::string md = fmt::format(
      "# Conforming footprint against its enclosing circle (cf. the paper's Fig. 7)\n\n"
      "- scenario: `{}` ({}; {} hazards)\n- methods: {}\n\n",
      config.scenario_path, scenario.name, scenario.hazards.size(), methods_text(config.methods));
  md += settings_markdown(config.settings) + "\n";
  md += grid_markdown(scenario, trial, "");
  md +=
      "\nEach footprint is drawn with its true rotation and the enclosing circle about F; the "
      "red X is the target. `results.jsonl` holds the result records.\n";
  return write_file_atomically(folder / "report.md", md);
}

Expected<Table1> run_table1(const Scenario& scenario, const Table1Config& config,
                            const TrialGrid* search) {
  if (config.methods.empty()) return make_error(ErrorCode::kUsage, "methods", "no method given");
  Table1 table;
  Planner planner(scenario);
  table.trials.push_back(solve_picked(planner, "1",
                                      "among a dense field of hazards of the lander's size or "
                                      "smaller",
                                      config.dense, config.methods, config.settings));
  table.trials.push_back(solve_picked(planner, "2", "on the edge of a large hazard", config.large,
                                      config.methods, config.settings));

  const bool has_both = std::find(config.methods.begin(), config.methods.end(), Method::kFine) !=
                            config.methods.end() &&
                        std::find(config.methods.begin(), config.methods.end(), Method::kCoarse) !=
                            config.methods.end();
  if (!has_both) {
    table.search_note = "Trial 3 (coarse beats fine) needs both fine and coarse among the methods.";
    return table;
  }
  TrialGrid own;
  const std::size_t kf_in = search ? search->index_of(Method::kFine) : 0;
  const std::size_t kc_in = search ? search->index_of(Method::kCoarse) : 0;
  if (!search || kf_in >= search->methods.size() || kc_in >= search->methods.size()) {
    const Method pair[] = {Method::kFine, Method::kCoarse};
    auto grid =
        run_trials(scenario, uniform_targets(scenario.region, config.search_trials, config.seed),
                   pair, config.settings, config.jobs);
    if (!grid) return Unexpected{grid.error()};
    own = std::move(*grid);
    search = &own;
  }
  const std::size_t kf = search->index_of(Method::kFine);
  const std::size_t kc = search->index_of(Method::kCoarse);
  table.searched = search->targets.size();
  const double tie = 100.0 * config.settings.tolerance_or_default();
  std::size_t best_i = 0;
  double best = -tie;  // coarse - fine must be below -tie: coarse strictly closer
  bool found = false;
  for (std::size_t i = 0; i < search->targets.size(); ++i) {
    const SolveResult& f = search->at(i, kf);
    const SolveResult& c = search->at(i, kc);
    if (!has_pose(f.status) || !has_pose(c.status)) continue;
    const double d = c.offset_pct - f.offset_pct;
    if (d < best) best = d, best_i = i, found = true;
  }
  if (!found) {
    table.search_note = fmt::format(
        "Coarse was never closer than fine in {} uniform targets (seed {}): there is no trial 3.",
        table.searched, config.seed);
    return table;
  }
  table.search_note = fmt::format(
      "Trial 3 is the one of {} uniform targets (seed {}, trial {}) where coarse beats fine by the "
      "most: {:.3f}% of D_sr.",
      table.searched, config.seed, best_i, -best);
  table.trials.push_back(solve_picked(planner, "3", "where coarse beats fine by the most",
                                      search->targets[best_i], config.methods, config.settings));
  return table;
}

std::string table1_markdown(const Table1& table, const std::string& image_prefix) {
  if (table.trials.empty()) return {};
  const std::vector<Method>& methods = table.trials.front().methods;
  std::string md = "| trial | picked | L |";
  std::string rule = "| --- | --- | --- |";
  for (Method m : methods) {
    md += fmt::format(" {} offset % |", to_string(m));
    rule += " ---: |";
  }
  md += fmt::format(" paper: fine % | paper: coarse % |\n{} ---: | ---: |\n", rule);
  for (const PickedTrial& t : table.trials) {
    md += fmt::format("| {} | {} | ({:.3f}, {:.3f}) |", t.label, t.role, t.target.x, t.target.y);
    for (const SolveResult& r : t.results) md += fmt::format(" {} |", offset_text(r));
    const int n = std::atoi(t.label.c_str());
    if (n >= 1 && n <= 3) {
      md += fmt::format(" {:.3f} | {:.3f} |\n", paper::kTable1[n - 1].fine_pct,
                        paper::kTable1[n - 1].coarse_pct);
    } else {
      md += " - | - |\n";
    }
  }
  md += fmt::format(
      "\nThe paper does not give its three targets, and its map is not ours, so rows match by "
      "role, not by number. Trials 1 and 2 are the fixed targets given by --dense and --large; "
      "their defaults, fixed before any run, are the bundled map's own target among small "
      "hazards and (4, 12.5) on the edge of a large hazard, where the paper's coarse failures "
      "cluster. {}\n\n",
      table.search_note);
  for (const PickedTrial& t : table.trials) {
    md += fmt::format("![Table 1 trial {}]({}trial_{}.png)\n", t.label, image_prefix, t.label);
  }
  return md;
}

Expected<void> write_table1_files(const Scenario& scenario, const Table1Config& config,
                                  const Table1& table, const fs::path& folder) {
  for (const PickedTrial& t : table.trials) {
    if (auto err = draw_trial(
            scenario, t,
            fmt::format("Table 1, trial {}: L = ({:.3f}, {:.3f})", t.label, t.target.x, t.target.y),
            folder / fmt::format("trial_{}.png", t.label));
        !err) {
      return err;
    }
  }
  if (auto err =
          write_file_atomically(folder / "results.jsonl", records_jsonl(scenario, table.trials));
      !err) {
    return err;
  }
  std::string md = fmt::format(
      "# Hand-picked trials (cf. the paper's Table 1 and Fig. 8)\n\n- scenario: `{}` ({}; {} "
      "hazards)\n- methods: {}\n",
      config.scenario_path, scenario.name, scenario.hazards.size(), methods_text(config.methods));
  md += settings_markdown(config.settings) + "\n";
  md += table1_markdown(table, "");
  md +=
      "\nOffsets in % of D_sr. Each footprint is drawn with its true rotation and the enclosing "
      "circle about F; the red X is the target. `results.jsonl` holds the result records.\n";
  return write_file_atomically(folder / "report.md", md);
}

}  // namespace landsite::experiments
