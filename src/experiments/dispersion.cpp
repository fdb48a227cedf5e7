#include "experiments/dispersion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "experiments/folder.hpp"
#include "experiments/plots.hpp"
#include "experiments/report_markdown.hpp"
#include "experiments/summary_json.hpp"
#include "experiments/trials_csv.hpp"
#include "landsite/io.hpp"
#include "robust/probability.hpp"

namespace landsite::experiments {
namespace {

using Json = OrderedJson;

std::string method_name(Method m) { return std::string(to_string(m)); }

// The mean of the finite values, NaN when there is none.
double mean_of(const std::vector<double>& values) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const double v : values) {
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  return n == 0 ? kNaN : sum / static_cast<double>(n);
}

double min_of(const std::vector<double>& values) {
  double m = kNaN;
  for (const double v : values) {
    if (std::isfinite(v) && !(m <= v)) m = v;
  }
  return m;
}

// The targets every method answers at every P: the same set for every point of the figure, so
// that a curve does not move because targets drop out.
std::vector<std::size_t> common_targets(const DispersionRun& run) {
  std::vector<std::size_t> common;
  for (std::size_t i = 0; i < run.targets.size(); ++i) {
    bool all = true;
    for (const TrialGrid& g : run.grids) {
      for (std::size_t m = 0; m < g.methods.size(); ++m) all = all && g.at(i, m).pose.has_value();
    }
    if (all) common.push_back(i);
  }
  return common;
}

DispersionRow summarize_row(const DispersionRun& run, std::size_t k, std::size_t m, double p) {
  const TrialGrid& g = run.grids[k];
  DispersionRow row;
  row.p = p;
  row.method = g.methods[m];
  std::vector<double> offsets, bounds, p_safe, ci_high, times;
  std::uint64_t safe = 0, samples = 0;
  for (std::size_t i = 0; i < g.targets.size(); ++i) {
    const SolveResult& r = g.at(i, m);
    times.push_back(r.time_ms);
    if (!r.pose) continue;
    offsets.push_back(r.offset_pct);
    bounds.push_back(r.safe_probability_bound);
    const Assessment& a = *run.assessments[k][i * g.methods.size() + m];
    p_safe.push_back(a.p_safe);
    ci_high.push_back(a.ci_high);
    safe += a.safe;
    samples += a.samples;
  }
  row.answered = offsets.size();
  row.fraction_answered =
      g.targets.empty() ? kNaN
                        : static_cast<double>(row.answered) / static_cast<double>(g.targets.size());
  row.offset_pct = describe(offsets);
  std::vector<double> common;
  for (const std::size_t i : run.common) common.push_back(g.at(i, m).offset_pct);
  row.common_mean_offset_pct = mean_of(common);
  row.min_bound = min_of(bounds);
  row.mean_p_safe = mean_of(p_safe);
  row.min_p_safe = min_of(p_safe);
  row.min_ci_high = min_of(ci_high);
  row.pooled = wilson_interval(safe, samples);
  row.mean_time_ms = mean_of(times);
  return row;
}

}  // namespace

Expected<void> check_dispersion_config(const DispersionConfig& config) {
  if (config.targets == 0) return make_error(ErrorCode::kUsage, "--targets", "must be at least 1");
  if (config.methods.empty()) return make_error(ErrorCode::kUsage, "--methods", "none given");
  if (config.probabilities.empty()) {
    return make_error(ErrorCode::kUsage, "--probabilities", "none given");
  }
  for (std::size_t k = 0; k < config.probabilities.size(); ++k) {
    const double p = config.probabilities[k];
    if (!(p > 0.0 && p < 1.0)) {
      return make_error(ErrorCode::kUsage, "--probabilities",
                        fmt::format("{} is not in (0, 1)", p));
    }
    if (k > 0 && !(p > config.probabilities[k - 1])) {
      return make_error(ErrorCode::kUsage, "--probabilities", "must increase");
    }
  }
  if (auto why = check_model(config.model)) return make_error(ErrorCode::kUsage, "--sigma", *why);
  const ErrorModel& e = config.model;
  if (!(e.sx > 0.0 || e.sy > 0.0 || e.sigma_heading_rad > 0.0)) {
    return make_error(ErrorCode::kUsage, "--sigma", "the error model has no error");
  }
  if (config.samples == 0) return make_error(ErrorCode::kUsage, "--samples", "must be at least 1");
  if (config.jobs == 0) return make_error(ErrorCode::kUsage, "--jobs", "must be at least 1");
  return {};
}

