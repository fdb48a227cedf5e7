// The front-end layer (landsite/frontend.hpp): one reader of scenarios, one mapping of option
// keys, one record builder and one pool of planners for every way in.

#include "landsite/frontend.hpp"

#include <algorithm>
#include <string>

#include "core/parallel.hpp"
#include "frontend/json_options.hpp"
#include "io/json_reader.hpp"
#include "landsite/gis.hpp"
#include "landsite/options.hpp"

namespace landsite {
namespace {

// A map whose shapes were decomposed (docs/shapes.md) says how many convex pieces the solver
// saw: the count that drives solve time.
void add_shape_counters(SolveResult& r, const Scenario& s) {
  if (s.hazard_shapes.empty() || s.hazard_shapes.size() == s.hazards.size()) return;
  r.set_counter("hazard_shapes", static_cast<double>(s.hazard_shapes.size()));
  r.set_counter("hazard_pieces", static_cast<double>(s.hazards.size()));
}

std::string option_names() {
  std::string known;
  for (const OptionInfo& o : solve_options()) {
    known += (known.empty() ? "" : ", ") + std::string(o.name);
  }
  return known;
}

Unexpected unknown_option(std::string item) {
  return make_error(ErrorCode::kUsage, std::move(item),
                    "unknown option (the options are: " + option_names() + ")");
}

// The error with its file in front of the item: "FILE: item: reason".
Unexpected in_file(const std::filesystem::path& file, const Error& e) {
  const std::string name = file.string();
  return Unexpected{Error{e.code, e.item.empty() ? name : name + ": " + e.item, e.detail}};
}

}  // namespace

Expected<LoadedScenario> read_scenario(const std::filesystem::path& path) {
  return load_scenario_with_gis(path);
}

Expected<void> add_hazard_layers(Scenario& scenario,
                                 std::span<const std::filesystem::path> layers) {
  for (const std::filesystem::path& layer : layers) {
    if (auto added = add_gis_hazards(scenario, layer); !added) return in_file(layer, added.error());
  }
  return {};
}

Expected<void> apply_option(SolveSettings& settings, std::string_view key, std::string_view text) {
  const OptionInfo* option = find_solve_option(key);
  if (option == nullptr) return unknown_option("--" + std::string(key));
  return option->set(settings, text);
}

namespace frontend {

Expected<std::string> apply_json_option(SolveSettings& settings, std::string_view key,
                                        const nlohmann::json& value, const std::string& item) {
  // The key first: an unknown key is the news, whatever its value.
  const OptionInfo* option = find_solve_option(key);
  if (option == nullptr) return unknown_option(item);
  // A list option's value name is comma-separated ("A,B[,ANGLE_DEG]"), and its JSON an array.
  auto text = json::read_option_text(value, item, option->takes_list());
  if (!text) return Unexpected{text.error()};
  if (auto set = option->set(settings, *text); !set) {
    // The option layer quotes the value as given: cut it, it may come from any bytes.
    return make_error(set.error().code, item,
                      json::printable(set.error().detail, json::kMaxReason));
  }
  return text;
}

}  // namespace frontend

SolveResult solve_record(Planner& planner, Vec2 target, const SolveSettings& settings) {
  SolveResult r = planner.solve(target, settings);
  add_shape_counters(r, planner.scenario());
  return r;
}

PlannerSet::PlannerSet(const Scenario& scenario, std::size_t size)
    : scenario_(scenario), planners_(std::max<std::size_t>(size, 1)) {}

std::size_t PlannerSet::built() const noexcept {
  return static_cast<std::size_t>(std::count_if(planners_.begin(), planners_.end(),
                                                [](const auto& p) { return p.has_value(); }));
}

void PlannerSet::grow(std::size_t size) {
  if (size > planners_.size()) planners_.resize(size);
}

Planner& PlannerSet::at(std::size_t worker) {
  std::optional<Planner>& p = planners_.at(worker);
  if (!p) p.emplace(scenario_);
  return *p;
}

std::vector<SolveResult> solve_targets(PlannerSet& planners, std::span<const Vec2> targets,
                                       const SolveSettings& settings, std::size_t threads,
                                       const SolveProgress& progress) {
  std::vector<SolveResult> records(targets.size());
  parallel_for(
      targets.size(), std::min(threads, planners.size()),
      [&](std::size_t worker, std::size_t i) {
        records[i] = solve_record(planners.at(worker), targets[i], settings);
      },
      progress);
  return records;
}

}  // namespace landsite
