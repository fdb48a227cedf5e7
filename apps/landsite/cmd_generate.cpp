// `landsite generate OUTPUT [--count N] [--region X0,Y0,X1,Y1] [--alpha A] [--r-min R]
// [--r-max R] [--vertices MIN,MAX] [--seed S] [--decimals D] [--target X,Y]
// [--lander-from SCENARIO] [--name TEXT]`: writes a power-law boulder field as a scenario file
// (FORMATS.md), atomically; OUTPUT "-" prints it instead.
// `landsite generate --dem OUT.tif --size W,H --cell C [--seed S] [--boulder-alpha A]`: writes
// synthetic small-body terrain as a GeoTIFF DEM instead (docs/terrain.md "Synthetic terrain").

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "generate/terrain_dem.hpp"
#include "landsite/generate.hpp"
#include "landsite/io.hpp"
#include "landsite/raster.hpp"

namespace landsite::cli {
namespace {

struct GenerateOptions {
  std::string output;
  std::string region = "0,0,200,200";
  std::string vertices = "5,9";
  std::string target;
  std::string lander_from;
  BoulderFieldSettings settings;
  std::string dem;  ///< --dem: write a DEM instead of a scenario
  std::string size = "256,256";
  DemSettings dem_settings;
};

// "a,b,c,..." -> exactly `count` finite numbers (parse_numbers), or nothing.
std::optional<std::vector<double>> numbers(const std::string& text, std::size_t count) {
  auto out = parse_numbers(text);
  if (!out || out->size() != count) return std::nullopt;
  return out;
}

// The command-line option behind a BoulderFieldSettings field named in an error.
std::string option_name(const std::string& item) {
  if (item == "r_min") return "r-min";
  if (item == "r_max") return "r-max";
  if (item == "min_vertices" || item == "max_vertices") return "vertices";
  return item;
}

int run_generate_dem(GenerateOptions& o) {
  DemSettings& s = o.dem_settings;
  s.seed = o.settings.seed;
  const auto size = numbers(o.size, 2);
  const auto whole = [](double v) { return std::abs(v) <= 1e6 && v == std::round(v); };
  if (!size || !whole((*size)[0]) || !whole((*size)[1])) {
    report_usage(fmt::format("--size: '{}' is not two whole numbers W,H", o.size));
    return kExitBadInput;
  }
  s.width = static_cast<int>((*size)[0]);
  s.height = static_cast<int>((*size)[1]);
  auto dem = generate_dem(s);
  if (!dem) {
    const Error& e = dem.error();
    std::string option = e.item == "boulder_alpha" ? "boulder-alpha" : e.item;
    report_usage(fmt::format("--{}: {}", option, e.detail));
    return kExitBadInput;
  }
  if (auto err = write_dem_geotiff(o.dem, dem->grid); !err) {
    report_error(o.dem, err.error());
    return kExitBadInput;
  }
  fmt::print("{}: {} x {} cells of {:g}, {} craters, {} boulders, seed {}\n", o.dem, s.width,
             s.height, s.cell, dem->craters.size(), dem->boulders.size(), s.seed);
  return kExitOk;
}

int run_generate(GenerateOptions& o) {
  if (!o.dem.empty()) {
    if (!o.output.empty()) {
      report_usage("give either OUTPUT (a boulder-field scenario) or --dem (a DEM), not both");
      return kExitBadInput;
    }
    return run_generate_dem(o);
  }
  if (o.output.empty()) {
    report_usage("OUTPUT is required (or --dem FILE for a DEM)");
    return kExitBadInput;
  }
  BoulderFieldSettings& s = o.settings;
  const auto region = numbers(o.region, 4);
  if (!region) {
    report_usage(fmt::format("--region: '{}' is not four numbers X0,Y0,X1,Y1", o.region));
    return kExitBadInput;
  }
  s.region = {{(*region)[0], (*region)[1]}, {(*region)[2], (*region)[3]}};
  const auto vertices = numbers(o.vertices, 2);
  const auto whole = [](double v) { return std::abs(v) <= 1e6 && v == std::round(v); };
  if (!vertices || !whole((*vertices)[0]) || !whole((*vertices)[1])) {
    report_usage(fmt::format("--vertices: '{}' is not two whole numbers MIN,MAX", o.vertices));
    return kExitBadInput;
  }
  s.min_vertices = static_cast<int>((*vertices)[0]);
  s.max_vertices = static_cast<int>((*vertices)[1]);
  if (!o.target.empty()) {
    const auto t = parse_point(o.target);
    if (!t) {
      report_usage(fmt::format("--target: '{}' is not two numbers X,Y", o.target));
      return kExitBadInput;
    }
    s.target = *t;
  }
  if (!o.lander_from.empty()) {
    const auto from = load_scenario_or_report(o.lander_from);
    if (!from) return kExitBadInput;
    s.lander = from->lander;
  }
  auto field = generate_boulder_field(s);
  if (!field) {
    const Error& e = field.error();
    report_usage(fmt::format("--{}: {}", option_name(e.item), e.detail));
    return kExitBadInput;
  }
  const std::string text = scenario_to_json_text(field->scenario);
  if (o.output == "-") {
    fmt::print("{}", text);
    return kExitOk;
  }
  if (auto err = write_file_atomically(o.output, text); !err) {
    report_error(o.output, err.error());
    return kExitBadInput;
  }
  fmt::print("{}: {} hazards on [{:g}, {:g}] x [{:g}, {:g}], seed {}\n", o.output,
             field->scenario.hazards.size(), s.region.min.x, s.region.max.x, s.region.min.y,
             s.region.max.y, s.seed);
  return kExitOk;
}

}  // namespace

void register_generate(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* cmd = root.add_subcommand(
      "generate", "write a boulder-field scenario: power-law sizes N(>r) ~ r^-alpha");
  cmd->add_option("output", o->output, "scenario JSON to write ('-': print it)");
  cmd->add_option("--count", o->settings.count, "number of hazards")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--region", o->region, "the region X0,Y0,X1,Y1")->capture_default_str();
  cmd->add_option("--alpha", o->settings.alpha, "cumulative size-frequency slope alpha")
      ->capture_default_str();
  cmd->add_option("--r-min", o->settings.r_min, "smallest boulder radius")->capture_default_str();
  cmd->add_option("--r-max", o->settings.r_max, "largest boulder radius")->capture_default_str();
  cmd->add_option("--vertices", o->vertices, "vertices drawn per boulder MIN,MAX")
      ->capture_default_str();
  cmd->add_option("--seed", o->settings.seed, "random seed (same seed, same file)")
      ->capture_default_str();
  cmd->add_option("--decimals", o->settings.decimals, "decimals of the written coordinates")
      ->capture_default_str();
  cmd->add_option("--target", o->target, "desired landing location X,Y (default: the centre)");
  cmd->add_option("--lander-from", o->lander_from,
                  "take the lander from this scenario (default: the paper's four-legged one)");
  cmd->add_option("--name", o->settings.name, "the scenario's name");
  cmd->add_option("--dem", o->dem, "write synthetic small-body terrain to this GeoTIFF instead")
      ->check(non_empty("a file name"));
  cmd->add_option("--size", o->size, "with --dem: cells W,H")->capture_default_str();
  cmd->add_option("--cell", o->dem_settings.cell, "with --dem: cell side (metres)")
      ->capture_default_str();
  cmd->add_option("--boulder-alpha", o->dem_settings.boulder_alpha,
                  "with --dem: boulder sizes N(>D) ~ D^-alpha (Bennu 2.9, Ryugu 2.65, Itokawa 3.1)")
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_generate(*o); });
}

}  // namespace landsite::cli
