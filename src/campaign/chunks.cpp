#include "campaign/chunks.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "experiments/trials.hpp"
#include "experiments/trials_csv.hpp"

namespace landsite::campaign {

using experiments::csv_number;

const std::string_view kTrialColumns =
    "cell,map,target,map_name,map_seed,lander,option_set,target_x,target_y,method,status,x,y,"
    "theta,offset,offset_pct,clearance,time_ms,bound,dispersion_a,dispersion_b,"
    "dispersion_angle_deg,heading_error_deg,safe_probability_bound,alternatives,counters";

std::vector<Chunk> chunks_of(const Plan& plan, const std::vector<Cell>& cells) {
  std::vector<Chunk> chunks;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::size_t maps = plan.maps[cells[c].map_source].map_count();
    for (std::size_t m = 0; m < maps; ++m) {
      for (std::size_t t = 0; t < plan.targets_per_map; t += plan.chunk_targets) {
        chunks.push_back({c, m, t, std::min(plan.chunk_targets, plan.targets_per_map - t)});
      }
    }
  }
  return chunks;
}

void append_trial_key(std::string& out, const Plan& plan, const Cell& cell, std::size_t map,
                      std::size_t target, Vec2 at) {
  const std::size_t cell_index =
      (cell.map_source * plan.landers.size() + cell.lander) * plan.option_sets.size() +
      cell.option_set;
  const MapSource& source = plan.maps[cell.map_source];
  out += fmt::format("{},{},{},{},{},{},{},{},{},", cell_index, map, target, source.name,
                     map_seed(source, map), plan.landers[cell.lander].name,
                     plan.option_sets[cell.option_set].name, csv_number(at.x), csv_number(at.y));
}

void append_trial_row(std::string& out, const Plan& plan, const Cell& cell, std::size_t map,
                      std::size_t target, const SolveResult& r) {
  append_trial_key(out, plan, cell, map, target, r.target);
  experiments::append_result_fields(out, r);
  out += ',';
  experiments::append_robust_fields(out, r);
  out += ',';
  for (std::size_t a = 0; a < r.alternatives.size(); ++a) {
    const Alternative& alt = r.alternatives[a];
    out += fmt::format("{}{}:{}:{}:{}:{}", a == 0 ? "" : ";", csv_number(alt.pose.t.x),
                       csv_number(alt.pose.t.y), csv_number(alt.pose.theta), csv_number(alt.offset),
                       csv_number(alt.clearance));
  }
  out += ',';
  for (std::size_t c = 0; c < r.counter_count; ++c) {
    out += fmt::format("{}{}={}", c == 0 ? "" : ";", r.counters[c].name,
                       csv_number(r.counters[c].value));
  }
  out += '\n';
}

ChunkRunner::ChunkRunner(const Plan& plan, unsigned jobs)
    : plan_(plan), cells_(cells_of(plan)), jobs_(std::max(1U, jobs)) {}

Expected<std::string> ChunkRunner::run(const Chunk& chunk) {
  const Cell& cell = cells_[chunk.cell];
  // Planners depend on the map and the lander only; option sets are solve settings.
  if (!scenario_ || map_source_ != cell.map_source || map_ != chunk.map || lander_ != cell.lander) {
    auto scenario = cell_scenario(plan_, cell, chunk.map);
    if (!scenario) return Unexpected{scenario.error()};
    scenario_ = std::move(*scenario);
    map_source_ = cell.map_source;
    map_ = chunk.map;
    lander_ = cell.lander;
    planners_.emplace(*scenario_,
                      std::min<std::size_t>(jobs_, std::max<std::size_t>(chunk.targets, 1)));
  }
  std::vector<Vec2> targets;
  targets.reserve(chunk.targets);
  for (std::size_t t = 0; t < chunk.targets; ++t) {
    targets.push_back(trial_target(plan_, cell, chunk.map, chunk.first_target + t));
  }
  auto grid = experiments::run_trials(*planners_, std::move(targets), plan_.methods,
                                      plan_.option_sets[cell.option_set].settings);
  if (!grid) return Unexpected{grid.error()};
  std::string rows;
  for (std::size_t t = 0; t < chunk.targets; ++t) {
    for (std::size_t k = 0; k < plan_.methods.size(); ++k) {
      append_trial_row(rows, plan_, cell, chunk.map, chunk.first_target + t, grid->at(t, k));
    }
  }
  return rows;
}

}  // namespace landsite::campaign