Expected<DispersionRun> run_dispersion(const Scenario& scenario, const DispersionConfig& config,
                                       const ProgressFn& progress) {
  if (auto err = check_dispersion_config(config); !err) return Unexpected{err.error()};
  DispersionRun run;
  run.load_average = load_average();
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  run.targets = uniform_targets(scenario.region, config.targets, config.seed);
  const std::size_t total = config.targets * config.probabilities.size();
  for (std::size_t k = 0; k < config.probabilities.size(); ++k) {
    SolveSettings settings = config.settings;
    settings.error_model = config.model;
    settings.min_safe_probability = config.probabilities[k];
    const auto step = [&](std::size_t done, std::size_t) {
      if (progress) progress(k * config.targets + done, total);
    };
    auto grid = run_trials(scenario, run.targets, config.methods, settings, config.jobs, step);
    if (!grid) return Unexpected{grid.error()};
    std::vector<std::optional<Assessment>> assessed(grid->results.size());
    for (std::size_t j = 0; j < grid->results.size(); ++j) {
      const SolveResult& r = grid->results[j];
      if (!r.pose) continue;
      // Every pose that left the Planner passed verify; assess checks each sampled touchdown
      // the same way (docs/certificate.md section 8.2).
      assessed[j] = assess(scenario, *r.pose, config.model, config.samples, config.seed,
                           static_cast<int>(config.jobs));
    }
    run.grids.push_back(std::move(*grid));
    run.assessments.push_back(std::move(assessed));
  }
  run.common = common_targets(run);
  for (std::size_t k = 0; k < config.probabilities.size(); ++k) {
    for (std::size_t m = 0; m < config.methods.size(); ++m) {
      run.rows.push_back(summarize_row(run, k, m, config.probabilities[k]));
    }
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return run;
}

std::string dispersion_csv(const DispersionConfig& config, const DispersionRun& run) {
  std::string out = fmt::format(
      "p_min,target,target_x,target_y,method,status,x,y,theta,offset,offset_pct,"
      "clearance,split_alpha,{},p_safe,ci_low,ci_high,samples,time_ms\n",
      kRobustColumns);
  for (std::size_t k = 0; k < run.grids.size(); ++k) {
    const TrialGrid& g = run.grids[k];
    for (std::size_t i = 0; i < g.targets.size(); ++i) {
      for (std::size_t m = 0; m < g.methods.size(); ++m) {
        const SolveResult& r = g.at(i, m);
        out += fmt::format("{},{},{},{},{},{}", csv_number(config.probabilities[k]), i,
                           csv_number(g.targets[i].x), csv_number(g.targets[i].y),
                           to_string(r.method), to_string(r.status));
        if (r.pose) {
          out += fmt::format(",{},{},{},{},{},{}", csv_number(r.pose->t.x), csv_number(r.pose->t.y),
                             csv_number(r.pose->theta), csv_number(r.offset),
                             csv_number(r.offset_pct), csv_number(r.clearance));
        } else {
          out += ",,,,,,";
        }
        const auto alpha = r.counter("split_alpha");
        out += fmt::format(",{},", alpha ? csv_number(*alpha) : "");
        append_robust_fields(out, r);
        const auto& a = run.assessments[k][i * g.methods.size() + m];
        if (a) {
          out += fmt::format(",{},{},{},{}", csv_number(a->p_safe), csv_number(a->ci_low),
                             csv_number(a->ci_high), a->samples);
        } else {
          out += ",,,,";
        }
        out += fmt::format(",{:.3f}\n", r.time_ms);
      }
    }
  }
  return out;
}

std::string dispersion_json(const Scenario& scenario, const DispersionConfig& config,
                            const DispersionRun& run) {
  Json methods = Json::array();
  for (const Method m : config.methods) methods.push_back(method_name(m));
  Json rows = Json::array();
  for (const DispersionRow& r : run.rows) {
    rows.push_back(Json{{"p_min", r.p},
                        {"method", method_name(r.method)},
                        {"answered", r.answered},
                        {"fraction_answered", r.fraction_answered},
                        {"offset_pct", stats_json(r.offset_pct)},
                        {"common_mean_offset_pct", r.common_mean_offset_pct},
                        {"min_bound", r.min_bound},
                        {"mean_p_safe", r.mean_p_safe},
                        {"min_p_safe", r.min_p_safe},
                        {"min_ci_high", r.min_ci_high},
                        {"pooled", Json{{"samples", r.pooled.samples},
                                        {"safe", r.pooled.safe},
                                        {"p_safe", r.pooled.p_safe},
                                        {"ci_low", r.pooled.ci_low},
                                        {"ci_high", r.pooled.ci_high}}},
                        {"mean_time_ms", r.mean_time_ms}});
  }
  const ErrorModel& e = config.model;
  Json doc{{"generator", "landsite experiment dispersion"},
           {"scenario", Json{{"file", config.scenario_path},
                             {"name", scenario.name},
                             {"d_sr", scenario.d_sr()},
                             {"hazards", scenario.hazards.size()},
                             {"lander_radius", scenario.lander_radius()}}},
           {"targets", config.targets},
           {"seed", config.seed},
           {"probabilities", config.probabilities},
           {"methods", methods},
           {"sigma", {e.sx, e.sy, e.rho}},
           {"sigma_heading", degrees_of(e.sigma_heading_rad)},
           {"samples", config.samples},
           {"settings", settings_json(config.settings)},
           {"common_targets", run.common.size()},
           {"rows", rows},
           {"machine", describe_machine()},
           {"time_measurement", Json{{"jobs", config.jobs},
                                     {"wall_s", run.wall_s},
                                     {"cpu_s", run.cpu_s},
                                     {"load_average", run.load_average}}}};
  return doc.dump(2) + "\n";
}

namespace {

// x of the figure: the "nines" of P, -log10(1 - P), so that 0.9, 0.99 and 0.999 are equally
// spaced.
double nines(double p) { return -std::log10(1.0 - p); }

Expected<std::string> dispersion_svg(const DispersionConfig& config, const DispersionRun& run) {
  std::vector<AxisTick> ticks;
  for (const double p : config.probabilities) ticks.push_back({nines(p), fmt::format("{:g}", p)});
  constexpr unsigned kColours[] = {0x1f5fd6, 0xd62728, 0x2ca02c, 0x9467bd};
  std::vector<LineSeries> series;
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    LineSeries s;
    s.label = method_name(config.methods[m]) +
              (config.methods[m] == Method::kCircle ? " (enclosing circle)" : " (conforming)");
    s.rgb = kColours[m % 4];
    for (const DispersionRow& r : run.rows) {
      if (r.method != config.methods[m]) continue;
      s.x.push_back(nines(r.p));
      s.y.push_back(r.common_mean_offset_pct);
    }
    series.push_back(std::move(s));
  }
  return line_plot_svg(
      fmt::format("The price of safety: mean offset over {} targets answered at every P",
                  run.common.size()),
      "guaranteed probability of a safe touchdown P (proven lower bound)",
      "mean offset from the target, % of D_sr", ticks, series);
}

// What the table shows, in numbers taken from it: each method's offset at the smallest and the
// largest P, and how far the estimates lie above the proven bound at the smallest.
std::string findings_markdown(const DispersionConfig& config, const DispersionRun& run) {
  if (run.common.empty()) return {};
  std::string md = "\n";
  const double p_lo = config.probabilities.front();
  const double p_hi = config.probabilities.back();
  for (const Method m : config.methods) {
    const DispersionRow* lo = nullptr;
    const DispersionRow* hi = nullptr;
    for (const DispersionRow& r : run.rows) {
      if (r.method != m) continue;
      if (r.p == p_lo) lo = &r;
      if (r.p == p_hi) hi = &r;
    }
    if (lo == nullptr || hi == nullptr) continue;
    md += fmt::format(
        "- {}: the mean offset over the common targets goes from {}% of D_sr at P = {:g} to {}% "
        "at P = {:g}; at P = {:g} the poses' estimated P(safe) averages {} (pooled 95 % "
        "interval [{}, {}]), against the proven {:g}.\n",
        to_string(m), format_fixed(lo->common_mean_offset_pct), p_lo,
        format_fixed(hi->common_mean_offset_pct), p_hi, p_lo, format_fixed(lo->mean_p_safe, 5),
        format_fixed(lo->pooled.ci_low, 5), format_fixed(lo->pooled.ci_high, 5), p_lo);
  }
  return md;
}

}  // namespace

