// Reading a plan file (docs/campaigns.md "The plan"): JSON -> validated Plan. Every check runs
// here, before any trial: a bad plan is found in milliseconds, not after hours of solves.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "campaign/plan.hpp"
#include "frontend/json_options.hpp"
#include "io/json_reader.hpp"
#include "landsite/gis.hpp"
#include "landsite/io.hpp"
#include "landsite/options.hpp"
#include "landsite/raster.hpp"

namespace landsite::campaign {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Thrown inside the reader only, caught by read_plan: the first problem ends the reading.
struct PlanError {
  Error error;
};

[[noreturn]] void fail(ErrorCode code, const std::string& item, const std::string& detail) {
  throw PlanError{Error{code, item, detail}};
}

// Every key of `object` must be one of `allowed`.
void check_keys(const Json& object, const std::string& item,
                std::initializer_list<const char*> allowed) {
  if (!object.is_object()) fail(ErrorCode::kInvalid, item, "must be an object");
  for (const auto& [key, value] : object.items()) {
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
      fail(ErrorCode::kInvalid, item.empty() ? key : item + "." + key,
           fmt::format("unknown key (expected {})", list));
    }
  }
}

const Json& required(const Json& object, const std::string& item, const char* key) {
  const auto it = object.find(key);
  if (it == object.end()) {
    fail(ErrorCode::kInvalid, item.empty() ? key : item + "." + key, "is missing");
  }
  return *it;
}

std::string join(const std::string& item, const std::string& key) {
  return item.empty() ? key : item + "." + key;
}

