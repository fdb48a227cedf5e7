// `landsite terrain INPUT -o SCENARIO.json [--max-slope DEG] [--max-roughness M] [--window M]
// [--mask] [--threshold T] [--lander FILE] [--target X,Y] [--margin M] [--simplify R]
// [--hazard-raster OUT.tif] [--svg FILE] [--name TEXT]`: a DEM or a hazard raster in, a
// scenario out (docs/terrain.md). Every output is written only when the whole chain succeeded.

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/generate.hpp"
#include "landsite/io.hpp"
#include "landsite/raster.hpp"

namespace landsite::cli {
namespace {

struct TerrainOptions {
  std::string input;
  std::string output;
  std::optional<double> window;
  std::optional<double> threshold;
  std::string lander;
  std::string target;
  std::string hazard_raster;
  std::string svg;
  TerrainJob job;
};

// The option behind an item of the library's usage errors.
std::string option_name(const std::string& item) {
  std::string s = item;
  for (char& c : s) c = c == '_' ? '-' : c;
  return "--" + s;
}

// The lander of `--lander FILE` (parse_lander: a scenario or lander file).
std::optional<std::vector<ConvexPolygon>> load_lander(const std::string& path) {
  const auto text = read_file(path);
  if (!text) {
    report_error(path, text.error());
    return std::nullopt;
  }
  auto lander = parse_lander(*text);
  if (!lander) {
    report_error(path, lander.error());
    return std::nullopt;
  }
  return std::move(*lander);
}

// A bar on stderr while it is a terminal; nothing otherwise.
class ProgressBar {
 public:
  ProgressBar() : on_(::isatty(STDERR_FILENO) == 1) {}
  void update(std::string_view stage, double fraction) {
    if (!on_) return;
    const int pct = static_cast<int>(fraction * 100.0);
    if (stage == stage_ && pct == pct_) return;
    stage_ = stage;
    pct_ = pct;
    const int filled = pct * 30 / 100;
    fmt::print(stderr, "\rlandsite terrain: {:<9} [{:<30}] {:3d}%", stage, std::string(filled, '#'),
               pct);
    std::fflush(stderr);
  }
  void done() {
    if (on_ && !stage_.empty()) fmt::print(stderr, "\r{:<60}\r", "");
  }