std::string dispersion_markdown(const Scenario& scenario, const DispersionConfig& config,
                                const DispersionRun& run, const std::string& figure_prefix) {
  const ErrorModel& e = config.model;
  std::string md = std::string(kDispersionBegin) + "\n";
  md += "## The price of safety: offset against the probability of a safe touchdown\n\n";
  md += fmt::format(
      "`landsite experiment dispersion`: {} targets uniform in the region of `{}` (seed {}), "
      "each solved with `--min-safe-probability P` for P = {} under Gaussian touchdown errors "
      "sigma = ({:g}, {:g}), rho = {:g}, heading sigma {:g} deg, by the conforming footprint "
      "(`exact`) and the circle baseline (`circle`). The proven bound comes with each pose "
      "(docs/certificate.md section 8.3); each pose's P(safe) was also estimated by `assess` "
      "with {} samples (seed {}). Why this error model, and why the offset grows with P: "
      "docs/certificate.md section 8.5.\n\n",
      config.targets, config.scenario_path, config.seed,
      [&] {
        std::string list;
        for (std::size_t k = 0; k < config.probabilities.size(); ++k) {
          list += fmt::format("{}{:g}", k == 0 ? "" : ", ", config.probabilities[k]);
        }
        return list;
      }(),
      e.sx, e.sy, e.rho, degrees_of(e.sigma_heading_rad), config.samples, config.seed);
  md += fmt::format("- machine: {}\n", describe_machine());
  md += fmt::format(
      "- run: {} threads, {:.1f} s wall time ({:.1f} s of processor time) for {} "
      "guaranteed-probability solves and their assessments; load average {} when it started "
      "(other processes share the cores)\n",
      config.jobs, run.wall_s, run.cpu_s,
      config.targets * config.probabilities.size() * config.methods.size(), run.load_average);
  md += fmt::format("- map: {} hazards, D_sr = {:g}, lander enclosing radius {:.4g}\n\n",
                    scenario.hazards.size(), scenario.d_sr(), scenario.lander_radius());
  md += fmt::format("![mean offset against P]({}dispersion.svg)\n\n", figure_prefix);
  md += fmt::format(
      "The figure's curves are the mean offset over the {} targets that every method answers at "
      "every P (the same targets at every point); the table also gives the mean over every "
      "answered target. \"min bound\" is the smallest proven lower bound on P(safe) of a pose; "
      "\"assess\" the mean of the poses' estimates, their smallest upper 95 % end, and the pooled "
      "estimate of every sample of every pose with its Wilson interval.\n\n",
      run.common.size());
  md +=
      "| P | method | answered | mean offset % (common) | mean offset % (answered) | min bound "
      "| assess mean | min upper end | pooled [95 %] | mean time ms |\n"
      "| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: |\n";
  for (const DispersionRow& r : run.rows) {
    md += fmt::format("| {:g} | {} | {} of {} | {} | {} | {} | {} | {} | {} [{}, {}] | {} |\n", r.p,
                      to_string(r.method), r.answered, config.targets,
                      format_fixed(r.common_mean_offset_pct), format_fixed(r.offset_pct.mean),
                      format_fixed(r.min_bound, 5), format_fixed(r.mean_p_safe, 5),
                      format_fixed(r.min_ci_high, 5), format_fixed(r.pooled.p_safe, 5),
                      format_fixed(r.pooled.ci_low, 5), format_fixed(r.pooled.ci_high, 5),
                      format_fixed(r.mean_time_ms, 1));
  }
  md += findings_markdown(config, run);
  md += std::string("\n") + kDispersionEnd + "\n";
  return md;
}

