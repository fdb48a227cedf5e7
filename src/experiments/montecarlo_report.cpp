#include "experiments/montecarlo_report.hpp"

#include <fmt/format.h>

#include "experiments/folder.hpp"
#include "experiments/montecarlo_figures.hpp"
#include "experiments/report_markdown.hpp"
#include "experiments/summary_json.hpp"
#include "experiments/trials_csv.hpp"
#include "landsite/io.hpp"

namespace landsite::experiments {
namespace {

namespace fs = std::filesystem;

std::string method_name(Method m) { return std::string(to_string(m)); }

}  // namespace

Expected<void> write_monte_carlo_files(const Scenario& scenario, const MonteCarloConfig& config,
                                       const MonteCarloRun& run, const fs::path& folder) {
  if (auto err = write_file_atomically(
          folder / "trials.csv", trials_csv(run.grid, run.touchdowns ? &*run.touchdowns : nullptr));
      !err) {
    return err;
  }
  if (auto err =
          write_file_atomically(folder / "summary.json", summary_json(scenario, config, run));
      !err) {
    return err;
  }
  auto figures = write_monte_carlo_figures(scenario, run.grid, run.summary, folder);
  if (!figures) return Unexpected{figures.error()};

  // Fig. 8: the most telling trials, every method's footprint and its enclosing circle.
  const std::vector<TellingTrial> telling =
      telling_trials(run.grid, run.summary, config.drawn_trials);
  const auto drawn = draw_telling_trials(scenario, run.grid, telling, folder);
  if (!drawn) return Unexpected{drawn.error()};
  const std::string& drawn_md = *drawn;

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
  if (run.touchdowns) {
    md += "\n## Touchdown errors\n\n";
    md += touchdown_table_markdown(*run.touchdowns, run.touchdown_summary);
  }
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
