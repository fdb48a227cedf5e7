#include "campaign/results.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "experiments/folder.hpp"
#include "experiments/montecarlo_figures.hpp"
#include "experiments/plots.hpp"
#include "experiments/report_markdown.hpp"
#include "experiments/summary_json.hpp"
#include "landsite/io.hpp"

namespace landsite::campaign {
namespace {

namespace fs = std::filesystem;
namespace ex = experiments;
using Json = ex::OrderedJson;

constexpr std::size_t kColumns = 26;  // of kTrialColumns

std::vector<std::string_view> split(std::string_view row, char sep) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = row.find(sep, start);
    fields.push_back(row.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

// A number of the table: empty is missing (NaN); "inf" as written by csv_number.
std::optional<double> field_number(std::string_view f) {
  if (f.empty()) return ex::kNaN;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || end != f.data() + f.size()) return std::nullopt;
  return v;
}

std::optional<Status> parse_status(std::string_view text) {
  for (Status s : {Status::kOptimal, Status::kFeasible, Status::kInfeasible, Status::kNoSolution}) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

Json interval_json(double value, const ex::Interval& i) {
  const auto num = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return Json{{"value", num(value)}, {"lo", num(i.lo)}, {"hi", num(i.hi)}};
}

// Per method of a cell: the values whose intervals the summary and the figures show.
struct MethodIntervals {
  std::size_t no_pose = 0;
  std::size_t trials = 0;
  ex::Interval no_pose_rate;
  double offset_mean = ex::kNaN;
  ex::Interval offset;
  double time_mean = ex::kNaN;
  ex::Interval time;
};

MethodIntervals intervals_of(const CellResults& c, std::size_t k) {
  MethodIntervals m;
  std::vector<double> offsets;
  std::vector<double> times;
  for (std::size_t i = 0; i < c.grid.targets.size(); ++i) {
    const SolveResult& r = c.grid.at(i, k);
    ++m.trials;
    times.push_back(r.time_ms);
    if (ex::has_pose(r.status)) {
      offsets.push_back(r.offset_pct);
    } else {
      ++m.no_pose;
    }
  }
  m.no_pose_rate = ex::proportion_interval(m.no_pose, m.trials);
  m.offset_mean = c.summary.methods[k].offset_pct.mean;
  m.offset = ex::mean_interval(offsets);
  m.time_mean = c.summary.methods[k].time_ms.mean;
  m.time = ex::mean_interval(times);
  return m;
}

// The label of a cell in figures: only the parts that vary across the plan.
std::string short_label(const Plan& plan, const Cell& cell) {
  std::string label;
  const auto add = [&](const std::string& part) { label += (label.empty() ? "" : " / ") + part; };
  if (plan.maps.size() > 1) add(plan.maps[cell.map_source].name);
  if (plan.landers.size() > 1) add(plan.landers[cell.lander].name);
  if (plan.option_sets.size() > 1) add(plan.option_sets[cell.option_set].name);
  return label.empty() ? cell_name(plan, cell) : label;
}

std::string rate_text(std::size_t k, std::size_t n, const ex::Interval& i) {
  return fmt::format("{:.1f}% [{:.1f}, {:.1f}]",
                     100.0 * static_cast<double>(k) / static_cast<double>(n), 100.0 * i.lo,
                     100.0 * i.hi);
}

std::string mean_text(double mean, const ex::Interval& i) {
  if (!std::isfinite(mean)) return "-";
  if (!std::isfinite(i.lo)) return ex::format_fixed(mean);
  return fmt::format("{} [{}, {}]", ex::format_fixed(mean), ex::format_fixed(i.lo),
                     ex::format_fixed(i.hi));
}

}  // namespace

Expected<SolveResult> parse_trial_row(std::string_view row) {
  const auto f = split(row, ',');
  if (f.size() != kColumns) {
    return make_error(ErrorCode::kInvalid, "",
                      fmt::format("a row of {} fields, not {}", f.size(), kColumns));
  }
  SolveResult r;
  const auto method = parse_method(f[9]);
  const auto status = parse_status(f[10]);
  if (!method || !status) return make_error(ErrorCode::kInvalid, "", "bad method or status");
  r.method = *method;
  r.status = *status;
  double v[9];
  for (std::size_t i = 0; i < 9; ++i) {
    const std::size_t col = i < 2 ? 7 + i : 9 + i;  // target_x, target_y, then x .. bound
    const auto n = field_number(f[col]);
    if (!n) return make_error(ErrorCode::kInvalid, "", fmt::format("bad number in column {}", col));
    v[i] = *n;
  }
  r.target = {v[0], v[1]};
  if (!f[11].empty()) r.pose = Pose2{{v[2], v[3]}, v[4]};
  // Without a pose, offset and clearance are infinite (SolveResult's defaults), not missing.
  if (r.pose) {
    r.offset = v[5];
    r.offset_pct = v[6];
    r.clearance = v[7];
  }
  r.time_ms = v[8];
  const auto bound = field_number(f[18]);
  r.bound = bound ? *bound : ex::kNaN;
  return r;
}

std::optional<std::string> check_chunk_rows(const Plan& plan, const Cell& cell, const Chunk& chunk,
                                            std::string_view text) {
  const std::size_t methods = plan.methods.size();
  const std::size_t want = chunk.targets * methods;
  if (text.empty() || text.back() != '\n') return std::string("its last row is cut short");
  const std::vector<std::string_view> rows = split(text.substr(0, text.size() - 1), '\n');
  if (rows.size() != want) return fmt::format("{} rows, not {}", rows.size(), want);
  std::string key;
  for (std::size_t i = 0; i < want; ++i) {
    const std::size_t target = chunk.first_target + i / methods;
    const Method method = plan.methods[i % methods];
    key.clear();
    append_trial_key(key, plan, cell, chunk.map, target,
                     trial_target(plan, cell, chunk.map, target));
    key += to_string(method);
    key += ',';
    if (rows[i].substr(0, key.size()) != key) {
      return fmt::format("row {} is not trial {} of map {} by {}", i + 1, target, chunk.map,
                         to_string(method));
    }
    if (auto r = parse_trial_row(rows[i]); !r) {
      return fmt::format("row {}: {}", i + 1, r.error().message());
    }
  }
  return std::nullopt;
}

Expected<CampaignResults> collect_results(const Plan& plan, const CampaignStore& store,
                                          const std::vector<Chunk>& chunks) {
  const std::vector<Cell> cells = cells_of(plan);
  CampaignResults out;
  out.trials_csv = std::string(kTrialColumns) + "\n";
  out.cells.resize(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    out.cells[c].cell = cells[c];
    out.cells[c].name = cell_name(plan, cells[c]);
    out.cells[c].grid.methods = plan.methods;
  }
  for (std::size_t id = 0; id < chunks.size(); ++id) {
    auto text = store.read_chunk(id);
    if (!text) return Unexpected{text.error()};
    out.trials_csv += *text;
    ex::TrialGrid& grid = out.cells[chunks[id].cell].grid;
    std::size_t row_index = 0;
    for (std::string_view row : split(*text, '\n')) {
      if (row.empty()) continue;
      auto r = parse_trial_row(row);
      if (!r) {
        return make_error(ErrorCode::kInvalid, fmt::format("chunk {}", id), r.error().message());
      }
      if (row_index % plan.methods.size() == 0) grid.targets.push_back(r->target);
      grid.results.push_back(std::move(*r));
      ++row_index;
    }
  }
  for (CellResults& c : out.cells) {
    const MapSource& source = plan.maps[c.cell.map_source];
    const Vec2 size = source.region().size();
    const double d_sr = std::max(size.x, size.y);
    c.summary = ex::summarize(
        c.grid, d_sr, 100.0 * plan.option_sets[c.cell.option_set].settings.tolerance_or_default());
  }
  return out;
}

std::string campaign_summary_json(const Plan& plan, const CampaignResults& results,
                                  const RunInfo& run) {
  Json maps = Json::array();
  for (const MapSource& m : plan.maps) {
    Json entry{{"name", m.name}, {"maps", m.map_count()}};
    if (m.field) {
      entry["generated"] =
          Json{{"count", m.field->count}, {"alpha", m.field->alpha},    {"r_min", m.field->r_min},
               {"r_max", m.field->r_max}, {"first_seed", m.first_seed}, {"last_seed", m.last_seed}};
    } else {
      entry["hazards"] = m.scenario->hazards.size();
      if (m.terrain) {
        entry["terrain"] = Json{{"input", m.terrain->input.filename().string()},
                                {"hazard_cells", m.terrain->hazard_cells},
                                {"polygons", m.terrain->polygons},
                                {"pieces", m.terrain->pieces}};
      }
    }
    maps.push_back(std::move(entry));
  }
  Json landers = Json::array();
  for (const LanderSpec& l : plan.landers) landers.push_back(l.name);
  Json methods = Json::array();
  for (Method m : plan.methods) methods.push_back(std::string(to_string(m)));
  Json sets = Json::array();
  for (const OptionSet& o : plan.option_sets) {
    Json given = Json::object();
    for (const auto& [k, v] : o.given) given[k] = v;
    sets.push_back(
        Json{{"name", o.name}, {"options", given}, {"settings", ex::settings_json(o.settings)}});
  }
  Json cells = Json::array();
  for (std::size_t c = 0; c < results.cells.size(); ++c) {
    const CellResults& cr = results.cells[c];
    Json intervals = Json::object();
    for (std::size_t k = 0; k < plan.methods.size(); ++k) {
      const MethodIntervals m = intervals_of(cr, k);
      intervals[std::string(to_string(plan.methods[k]))] =
          Json{{"no_pose_rate",
                interval_json(static_cast<double>(m.no_pose) /
                                  static_cast<double>(std::max<std::size_t>(m.trials, 1)),
                              m.no_pose_rate)},
               {"offset_pct_mean", interval_json(m.offset_mean, m.offset)},
               {"time_ms_mean", interval_json(m.time_mean, m.time)}};
    }
    cells.push_back(Json{{"cell", c},
                         {"name", cr.name},
                         {"map", plan.maps[cr.cell.map_source].name},
                         {"lander", plan.landers[cr.cell.lander].name},
                         {"option_set", plan.option_sets[cr.cell.option_set].name},
                         {"maps", plan.maps[cr.cell.map_source].map_count()},
                         {"trials", cr.grid.targets.size()},
                         {"intervals_95", intervals},
                         {"statistics", ex::statistics_json(cr.summary)}});
  }
  const Json doc{{"generator", "landsite campaign"},
                 {"plan", Json{{"name", plan.name},
                               {"hash", plan.hash},
                               {"targets_per_map", plan.targets_per_map},
                               {"target_seed", plan.target_seed},
                               {"chunk_targets", plan.chunk_targets},
                               {"methods", methods},
                               {"maps", maps},
                               {"landers", landers},
                               {"option_sets", sets}}},
                 {"machine", ex::describe_machine()},
                 {"time_measurement", Json{{"ranks", run.ranks},
                                           {"jobs", run.jobs},
                                           {"wall_s", run.wall_s},
                                           {"trials_run", run.trials_run},
                                           {"load_average", run.load_average},
                                           {"handout_chunks", run.handout_chunks},
                                           {"handout_wait_s", run.handout_wait_s},
                                           {"commit_s", run.commit_s}}},
                 {"cells", cells}};
  return doc.dump(2) + "\n";
}

Expected<void> write_campaign_outputs(const Plan& plan, const CampaignResults& results,
                                      const RunInfo& run, const fs::path& dir) {
  if (auto err = write_file_atomically(dir / "trials.csv", results.trials_csv); !err) return err;
  if (auto err =
          write_file_atomically(dir / "summary.json", campaign_summary_json(plan, results, run));
      !err) {
    return err;
  }
  // Figures: each method's no-pose rate and mean offset per cell, with 95% intervals.
  std::vector<std::string> labels;
  for (const CellResults& c : results.cells) labels.push_back(short_label(plan, c.cell));
  std::vector<ex::IntervalSeries> rates;
  std::vector<ex::IntervalSeries> offsets;
  std::vector<std::vector<MethodIntervals>> per_cell(results.cells.size());
  for (std::size_t c = 0; c < results.cells.size(); ++c) {
    for (std::size_t k = 0; k < plan.methods.size(); ++k) {
      per_cell[c].push_back(intervals_of(results.cells[c], k));
    }
  }
  for (std::size_t k = 0; k < plan.methods.size(); ++k) {
    ex::IntervalSeries rate{
        std::string(to_string(plan.methods[k])), ex::method_colour(plan.methods[k]), {}, {}, {}};
    ex::IntervalSeries offset = rate;
    for (const auto& cell : per_cell) {
      const MethodIntervals& m = cell[k];
      rate.value.push_back(100.0 * static_cast<double>(m.no_pose) / static_cast<double>(m.trials));
      rate.lo.push_back(100.0 * m.no_pose_rate.lo);
      rate.hi.push_back(100.0 * m.no_pose_rate.hi);
      offset.value.push_back(m.offset_mean);
      offset.lo.push_back(m.offset.lo);
      offset.hi.push_back(m.offset.hi);
    }
    rates.push_back(std::move(rate));
    offsets.push_back(std::move(offset));
  }
  if (auto err = ex::write_interval_plot_png(dir / "no_pose.png",
                                             "Trials without a safe pose per cell (95% Wilson)",
                                             "trials without a pose, %", labels, rates);
      !err) {
    return err;
  }
  if (auto err = ex::write_interval_plot_png(dir / "offsets.png",
                                             "Mean offset per cell, trials with a pose (95%)",
                                             "mean offset |FL|, % of D_sr", labels, offsets);
      !err) {
    return err;
  }

  std::string md = fmt::format("# Campaign: {}\n\n", plan.name.empty() ? plan.hash : plan.name);
  std::size_t trials = 0;
  for (const CellResults& c : results.cells) trials += c.grid.targets.size();
  md += fmt::format(
      "{} cells, {} trials ({} targets per map), each solved by {} method(s); plan hash {}. "
      "Intervals are 95%: Wilson's for rates, mean +- 1.96 s / sqrt(n) for means, taking trials "
      "as independent (docs/campaigns.md \"Statistics\").\n\n",
      results.cells.size(), trials, plan.targets_per_map, plan.methods.size(), plan.hash);
  md += fmt::format("- machine: {}\n", ex::describe_machine());
  md += fmt::format(
      "- this session: {} rank(s) x {} thread(s), {} trials solved in {:.1f} s; load average {} "
      "when it started\n\n",
      run.ranks, run.jobs, run.trials_run, run.wall_s, run.load_average);
  if (run.handout_chunks > 0) {
    md += fmt::format(
        "- hand-out: {} chunks to ranks other than 0, {:.3f} ms from request to answer on "
        "average (the answer waits for the previous chunk's commit)\n\n",
        run.handout_chunks, 1000.0 * run.handout_wait_s / static_cast<double>(run.handout_chunks));
  }
  md +=
      "## Cells\n\n| cell | map | lander | option set | maps | trials |\n"
      "| ---: | --- | --- | --- | ---: | ---: |\n";
  for (std::size_t c = 0; c < results.cells.size(); ++c) {
    const CellResults& cr = results.cells[c];
    const OptionSet& o = plan.option_sets[cr.cell.option_set];
    std::string given;
    for (const auto& [k, v] : o.given)
      given += fmt::format("{}{} {}", given.empty() ? "" : ", ", k, v);
    md += fmt::format("| {} | {} | {} | {}{} | {} | {} |\n", c, plan.maps[cr.cell.map_source].name,
                      plan.landers[cr.cell.lander].name, o.name,
                      given.empty() ? "" : " (" + given + ")",
                      plan.maps[cr.cell.map_source].map_count(), cr.grid.targets.size());
  }
  md +=
      "\n## Per cell and method\n\n"
      "| cell | method | no pose % [95%] | no_solution | infeasible | mean offset % [95%] | "
      "median % | mean time ms [95%] | p95 ms |\n"
      "| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (std::size_t c = 0; c < results.cells.size(); ++c) {
    for (std::size_t k = 0; k < plan.methods.size(); ++k) {
      const MethodIntervals& m = per_cell[c][k];
      const ex::MethodSummary& s = results.cells[c].summary.methods[k];
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", c,
                        to_string(plan.methods[k]), rate_text(m.no_pose, m.trials, m.no_pose_rate),
                        s.no_solution, s.infeasible, mean_text(m.offset_mean, m.offset),
                        ex::format_fixed(s.offset_pct.median), mean_text(m.time_mean, m.time),
                        ex::format_fixed(s.time_ms.p95));
    }
  }
  md +=
      "\n## Figures\n\n![trials without a pose per cell](no_pose.png)\n\n"
      "![mean offset per cell](offsets.png)\n\n";
  md += "## Each cell in full\n\n";
  for (std::size_t c = 0; c < results.cells.size(); ++c) {
    md += fmt::format("### Cell {}: {}\n\n{}\n", c, results.cells[c].name,
                      ex::summary_tables_markdown(results.cells[c].summary));
  }
  md +=
      "## Files\n\n- `trials.csv`: one row per trial and method\n- `summary.json`: the "
      "statistics above, machine readable\n- `chunks/`: the committed chunks the table is made "
      "of\n";
  return write_file_atomically(dir / "report.md", md);
}

}  // namespace landsite::campaign