std::string splice_dispersion_section(const std::string& document, const std::string& section) {
  const std::size_t begin = document.find(kDispersionBegin);
  const std::size_t end =
      begin == std::string::npos ? std::string::npos : document.find(kDispersionEnd, begin);
  if (begin == std::string::npos || end == std::string::npos) {
    std::string out = document;
    if (!out.empty() && out.back() != '\n') out += '\n';
    if (!out.empty()) out += '\n';
    return out + section;
  }
  std::size_t after = end + std::string(kDispersionEnd).size();
  if (after < document.size() && document[after] == '\n') ++after;
  return document.substr(0, begin) + section + document.substr(after);
}

Expected<void> write_dispersion_files(const Scenario& scenario, const DispersionConfig& config,
                                      const DispersionRun& run,
                                      const std::filesystem::path& folder) {
  if (auto err = write_file_atomically(folder / "dispersion.csv", dispersion_csv(config, run));
      !err) {
    return err;
  }
  if (auto err =
          write_file_atomically(folder / "summary.json", dispersion_json(scenario, config, run));
      !err) {
    return err;
  }
  const auto svg = dispersion_svg(config, run);
  if (!svg) return Unexpected{svg.error()};
  if (auto err = write_file_atomically(folder / "dispersion.svg", *svg); !err) return err;
  return write_file_atomically(folder / "report.md",
                               dispersion_markdown(scenario, config, run, ""));
}

}  // namespace landsite::experiments