// FNV-1a, 64 bits: a plan's fingerprint, not a security measure.
std::uint64_t fnv1a(std::string_view text, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

// The FNV-1a of a file's bytes, read in blocks (a raster may be large); nullopt when it cannot
// be read.
std::optional<std::uint64_t> file_digest(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t h = fnv1a({});
  std::array<char, 1 << 16> block{};
  while (in) {
    in.read(block.data(), block.size());
    h = fnv1a(std::string_view(block.data(), static_cast<std::size_t>(in.gcount())), h);
  }
  if (in.bad()) return std::nullopt;
  return h;
}

// The sidecars that make up a Shapefile's content beside the .shp: the index, the attributes,
// the CRS and the attributes' code page. GDAL (shapelib's SHPOpen and DBFOpen, the OGR
// driver's .prj lookup) tries each extension in lower case, then in upper case, and reads the
// first that exists; so does this, so that the fingerprint covers exactly the files GDAL read.
void append_shapefile_sidecars(const fs::path& shp, std::string& files_read) {
  std::string ext = shp.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".shp") return;
  for (const char* sidecar : {"shx", "dbf", "prj", "cpg"}) {
    std::string upper = sidecar;
    std::transform(upper.begin(), upper.end(), upper.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    for (const std::string& e : {std::string(sidecar), upper}) {
      fs::path candidate = shp;
      candidate.replace_extension(e);
      std::error_code ec;
      if (!fs::is_regular_file(candidate, ec)) continue;
      // Labelled, so that bytes moved from one sidecar to another change the fingerprint.
      files_read += fmt::format("|shapefile .{}|", sidecar);
      if (auto bytes = read_file(candidate)) files_read += *bytes;
      break;
    }
  }
}

// Names appear in CSV fields and file names of the report: printable, no separators.
std::string name_of(const Json& v, const std::string& item) {
  if (!v.is_string()) fail(ErrorCode::kInvalid, item, "must be a string");
  const auto s = v.get<std::string>();
  if (s.empty() || s.size() > 60) fail(ErrorCode::kInvalid, item, "must have 1 to 60 characters");
  for (const char c : s) {
    if (c < 0x20 || c > 0x7e || c == ',' || c == '"' || c == '|') {
      fail(ErrorCode::kInvalid, item, "may hold printable characters other than , \" and |");
    }
  }
  return s;
}

double number_of(const Json& v, const std::string& item) {
  if (!v.is_number()) fail(ErrorCode::kInvalid, item, "must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(ErrorCode::kInvalid, item, "must be finite");
  return d;
}

std::uint64_t whole_of(const Json& v, const std::string& item, std::uint64_t lo, std::uint64_t hi) {
  if (!v.is_number_unsigned()) {
    fail(ErrorCode::kInvalid, item, fmt::format("must be a whole number from {} to {}", lo, hi));
  }
  const auto u = v.get<std::uint64_t>();
  if (u < lo || u > hi) {
    fail(ErrorCode::kInvalid, item, fmt::format("must be a whole number from {} to {}", lo, hi));
  }
  return u;
}

const Json& non_empty_array(const Json& v, const std::string& item) {
  if (!v.is_array()) fail(ErrorCode::kInvalid, item, "must be a list");
  if (v.empty()) fail(ErrorCode::kInvalid, item, "is empty: the grid would have no cell");
  return v;
}

// The scenario of a file named in the plan, relative to the plan's folder, with its hazards
// entries {"file": ...} read as GIS layers (docs/FORMATS.md "GIS layers") from the scenario's
// folder. Every file read, the layers too, goes into the plan's fingerprint.
Scenario load_named_scenario(const fs::path& base, const Json& v, const std::string& item,
                             std::string& files_read) {
  if (!v.is_string()) fail(ErrorCode::kInvalid, item, "must be a file name");
  const fs::path path = base / v.get<std::string>();
  auto text = read_file(path);
  if (!text)
    fail(ErrorCode::kIo, item, fmt::format("{}: {}", path.string(), text.error().message()));
  LoadOptions options;
  options.base_dir = path.parent_path();
  options.read_layer = [&files_read](const fs::path& layer_path, const std::string& layer) {
    if (auto bytes = read_file(layer_path)) files_read += *bytes;
    append_shapefile_sidecars(layer_path, files_read);
    return read_gis_layer(layer_path, layer);
  };
  auto loaded = parse_scenario(*text, options);
  if (!loaded) {
    fail(ErrorCode::kInvalid, item, fmt::format("{}: {}", path.string(), loaded.error().message()));
  }
  files_read += *text;
  return std::move(loaded->scenario);
}

BoulderFieldSettings field_of(const Json& g, const std::string& item) {
  check_keys(g, item,
             {"region", "count", "alpha", "r_min", "r_max", "vertices", "decimals", "target"});
  BoulderFieldSettings s;
  if (g.contains("region")) {
    const Json& r = g["region"];
    if (!r.is_array() || r.size() != 4) {
      fail(ErrorCode::kInvalid, join(item, "region"), "must be [x0, y0, x1, y1]");
    }
    const std::string ri = join(item, "region");
    s.region = Box2{{number_of(r[0], ri + "[0]"), number_of(r[1], ri + "[1]")},
                    {number_of(r[2], ri + "[2]"), number_of(r[3], ri + "[3]")}};
  }
  if (g.contains("count")) {
    s.count = static_cast<int>(whole_of(g["count"], join(item, "count"), 0, 10000000));
  }
  if (g.contains("alpha")) s.alpha = number_of(g["alpha"], join(item, "alpha"));
  if (g.contains("r_min")) s.r_min = number_of(g["r_min"], join(item, "r_min"));
  if (g.contains("r_max")) s.r_max = number_of(g["r_max"], join(item, "r_max"));
  if (g.contains("vertices")) {
    const Json& v = g["vertices"];
    if (!v.is_array() || v.size() != 2) {
      fail(ErrorCode::kInvalid, join(item, "vertices"), "must be [min, max]");
    }
    s.min_vertices = static_cast<int>(whole_of(v[0], join(item, "vertices[0]"), 3, 1000));
    s.max_vertices = static_cast<int>(whole_of(v[1], join(item, "vertices[1]"), 3, 1000));
  }
  if (g.contains("decimals")) {
    s.decimals = static_cast<int>(whole_of(g["decimals"], join(item, "decimals"), 0, 12));
  }
  if (g.contains("target")) {
    const Json& t = g["target"];
    if (!t.is_array() || t.size() != 2)
      fail(ErrorCode::kInvalid, join(item, "target"), "must be [x, y]");
    s.target =
        Vec2{number_of(t[0], join(item, "target[0]")), number_of(t[1], join(item, "target[1]"))};
  }
  return s;
}

std::vector<ConvexPolygon> pieces_of(const Json& v, const std::string& item) {
  if (!v.is_array() || v.empty())
    fail(ErrorCode::kInvalid, item, "must be a non-empty list of polygons");
  std::vector<ConvexPolygon> pieces;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string pi = fmt::format("{}[{}]", item, i);
    if (!v[i].is_array()) fail(ErrorCode::kInvalid, pi, "must be a list of [x, y] points");
    std::vector<Vec2> points;
    for (std::size_t k = 0; k < v[i].size(); ++k) {
      const Json& p = v[i][k];
      const std::string pk = fmt::format("{}[{}]", pi, k);
      if (!p.is_array() || p.size() != 2) fail(ErrorCode::kInvalid, pk, "must be [x, y]");
      points.push_back({number_of(p[0], pk + "[0]"), number_of(p[1], pk + "[1]")});
    }
    auto polygon = ConvexPolygon::from_points(points);
    if (!polygon) fail(ErrorCode::kInvalid, pi, polygon.error().message());
    pieces.push_back(std::move(*polygon));
  }
  return pieces;
}

// The lander of a terrain map entry, read as `landsite terrain --lander FILE` reads it
// (parse_lander).
std::vector<ConvexPolygon> terrain_lander_of(const fs::path& base, const Json& v,
                                             const std::string& item, std::string& files_read) {
  if (!v.is_string()) fail(ErrorCode::kInvalid, item, "must be a file name (scenario or lander)");
  const fs::path path = base / v.get<std::string>();
  auto text = read_file(path);
  if (!text) {
    fail(ErrorCode::kIo, item, fmt::format("{}: {}", path.string(), text.error().message()));
  }
  auto lander = parse_lander(*text);
  if (!lander) fail(lander.error().code, item, path.string() + ": " + lander.error().message());
  files_read += *text;
  return std::move(*lander);
}

double lander_radius(const std::vector<ConvexPolygon>& lander) {
  double r = 0.0;
  for (const ConvexPolygon& p : lander) r = std::max(r, p.radius_about({0.0, 0.0}));
  return r;
}

// The keys of a terrain entry: the raster and the options of `landsite terrain` that decide
// the hazards and the region, by their command-line names (docs/terrain.md). Its outputs
// (--output, --hazard-raster, --svg), --name and --target have no meaning in a campaign.
TerrainJob terrain_job_of(const Json& t, const std::string& item, const fs::path& base,
                          std::string& files_read) {
  for (const char* output : {"output", "hazard-raster", "svg", "name", "target"}) {
    if (t.is_object() && t.contains(output)) {
      fail(ErrorCode::kInvalid, join(item, output),
           "is an option of landsite terrain that a campaign does not take: a campaign writes "
           "no per-map files and draws its own targets (docs/campaigns.md \"Terrain maps\")");
    }
  }
  check_keys(t, item,
             {"input", "max-slope", "max-roughness", "window", "mask", "threshold", "lander",
              "margin", "simplify"});
  TerrainJob job;
  const Json& input = required(t, item, "input");
  if (!input.is_string()) fail(ErrorCode::kInvalid, join(item, "input"), "must be a file name");
  job.input = base / input.get<std::string>();
  if (t.contains("max-slope")) {
    job.detection.max_slope_deg = number_of(t["max-slope"], join(item, "max-slope"));
  }
  if (t.contains("max-roughness")) {
    job.detection.max_roughness = number_of(t["max-roughness"], join(item, "max-roughness"));
  }
  if (t.contains("window")) {
    // As on the command line: an unset window is the lander's diameter, a given one positive.
    job.detection.window = number_of(t["window"], join(item, "window"));
    if (!(job.detection.window > 0.0)) {
      fail(ErrorCode::kUsage, join(item, "window"),
           fmt::format("{} is not a positive length", job.detection.window));
    }
  }
  if (t.contains("mask")) {
    if (!t["mask"].is_boolean())
      fail(ErrorCode::kInvalid, join(item, "mask"), "must be true or false");
    job.mask = t["mask"].get<bool>();
  }
  if (t.contains("threshold")) {
    job.threshold = number_of(t["threshold"], join(item, "threshold"));
    if (!job.mask) {
      fail(ErrorCode::kUsage, join(item, "threshold"),
           "applies to a hazard raster only: add \"mask\": true");
    }
  }
  if (t.contains("margin")) job.margin = number_of(t["margin"], join(item, "margin"));
  if (t.contains("simplify")) job.simplify = number_of(t["simplify"], join(item, "simplify"));
  job.lander = t.contains("lander")
                   ? terrain_lander_of(base, t["lander"], join(item, "lander"), files_read)
                   : paper_lander();
  return job;
}

// The raster and every sidecar GDAL reads for it (a .aux.xml, a world file, a .prj), each by
// its name in the raster's folder and the digest of its bytes.
void append_raster_files(const fs::path& raster, const std::string& item, std::string& files_read) {
  for (const fs::path& file : raster_files(raster)) {
    const auto digest = file_digest(file);
    if (!digest) fail(ErrorCode::kIo, item, fmt::format("{}: cannot be read", file.string()));
    files_read += fmt::format("|raster file {}|{:016x}|", file.filename().string(), *digest);
  }
}

// A terrain raster vectorised as `landsite terrain` does (run_terrain), and read as the scenario
// reader reads the file `landsite terrain` writes (scenario_from_shapes: the same checks, and the
// text keeps every double), so the map is that file's scenario, number for number.
MapSource terrain_map_of(const Json& t, const std::string& item, const fs::path& base,
                         std::string& files_read) {
  const TerrainJob job = terrain_job_of(t, item, base, files_read);
  const std::string input_item = join(item, "input");
  std::error_code ec;
  if (!fs::is_regular_file(job.input, ec)) {
    fail(ErrorCode::kIo, input_item, fmt::format("{}: no such file", job.input.string()));
  }
  auto out = run_terrain(job);
  if (!out) {
    const Error& e = out.error();
    if (e.code == ErrorCode::kUsage) {
      std::string key = e.item;
      std::replace(key.begin(), key.end(), '_', '-');
      fail(ErrorCode::kUsage, join(item, key), e.detail);
    }
    fail(e.code, input_item, fmt::format("{}: {}", job.input.string(), e.message()));
  }
  auto loaded = scenario_from_shapes(std::move(out->scenario));
  if (!loaded) {
    fail(ErrorCode::kInvalid, input_item,
         fmt::format("{}: the vectorised scenario is refused: {}", job.input.string(),
                     loaded.error().message()));
  }
  append_raster_files(job.input, input_item, files_read);
  MapSource source;
  source.scenario = std::move(loaded->scenario);
  const TerrainReport& report = out->report;
  source.terrain = TerrainMap{job.input, lander_radius(job.lander), report.hazard_cells,
                              report.polygons, report.pieces};
  return source;
}

MapSource map_of(const Json& m, const std::string& item, const fs::path& base,
                 std::string& files_read) {
  check_keys(m, item, {"name", "scenario", "terrain", "generate", "seeds"});
  const std::string name = name_of(required(m, item, "name"), join(item, "name"));
  const bool file = m.contains("scenario");
  const bool raster = m.contains("terrain");
  const bool generated = m.contains("generate");
  if (int{file} + int{raster} + int{generated} != 1) {
    fail(ErrorCode::kInvalid, item,
         "needs exactly one of \"scenario\", \"terrain\" and \"generate\"");
  }
  if (!generated && m.contains("seeds")) {
    fail(ErrorCode::kInvalid, join(item, "seeds"), "only a generated map has seeds");
  }
  MapSource source;
  if (raster) {
    source = terrain_map_of(m["terrain"], join(item, "terrain"), base, files_read);
    source.name = name;
    return source;
  }
  source.name = name;
  if (file) {
    source.scenario = load_named_scenario(base, m["scenario"], join(item, "scenario"), files_read);
    return source;
  }
  source.field = field_of(m["generate"], join(item, "generate"));
  const Json& seeds = required(m, item, "seeds");
  const std::string si = join(item, "seeds");
  if (!seeds.is_array() || seeds.size() != 2) {
    fail(ErrorCode::kInvalid, si, "must be [first, last] (both included)");
  }
  constexpr auto kMax = std::numeric_limits<std::uint64_t>::max();
  source.first_seed = whole_of(seeds[0], si + "[0]", 0, kMax);
  source.last_seed = whole_of(seeds[1], si + "[1]", 0, kMax);
  if (source.last_seed < source.first_seed) {
    fail(ErrorCode::kInvalid, si,
         fmt::format("is empty: first {} > last {}", source.first_seed, source.last_seed));
  }
  if (source.last_seed - source.first_seed >= 1000000) {
    fail(ErrorCode::kInvalid, si, "holds more than 10^6 seeds");
  }
  // Every setting is tried now (with the first seed): a bad one fails before any work.
  BoulderFieldSettings probe = *source.field;
  probe.seed = source.first_seed;
  if (auto field = generate_boulder_field(probe); !field) {
    fail(ErrorCode::kInvalid, join(item, "generate." + field.error().item), field.error().detail);
  }
  return source;
}

LanderSpec lander_of(const Json& l, const std::string& item, const fs::path& base,
                     std::string& files_read) {
  check_keys(l, item, {"name", "from", "pieces"});
  LanderSpec spec;
  spec.name = name_of(required(l, item, "name"), join(item, "name"));
  if (l.contains("from") == l.contains("pieces")) {
    fail(ErrorCode::kInvalid, item, "needs exactly one of \"from\" and \"pieces\"");
  }
  if (l.contains("pieces")) {
    spec.pieces = pieces_of(l["pieces"], join(item, "pieces"));
    return spec;
  }
  const Json& from = l["from"];
  if (!from.is_string()) {
    fail(ErrorCode::kInvalid, join(item, "from"), "must be \"map\", \"paper\" or a scenario file");
  }
  const auto text = from.get<std::string>();
  if (text == "paper") {
    spec.pieces = paper_lander();
  } else if (text != "map") {
    spec.pieces = load_named_scenario(base, from, join(item, "from"), files_read).lander;
  }
  return spec;
}

OptionSet option_set_of(const Json& o, const std::string& item) {
  if (!o.is_object()) fail(ErrorCode::kInvalid, item, "must be an object");
  OptionSet set;
  set.name = name_of(required(o, item, "name"), join(item, "name"));
  for (const auto& [key, value] : o.items()) {
    if (key == "name") continue;
    const std::string ki = join(item, key);
    auto text = frontend::apply_json_option(set.settings, key, value, ki);
    if (!text) fail(text.error().code, ki, text.error().detail);
    set.given.emplace_back(key, std::move(*text));
  }
  return set;
}

template <class T>
void check_unique_names(const std::vector<T>& list, const std::string& item) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!seen.insert(list[i].name).second) {
      fail(ErrorCode::kInvalid, fmt::format("{}[{}].name", item, i),
           fmt::format("'{}' is used twice", list[i].name));
    }
  }
}

