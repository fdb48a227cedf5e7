#pragma once
// A campaign plan (docs/campaigns.md "The plan"): maps, landers, methods and option sets, and
// how many targets each map gets. The plan expands to a grid of cells, one per (map entry,
// lander, option set); a cell holds one map per seed of its map entry, and every map gets the
// same number of targets. A trial is (cell, map, target index); its target depends only on the
// plan and that identity (trial_target), so that any process can run any trial.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/generate.hpp"
#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::campaign {

/// What a terrain map entry was made from (docs/campaigns.md "Terrain maps"): the raster is
/// vectorised once, when the plan is read, into the entry's `scenario`.
struct TerrainMap {
  std::filesystem::path input;  ///< the raster, as found from the plan's folder
  double lander_radius = 0.0;   ///< of the lander it was vectorised for (region, window)
  std::size_t hazard_cells = 0;
  std::size_t polygons = 0;
  std::size_t pieces = 0;  ///< convex pieces the solvers see
};

/// One entry of "maps": a scenario file or a terrain raster (one map each) or boulder-field
/// settings with a seed range (one map per seed).
struct MapSource {
  std::string name;
  std::optional<Scenario> scenario;   ///< a scenario file or a vectorised raster, made at reading
  std::optional<TerrainMap> terrain;  ///< set for a terrain raster
  std::optional<BoulderFieldSettings> field;  ///< generated maps; the seed is set per map
  std::uint64_t first_seed = 0;               ///< generated maps: seeds first..last (inclusive)
  std::uint64_t last_seed = 0;

  /// How many maps the entry stands for: 1 for a scenario file or a raster, the seeds otherwise.
  [[nodiscard]] std::size_t map_count() const noexcept;
  /// The region of its maps (the targets are drawn in it).
  [[nodiscard]] Box2 region() const noexcept;
};

/// One entry of "landers". Empty `pieces`: the map's own lander (a scenario file's, or the
/// generator's default, the paper's).
struct LanderSpec {
  std::string name;
  std::vector<ConvexPolygon> pieces;
};

/// One entry of "option_sets": solve settings for every method of the cell.
struct OptionSet {
  std::string name;
  SolveSettings settings;
  std::vector<std::pair<std::string, std::string>> given;  ///< the keys and values, as text
};

/// A validated plan.
struct Plan {
  std::string name;
  std::vector<MapSource> maps;
  std::vector<LanderSpec> landers;
  std::vector<Method> methods;
  std::vector<OptionSet> option_sets;
  std::size_t targets_per_map = 0;
  std::uint64_t target_seed = 0;
  std::size_t chunk_targets = 16;  ///< targets per chunk (the unit handed out and committed)
  /// FNV-1a (64 bits, hex) of the plan text, the effective targets per map and every file the
  /// plan reads: a folder made from another plan is recognised by it.
  std::string hash;
};

/// A cell of the grid.
struct Cell {
  std::size_t map_source = 0;
  std::size_t lander = 0;
  std::size_t option_set = 0;
};

/// The cells, map entry major, then lander, then option set.
std::vector<Cell> cells_of(const Plan& plan);

/// The text of a cell for tables: "map / lander / option set".
std::string cell_name(const Plan& plan, const Cell& cell);

/// The seed of map `map` of a map entry (its first seed + map), 0 for a scenario file or raster.
std::uint64_t map_seed(const MapSource& source, std::size_t map) noexcept;

/// The target of trial (cell, map, target): uniform in the map entry's region (x then y, by
/// experiments::UniformRng) from a seed mixed (splitmix64) from the plan's target seed, the map
/// entry, the map and the target index. The cell enters only through its map entry, so that
/// every lander and option set of one map meets the same targets (paired comparisons).
Vec2 trial_target(const Plan& plan, const Cell& cell, std::size_t map, std::size_t target);

/// The scenario of map `map` of `cell`: the map entry's scenario or generated field, with the
/// cell's lander. Fails only if the generator fails (the plan reader tried every setting).
Expected<Scenario> cell_scenario(const Plan& plan, const Cell& cell, std::size_t map);

/// Reads and checks a plan file. Paths in it are relative to the plan's folder. Every error is
/// kUsage or kIo with the item named (`maps[2].seeds`, `option_sets[0].margin`), found before
/// any trial runs: unknown keys, empty lists, missing or bad files, an empty seed range, unknown
/// methods or options, terrain options `landsite terrain` would refuse, a raster its reader
/// refuses. Terrain rasters are vectorised here, once. `targets_per_map` overrides the plan's
/// own number when given.
Expected<Plan> read_plan(const std::filesystem::path& path,
                         std::optional<std::size_t> targets_per_map = std::nullopt);

}  // namespace landsite::campaign
