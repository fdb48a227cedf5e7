#pragma once
/// \file frontend.hpp
/// What every way in to landsite shares (docs/design.md "Front ends"): the command line, the
/// server, the Python module and campaign plans read scenarios, apply solve options, solve and
/// build records through these functions only, so that the same scenario, target, method and
/// options give the same record whichever way they came in (time_ms aside). Each front end keeps
/// only what is its own: argument syntax and help, HTTP, Python conversions, plan files.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/io.hpp"
#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"
#include "landsite/solve.hpp"

namespace landsite {

/// A scenario file as every front end reads it: scenario JSON whose `hazards` entries may name
/// GIS layers ({"file": ...}, FORMATS.md "GIS layers"). Errors name the item (`hazards[3]`)
/// and the reason; the caller adds the path.
Expected<LoadedScenario> read_scenario(const std::filesystem::path& path);

/// Appends the polygons of each GIS layer of `layers` to the scenario's hazards, as decomposed
/// shapes (`landsite solve --hazards`). An error's item starts with the layer's file
/// (`rocks.shp: feature 12`): the caller knows only the list.
Expected<void> add_hazard_layers(Scenario& scenario, std::span<const std::filesystem::path> layers);

/// Applies solve option `key` (the option table's name, landsite/options.hpp, without dashes)
/// given as command-line text. Errors (kUsage): an unknown key (the detail lists the options),
/// a bad value (item "--key", the detail says what was expected).
Expected<void> apply_option(SolveSettings& settings, std::string_view key, std::string_view text);

/// One solve and its whole record (FORMATS.md "Result record"): planner.solve, and the counts
/// of a map whose shapes were decomposed (`hazard_shapes`, `hazard_pieces`).
SolveResult solve_record(Planner& planner, Vec2 target, const SolveSettings& settings);

/// Planners of one scenario, one per worker thread, each built on its worker's first item (a
/// worker left without work builds nothing) and kept for later calls.
class PlannerSet {
 public:
  /// `scenario` must outlive the set; `size` >= 1 workers.
  PlannerSet(const Scenario& scenario, std::size_t size);

  [[nodiscard]] std::size_t size() const noexcept { return planners_.size(); }
  /// How many of the planners are built.
  [[nodiscard]] std::size_t built() const noexcept;
  /// At least `size` workers; the planners built so far are kept.
  void grow(std::size_t size);
  /// Worker w's planner, built now if it is not.
  Planner& at(std::size_t worker);

 private:
  const Scenario& scenario_;
  std::vector<std::optional<Planner>> planners_;
};

/// Called on the calling thread about ten times a second while targets are solved, and once at
/// the end: `done` of `total` items are complete.
using SolveProgress = std::function<void(std::size_t done, std::size_t total)>;

/// solve_record for every target, in target order, on the first `threads` planners of the set
/// (at most its size; one thread each, each taking the next target not yet taken). The records
/// do not depend on the number of threads (time_ms aside) while no solve reaches its time
/// limit. An exception of a solve (out of memory) is rethrown once every thread has stopped.
std::vector<SolveResult> solve_targets(PlannerSet& planners, std::span<const Vec2> targets,
                                       const SolveSettings& settings, std::size_t threads,
                                       const SolveProgress& progress = {});

}  // namespace landsite