// A raster's region keeps the radius of the lander it was vectorised for from the raster's edge
// (docs/terrain.md "Scenario written"); a larger lander could stand partly beyond the raster,
// on terrain nothing is known of, so a cell may not put one there.
void check_landers_fit_terrain(const Plan& plan) {
  for (std::size_t i = 0; i < plan.maps.size(); ++i) {
    const auto& terrain = plan.maps[i].terrain;
    if (!terrain) continue;
    for (std::size_t l = 0; l < plan.landers.size(); ++l) {
      const double r = lander_radius(plan.landers[l].pieces);
      if (r <= terrain->lander_radius) continue;
      fail(ErrorCode::kInvalid, fmt::format("maps[{}].terrain.lander", i),
           fmt::format("landers[{}] ('{}') reaches {:g} from its origin, farther than the lander "
                       "the raster is vectorised for ({:g}), whose radius the region keeps from "
                       "the raster's edge: name the largest lander here",
                       l, plan.landers[l].name, r, terrain->lander_radius));
    }
  }
}

Plan plan_of(const Json& j, const fs::path& base, std::optional<std::size_t> targets_override) {
  check_keys(j, "", {"name", "maps", "landers", "methods", "option_sets", "targets", "chunk"});
  Plan plan;
  std::string files_read;
  if (j.contains("name")) plan.name = name_of(j["name"], "name");
  const Json& maps = non_empty_array(required(j, "", "maps"), "maps");
  for (std::size_t i = 0; i < maps.size(); ++i) {
    plan.maps.push_back(map_of(maps[i], fmt::format("maps[{}]", i), base, files_read));
  }
  check_unique_names(plan.maps, "maps");
  const Json& landers = non_empty_array(required(j, "", "landers"), "landers");
  for (std::size_t i = 0; i < landers.size(); ++i) {
    plan.landers.push_back(lander_of(landers[i], fmt::format("landers[{}]", i), base, files_read));
  }
  check_unique_names(plan.landers, "landers");
  check_landers_fit_terrain(plan);
  const Json& methods = non_empty_array(required(j, "", "methods"), "methods");
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const std::string mi = fmt::format("methods[{}]", i);
    if (!methods[i].is_string()) fail(ErrorCode::kInvalid, mi, "must be a method name");
    const auto method = parse_method(methods[i].get<std::string>());
    if (!method) {
      fail(ErrorCode::kInvalid, mi,
           fmt::format("unknown method '{}' (sweep, exact, fine, coarse, circle)",
                       methods[i].get<std::string>()));
    }
    if (std::find(plan.methods.begin(), plan.methods.end(), *method) != plan.methods.end()) {
      fail(ErrorCode::kInvalid, mi, "method named twice");
    }
    plan.methods.push_back(*method);
  }
  const Json& sets = non_empty_array(required(j, "", "option_sets"), "option_sets");
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::string item = fmt::format("option_sets[{}]", i);
    plan.option_sets.push_back(option_set_of(sets[i], item));
    // The option layer's rules, as on the command line: each option used by one of the
    // plan's methods, and no combination that means nothing (docs/FORMATS.md "Solve options").
    if (auto checked = check_settings_for_any(plan.option_sets.back().settings, plan.methods);
        !checked) {
      fail(ErrorCode::kUsage, item, checked.error().message());
    }
  }
  check_unique_names(plan.option_sets, "option_sets");
  const Json& targets = required(j, "", "targets");
  check_keys(targets, "targets", {"per_map", "seed"});
  plan.targets_per_map =
      whole_of(required(targets, "targets", "per_map"), "targets.per_map", 1, 100000000);
  plan.target_seed = whole_of(required(targets, "targets", "seed"), "targets.seed", 0,
                              std::numeric_limits<std::uint64_t>::max());
  if (targets_override) {
    if (*targets_override == 0) fail(ErrorCode::kUsage, "--targets-per-map", "must be at least 1");
    plan.targets_per_map = *targets_override;
  }
  if (j.contains("chunk")) plan.chunk_targets = whole_of(j["chunk"], "chunk", 1, 100000);
  // The fingerprint: the plan as parsed (keys sorted, so formatting does not matter), the
  // effective number of targets, and every file read.
  std::uint64_t h = fnv1a(j.dump());
  h = fnv1a(fmt::format("|targets_per_map={}|", plan.targets_per_map), h);
  h = fnv1a(files_read, h);
  plan.hash = fmt::format("{:016x}", h);
  return plan;
}

}  // namespace