 private:
  bool on_;
  std::string stage_;
  int pct_ = -1;
};

void print_report(const std::string& output, const TerrainReport& r, double write_s) {
  const double total_cells = static_cast<double>(r.grid.cells());
  fmt::print("{}: {} hazard cells of {} ({:.1f}%)", output, r.hazard_cells, r.grid.cells(),
             100.0 * static_cast<double>(r.hazard_cells) / total_cells);
  if (r.window > 0.0) {
    fmt::print(
        "; flagged by the detector (window {:g}): {} nodata, {} without a plane, {} slope, "
        "{} roughness",
        r.window, r.counts.nodata, r.counts.no_plane, r.counts.slope, r.counts.roughness);
  }
  fmt::print(
      "\n  hazard cell area {:.6g}, polygon area {:.6g} (+{:.2f}%), {} polygons with {} "
      "holes and {} vertices, {} convex pieces\n",
      r.hazard_cell_area, r.polygon_area, r.added_pct, r.polygons, r.holes, r.vertices, r.pieces);
  fmt::print(
      "  seconds: read {:.3f}, detect {:.3f}, vectorise {:.3f}, simplify {:.3f}, decompose "
      "{:.3f}, write {:.3f}\n",
      r.times.read, r.times.detect, r.times.vectorise, r.times.simplify, r.times.decompose,
      write_s);
}

int run_terrain_command(TerrainOptions& o) {
  TerrainJob& job = o.job;
  job.input = o.input;
  job.threshold = o.threshold;
  if (o.window) job.detection.window = *o.window;
  if (o.window && !(*o.window > 0.0)) {
    report_usage(fmt::format("--window: {} is not a positive length", *o.window));
    return kExitBadInput;
  }
  if (!o.target.empty()) {
    const auto t = parse_point(o.target);
    if (!t) {
      report_usage(fmt::format("--target: '{}' is not two numbers X,Y", o.target));
      return kExitBadInput;
    }
    job.target = *t;
  }
  if (!o.lander.empty()) {
    auto lander = load_lander(o.lander);
    if (!lander) return kExitBadInput;
    job.lander = std::move(*lander);
  } else {
    job.lander = paper_lander();
  }

  ProgressBar bar;
  auto result = run_terrain(job, [&bar](std::string_view s, double f) { bar.update(s, f); });
  bar.done();
  if (!result) {
    const Error& e = result.error();
    if (e.code == ErrorCode::kUsage) {
      report_usage(fmt::format("{}: {}", option_name(e.item), e.detail));
    } else {
      report_error(o.input, e);
    }
    return kExitBadInput;
  }

  const auto t0 = std::chrono::steady_clock::now();
  std::optional<std::string> svg;
  if (!o.svg.empty()) {
    auto picture = terrain_preview_svg(*result);
    if (!picture) {
      report_error(o.svg, picture.error());
      return kExitBadInput;
    }
    svg = std::move(*picture);
  }
  const std::string text = scenario_to_json_text(result->scenario);
  // The scenario last: a reader that finds it finds the raster and the picture beside it.
  if (!o.hazard_raster.empty()) {
    if (auto err = write_mask_geotiff(o.hazard_raster, result->decision); !err) {
      report_error(o.hazard_raster, err.error());
      return kExitBadInput;
    }
  }
  if (svg) {
    if (auto err = write_file_atomically(o.svg, *svg); !err) {
      report_error(o.svg, err.error());
      return kExitBadInput;
    }
  }
  if (auto err = write_file_atomically(o.output, text); !err) {
    report_error(o.output, err.error());
    return kExitBadInput;
  }
  const double write_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_report(o.output, result->report, write_s);
  return kExitOk;
}

}  // namespace

void register_terrain(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<TerrainOptions>();
  CLI::App* cmd = root.add_subcommand(
      "terrain", "a DEM or hazard raster (any format GDAL reads) to a scenario (docs/terrain.md)");
  cmd->add_option("input", o->input, "the raster: heights in map units, or hazards with --mask")
      ->required()
      ->check(non_empty("a raster file"));
  cmd->add_option("-o,--output", o->output, "scenario JSON to write")
      ->required()
      ->check(non_empty("a file name"));
  cmd->add_option("--max-slope", o->job.detection.max_slope_deg,
                  "a plane steeper than this (degrees) is a hazard")
      ->capture_default_str();
  cmd->add_option("--max-roughness", o->job.detection.max_roughness,
                  "a height farther than this from the plane is a hazard")
      ->capture_default_str();
  cmd->add_option("--window", o->window,
                  "side of the square window of the plane fit (default: the lander's enclosing "
                  "diameter)");
  cmd->add_flag("--mask", o->job.mask, "the input is a hazard raster: nonzero cells are hazards");
  cmd->add_option("--threshold", o->threshold, "with --mask: cells above this value are hazards");
  cmd->add_option("--lander", o->lander,
                  "scenario or lander JSON whose lander is used (default: the four-legged one)")
      ->check(non_empty("a file name"));
  cmd->add_option("--target", o->target, "desired landing location X,Y (default: the centre)")
      ->check(non_empty("X,Y"));
  cmd->add_option("--margin", o->job.margin, "grow every hazard by this distance")
      ->capture_default_str();
  cmd->add_option("--simplify", o->job.simplify,
                  "area the outward simplification may add, as a fraction of the hazard area")
      ->capture_default_str();
  cmd->add_option("--hazard-raster", o->hazard_raster,
                  "write the per-cell hazard decision (GeoTIFF, same grid)")
      ->check(non_empty("a file name"));
  cmd->add_option("--svg", o->svg, "write a preview: hillshade, hazard cells, hazard polygons")
      ->check(non_empty("a file name"));
  cmd->add_option("--name", o->job.name, "the scenario's name");
  cmd->callback([o, &exit_code] { exit_code = run_terrain_command(*o); });
}

}  // namespace landsite::cli
