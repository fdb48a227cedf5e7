#pragma once
/// \file io.hpp
/// Files of the public contract (FORMATS.md): scenario JSON, targets CSV, result records.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"

namespace landsite {

/// Options of the scenario loader.
struct LoadOptions {
  /// Reserved for non-convex decomposition; with false a non-convex polygon is an error.
  bool decompose_nonconvex = false;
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

/// Parses targets CSV: one `x,y` per line; blank lines and `#` lines skipped. Errors name the
/// line (`line 4`).
Expected<std::vector<Vec2>> parse_targets(std::string_view text);
Expected<std::vector<Vec2>> load_targets(const std::filesystem::path& path);

/// One result record as a single-line JSON object (FORMATS.md "Result record").
std::string result_to_json(const SolveResult& result, const Scenario& scenario);

/// The record of `landsite verify --json` for `report` at `pose`, one line (FORMATS.md
/// "Verify record").
std::string verify_to_json(const Pose2& pose, const VerifyReport& report);

/// Reads a whole file; kIo error naming the reason (missing, a directory, unreadable).
Expected<std::string> read_file(const std::filesystem::path& path);

/// Writes a whole file atomically (temporary file then rename), so that a failed command
/// leaves nothing half-written.
std::optional<Error> write_file_atomically(const std::filesystem::path& path,
                                           std::string_view contents);

}  // namespace landsite