Expected<Plan> read_plan(const fs::path& path, std::optional<std::size_t> targets_per_map) {
  auto text = read_file(path);
  if (!text) return Unexpected{text.error()};
  // The plain parser keeps the last of two equal keys; a plan that names one twice is refused.
  std::vector<std::set<std::string>> open_objects;
  std::optional<std::string> repeated;
  const auto watch_keys = [&](int /*depth*/, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) open_objects.emplace_back();
    if (event == Json::parse_event_t::object_end && !open_objects.empty()) open_objects.pop_back();
    if (event == Json::parse_event_t::key && !open_objects.empty() &&
        !open_objects.back().insert(parsed.get<std::string>()).second && !repeated) {
      repeated = parsed.get<std::string>();
    }
    return true;
  };
  Json j;
  try {
    j = Json::parse(*text, watch_keys);
  } catch (const Json::exception& e) {
    return make_error(ErrorCode::kParse, "", fmt::format("not JSON: {}", e.what()));
  }
  if (repeated) return make_error(ErrorCode::kInvalid, *repeated, "key given twice in one object");
  try {
    return plan_of(j, path.parent_path(), targets_per_map);
  } catch (const PlanError& e) {
    return Unexpected{e.error};
  } catch (const Json::exception& e) {
    return make_error(ErrorCode::kInvalid, "", e.what());
  }
}

}  // namespace landsite::campaign
