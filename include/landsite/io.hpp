#pragma once
/// \file io.hpp
/// Files of the public contract (FORMATS.md): scenario JSON, targets CSV, result records.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/verify.hpp"

namespace landsite {

/// One polygon of a GIS layer: its shape and the feature it came from ("feature 12"), for
/// messages.
struct LayerShape {
  Shape shape;
  std::string feature;
};

/// Reads the polygons of a GIS vector layer (`layer` empty: the file's first layer). The GIS
/// library (landsite/gis.hpp, GDAL) provides one; errors name the feature, the caller the file.
using LayerReader = std::function<Expected<std::vector<LayerShape>>(
    const std::filesystem::path& path, const std::string& layer)>;

/// Options of the scenario loader.
struct LoadOptions {
  /// Hazards and lander pieces of any shape are decomposed into convex pieces (docs/shapes.md);
  /// with false only convex polygons without holes are accepted, each kept as given.
  bool decompose_nonconvex = true;
  /// Folder that relative paths of hazards entries {"file": ...} are taken from; load_scenario
  /// sets it to the scenario file's folder when empty.
  std::filesystem::path base_dir;
  /// Reads hazards entries {"file": ..., "layer": ...}; unset (a loader without GIS), such an
  /// entry is an error that says so.
  LayerReader read_layer;
};

/// A parsed scenario and the warnings it raised (unknown keys, ...).
struct LoadedScenario {
  Scenario scenario;
  std::vector<std::string> warnings;
};

/// Parses scenario JSON text. Errors name the item (`hazards[3]`, `region.min`) and the reason;
/// the caller prefixes the file name.
Expected<LoadedScenario> parse_scenario(std::string_view text, const LoadOptions& options = {});

/// Reads and parses a scenario file; error items are prefixed with nothing, the detail says
/// what failed (the caller adds the path).
Expected<LoadedScenario> load_scenario(const std::filesystem::path& path,
                                       const LoadOptions& options = {});

/// The lander of a scenario file's text ({"lander": [...], ...}: only "lander" is read, so the
/// rest of the file does not matter) or of a lander file (that object with only "lander", or a
/// bare list of convex polygons): `landsite terrain --lander`, a campaign's terrain maps.
/// Errors name the item (`lander[2]`); the caller adds the file name.
Expected<std::vector<ConvexPolygon>> parse_lander(std::string_view text);

/// Parses targets CSV: one `x,y` per line; blank lines and `#` lines skipped. Errors name the
/// line (`line 4`).
Expected<std::vector<Vec2>> parse_targets(std::string_view text);
Expected<std::vector<Vec2>> load_targets(const std::filesystem::path& path);

/// One result record as a single-line JSON object (FORMATS.md "Result record").
std::string result_to_json(const SolveResult& result, const Scenario& scenario);
/// The same record for a person: several lines, no trailing newline.
std::string result_to_text(const SolveResult& result, const Scenario& scenario);

/// A result as a GeoJSON FeatureCollection (FORMATS.md "GeoJSON"): the target and F as Points,
/// every placed footprint piece (the alternatives' too) as Polygons, the record's fields as the
/// properties of F; coordinates in the scenario's units.
std::string result_to_geojson(const SolveResult& result, const Scenario& scenario);

/// A scenario as GeoJSON layers (property "layer": region, hazard, lander at the origin,
/// target), hazards as given with their convex piece counts ("pieces").
std::string scenario_to_geojson(const Scenario& scenario);

/// The other way: a FeatureCollection with those layers back into a scenario (features without
/// a layer are hazards; F and footprint layers are ignored with a warning).
Expected<LoadedScenario> parse_scenario_geojson(std::string_view text,
                                                const LoadOptions& options = {});

/// What a scenario file holds (FORMATS.md "Scenario file") before it is read: shapes of any
/// kind, not yet validated or decomposed. A shape without holes is written as a vertex list,
/// one with holes as {"outer": ..., "holes": ...}.
struct ScenarioShapes {
  std::string name;
  Box2 region;
  std::vector<Shape> lander;
  std::vector<Shape> hazards;
  std::optional<Vec2> target;
  std::optional<Vec2> weights;  ///< unset: not written (a reader takes [1, 1])
};

/// The scenario's shapes as given (its convex pieces where it kept none), target and weights.
ScenarioShapes shapes_as_given(const Scenario& scenario);
/// The same with every lander and hazard list as its convex pieces, the polygons the solvers
/// see, one vertex list each.
ScenarioShapes convex_pieces(const Scenario& scenario);

/// A scenario file's text: one polygon per line, numbers in their shortest round-trip form, so
/// that reading the text gives back the same doubles.
std::string scenario_to_json_text(const ScenarioShapes& shapes);
/// The same for `shapes_as_given(scenario)`.
std::string scenario_to_json_text(const Scenario& scenario);

/// Reads `shapes` as parse_scenario reads the text `scenario_to_json_text(shapes)`: the same
/// checks, the same errors, the same scenario, without the text.
Expected<LoadedScenario> scenario_from_shapes(ScenarioShapes shapes,
                                              const LoadOptions& options = {});

/// The record of `landsite verify --json` for `report` at `pose`, one line (FORMATS.md
/// "Verify record").
std::string verify_to_json(const Pose2& pose, const VerifyReport& report, const Scenario& scenario);

/// Reads a whole file; kIo error naming the reason (missing, a directory, unreadable).
Expected<std::string> read_file(const std::filesystem::path& path);

/// Writes a whole file atomically (temporary file then rename), so that a failed command
/// leaves nothing half-written.
Expected<void> write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace landsite
