// `landsite convert IN -o OUT`: a scenario file to GeoJSON layers (region, hazards as drawn,
// lander at the origin, target) to look at in a GIS tool, or such a GeoJSON file back into a
// scenario file (FORMATS.md "GeoJSON"). The direction follows the extensions.

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/gis.hpp"
#include "landsite/io.hpp"

namespace landsite::cli {
namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
};

bool is_geojson(const std::filesystem::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".geojson";
}

int run_convert(const ConvertOptions& o) {
  const bool from_geojson = is_geojson(o.input);
  const bool to_geojson = is_geojson(o.output);
  if (from_geojson == to_geojson) {
    report_usage(
        "convert goes from a scenario (.json) to GeoJSON (.geojson) or back: give one of each");
    return kExitBadInput;
  }
  std::string text;
  if (to_geojson) {
    const auto scenario = load_scenario_or_report(o.input);
    if (!scenario) return kExitBadInput;
    text = scenario_to_geojson(*scenario);
  } else {
    Expected<std::string> in = read_file(o.input);
    if (!in) {
      report_error(o.input, in.error());
      return kExitBadInput;
    }
    Expected<LoadedScenario> loaded = parse_scenario_geojson(*in);
    if (!loaded) {
      report_error(o.input, loaded.error());
      return kExitBadInput;
    }
    for (const std::string& w : loaded->warnings) {
      fmt::print(stderr, "landsite: warning: {}: {}\n", o.input, w);
    }
    text = scenario_to_json_text(loaded->scenario);
  }
  if (auto err = write_file_atomically(o.output, text); !err) {
    report_error(o.output, err.error());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void register_convert(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* cmd = root.add_subcommand(
      "convert", "a scenario to GeoJSON layers (-o OUT.geojson), or GeoJSON back (-o OUT.json)");
  cmd->add_option("input", o->input, "scenario JSON or GeoJSON")->required();
  cmd->add_option("-o,--output", o->output, "output file: .geojson or .json")->required();
  cmd->callback([o, &exit_code] { exit_code = run_convert(*o); });
}

}  // namespace landsite::cli
