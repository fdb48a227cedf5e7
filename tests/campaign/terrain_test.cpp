// Terrain rasters as campaign maps, and the files a plan's fingerprint covers. A terrain map is
// checked against the independent route of `landsite terrain` (the real executable) followed by
// a scenario map of its output: the same trials table, every pose safe by `verify` against the
// scenario `landsite terrain` wrote. Bad terrain entries exit 2 naming the item before any work;
// the hash changes with the raster, its sidecars and each Shapefile sidecar (files made by GDAL
// itself: write_dem_geotiff and ogr2ogr).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/plan.hpp"
#include "campaign/results.hpp"
#include "campaign/tables.hpp"
#include "landsite/io.hpp"
#include "landsite/raster.hpp"
#include "landsite/verify.hpp"
#include "support/process.hpp"

namespace landsite::campaign {
namespace {

namespace fs = std::filesystem;
using testing::example_path;
using testing::fields_of;
using testing::lines_of;
using testing::ProcessResult;
using testing::run_landsite;
using testing::slurp;
using testing::without_timing;

// 20 m x 20 m of flat ground in cells of 0.25 m with block boulders of 1 m x 1 m, `height`
// high, and a nodata hole: hazards of every kind the detector has, small enough to solve fast.
ElevationGrid boulder_dem(double height) {
  ElevationGrid dem{GridGeometry{80, 80, 100.0, 220.0, 0.25, -0.25}, {}};
  dem.heights.assign(dem.geometry.cells(), 0.0);
  const int corners[][2] = {{10, 12}, {40, 20}, {60, 55}, {25, 60}, {52, 38}, {15, 35}};
  for (const auto& c : corners) {
    for (int r = c[1]; r < c[1] + 4; ++r) {
      for (int k = c[0]; k < c[0] + 4; ++k) dem.heights[dem.geometry.index(k, r)] = height;
    }
  }
  for (int r = 70; r < 74; ++r) {
    for (int k = 66; k < 72; ++k) dem.heights[dem.geometry.index(k, r)] = std::nan("");
  }
  return dem;
}

class TerrainPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(write_dem_geotiff(root_ / "dem.tif", boulder_dem(1.0)).has_value());
  }
  // ogr2ogr OUT IN [args]: a file made by GDAL itself.
  void ogr2ogr(const fs::path& out, const fs::path& in, const std::string& args) {
    const std::string cmd = std::string(LANDSITE_OGR2OGR) + " -q -overwrite " + args + " '" +
                            out.string() + "' '" + in.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }

  testing::TempDir tmp_;
  const fs::path root_ = tmp_.path();
};

// Two maps (the bundled DEM with the default options, the boulder DEM with options of every
// kind), the map's own lander, two option sets.
std::string two_map_plan(const std::string& small_entry, const std::string& dem_entry) {
  return R"({"name": "terrain", "maps": [
      {"name": "small", )" +
         small_entry + R"(}, {"name": "boulders", )" + dem_entry + R"(}],
    "landers": [{"name": "own", "from": "map"}],
    "methods": ["exact", "circle"],
    "option_sets": [{"name": "plain"}, {"name": "margin", "margin": 0.1}],
    "targets": {"per_map": 6, "seed": 9}, "chunk": 4})";
}

// The rows of a trials table against `landsite solve --targets` of their targets, method and
// option set on the scenario file <map_name>.json in `dir`: the same status and pose, row by
// row. One solve per (map, option set, method), its targets in table order.
void expect_rows_equal_solve(const std::vector<std::string>& rows, const fs::path& dir) {
  std::map<std::string, std::vector<std::vector<std::string>>> groups;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    auto f = fields_of(rows[i]);
    ASSERT_GE(f.size(), 14U) << rows[i];
    groups[f[3] + "," + f[6] + "," + f[9]].push_back(std::move(f));
  }
  std::size_t compared = 0;
  for (const auto& [key, group] : groups) {
    SCOPED_TRACE(key);
    const std::vector<std::string>& first = group.front();
    std::string targets;
    for (const auto& f : group) targets += f[7] + "," + f[8] + "\n";
    const fs::path csv = dir / "targets.csv";
    std::ofstream(csv) << targets;
    std::vector<std::string> args{"solve",     (dir / (first[3] + ".json")).string(),
                                  "--targets", csv.string(),
                                  "--method",  first[9],
                                  "--json"};
    ASSERT_TRUE(first[6] == "plain" || first[6] == "margin") << first[6];
    if (first[6] == "margin") args.insert(args.end(), {"--margin", "0.1"});
    const ProcessResult r = run_landsite(args);
    const auto records = lines_of(r.out);
    ASSERT_EQ(records.size(), group.size()) << r.err;
    for (std::size_t k = 0; k < group.size(); ++k) {
      const auto& f = group[k];
      const auto j = nlohmann::json::parse(records[k]);
      EXPECT_EQ(j["status"], f[10]) << records[k];
      ASSERT_EQ(j["pose"].is_object(), !f[11].empty()) << records[k];
      if (!f[11].empty()) {
        EXPECT_NEAR(j["pose"]["x"].get<double>(), std::stod(f[11]), 1e-9) << records[k];
        EXPECT_NEAR(j["pose"]["y"].get<double>(), std::stod(f[12]), 1e-9) << records[k];
        EXPECT_NEAR(j["pose"]["theta"].get<double>(), std::stod(f[13]), 1e-9) << records[k];
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, rows.size() - 1);
}

TEST_F(TerrainPlan, TerrainMapsEqualLandsiteTerrainOutputAndEveryPoseIsVerified) {
  const std::string small = example_path("terrain_small.tif");
  const fs::path plan =
      tmp_.write("plan.json", two_map_plan(R"("terrain": {"input": ")" + small + R"("})",
                                           R"("terrain": {"input": "dem.tif", "max-slope": 12,
                                   "max-roughness": 0.3, "window": 2, "margin": 0.05,
                                   "simplify": 0.1})"));
  const ProcessResult run =
      run_landsite({"campaign", plan.string(), "--out", (root_ / "out").string(), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;

  // The independent route: `landsite terrain` with the same options, then scenario maps.
  ProcessResult t = run_landsite({"terrain", small, "-o", (root_ / "small.json").string()});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  t = run_landsite({"terrain", (root_ / "dem.tif").string(), "-o",
                    (root_ / "boulders.json").string(), "--max-slope", "12", "--max-roughness",
                    "0.3", "--window", "2", "--margin", "0.05", "--simplify", "0.1"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const fs::path by_file =
      tmp_.write("plan_by_file.json",
                 two_map_plan(R"("scenario": "small.json")", R"("scenario": "boulders.json")"));
  const ProcessResult reference =
      run_landsite({"campaign", by_file.string(), "--out", (root_ / "ref").string(), "--quiet"});
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const std::string table = slurp(root_ / "out" / "trials.csv");
  EXPECT_EQ(without_timing(table), without_timing(slurp(root_ / "ref" / "trials.csv")));

  // Every pose against the hazards `landsite terrain` wrote, by the exact check.
  std::map<std::string, Scenario> scenarios;
  for (const char* name : {"small", "boulders"}) {
    auto loaded = load_scenario(root_ / (std::string(name) + ".json"));
    ASSERT_TRUE(loaded) << loaded.error().message();
    scenarios[name] = std::move(loaded->scenario);
  }
  const auto rows = lines_of(table);
  ASSERT_EQ(rows.size(), 1U + 2U * 2U * 6U * 2U);  // maps x option sets x targets x methods
  std::map<std::string, std::size_t> poses;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto fields = fields_of(rows[i]);
    const auto result = parse_trial_row(rows[i]);
    ASSERT_TRUE(result) << result.error().message();
    if (!result->pose) continue;
    const VerifyReport report = verify(scenarios.at(fields[3]), *result->pose);
    EXPECT_TRUE(report.safe && report.in_region) << rows[i];
    ++poses[fields[3]];
  }
  // Not a check of nothing: most trials of each map have a pose.
  EXPECT_GE(poses["small"], 12U);
  EXPECT_GE(poses["boulders"], 12U);
  // Every row equals `landsite solve` on the scenario `landsite terrain` wrote: a route with
  // no campaign code in it.
  expect_rows_equal_solve(rows, root_);
  const auto summary = nlohmann::json::parse(slurp(root_ / "out" / "summary.json"));
  EXPECT_EQ(summary["plan"]["maps"][1]["terrain"]["input"], "dem.tif") << summary["plan"]["maps"];
}

TEST_F(TerrainPlan, BadTerrainEntriesExit2NamingTheItemBeforeAnyWork) {
  tmp_.write("junk.tif", "not a raster");
  tmp_.write("wide.json", R"({"lander": [[[-3, -3], [3, -3], [3, 3], [-3, 3]]]})");
  const std::string good = R"("terrain": {"input": "dem.tif"})";
  struct Case {
    std::string entry, item;
  };
  const std::vector<Case> cases{
      {R"("terrain": {"input": "none.tif"})", "maps[0].terrain.input: "},
      {R"("terrain": {"input": "junk.tif"})", "maps[0].terrain.input: "},
      {R"("terrain": {"input": "dem.tif", "colour": 1})", "maps[0].terrain.colour: unknown key"},
      {R"("terrain": {"input": "dem.tif", "max-slope": 95})", "maps[0].terrain.max-slope: "},
      {R"("terrain": {"input": "dem.tif", "max-roughness": "a"})",
       "maps[0].terrain.max-roughness: must be a number"},
      {R"("terrain": {"input": "dem.tif", "window": 0})", "maps[0].terrain.window: "},
      {R"("terrain": {"input": "dem.tif", "window": 500})", "maps[0].terrain.window: "},
      {R"("terrain": {"input": "dem.tif", "threshold": 0.5})", "maps[0].terrain.threshold: "},
      {R"("terrain": {"input": "dem.tif", "mask": "yes"})", "maps[0].terrain.mask: "},
      {R"("terrain": {"input": "dem.tif", "margin": -1})", "maps[0].terrain.margin: "},
      {R"("terrain": {"input": "dem.tif", "simplify": -0.5})", "maps[0].terrain.simplify: "},
      {R"("terrain": {"input": "dem.tif", "lander": "none.json"})", "maps[0].terrain.lander: "},
      {R"("terrain": {"input": "dem.tif", "target": [105, 205]})", "maps[0].terrain.target: "},
      {R"("terrain": {"input": "dem.tif", "svg": "a.svg"})", "maps[0].terrain.svg: "},
      {R"("terrain": {"max-slope": 12})", "maps[0].terrain.input: is missing"},
      {R"("terrain": "dem.tif")", "maps[0].terrain: must be an object"},
      {good + R"(, "seeds": [1, 2])", "maps[0].seeds: "},
      {good + R"(, "scenario": "x.json")", "maps[0]: needs exactly one of"},
  };
  for (const Case& c : cases) {
    const fs::path plan = tmp_.write("bad.json", R"({"maps": [{"name": "m", )" + c.entry + R"(}],
      "landers": [{"name": "own", "from": "map"}], "methods": ["circle"],
      "option_sets": [{"name": "plain"}], "targets": {"per_map": 2, "seed": 1}})");
    const fs::path out = root_ / "bad_out";
    const ProcessResult r = run_landsite({"campaign", plan.string(), "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << c.item << "\n" << r.err;
    EXPECT_NE(r.err.find(c.item), std::string::npos) << c.item << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("landsite: error: " + plan.string() + ": ", 0), 0U) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.item;
  }
  // A cell's lander larger than the one the raster was vectorised for could stand beyond it.
  const fs::path plan = tmp_.write("wide_plan.json", R"({"maps": [{"name": "m", )" + good + R"(}],
      "landers": [{"name": "wide", "pieces": [[[-3, -3], [3, -3], [3, 3], [-3, 3]]]}],
      "methods": ["circle"],
      "option_sets": [{"name": "plain"}], "targets": {"per_map": 2, "seed": 1}})");
  const ProcessResult r = run_landsite({"campaign", plan.string(), "--out", "/nonexistent/x"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("maps[0].terrain.lander: landers[0] ('wide')"), std::string::npos) << r.err;
  // Named there, the same lander is accepted (and the window follows it).
  tmp_.write("wide_ok.json", R"({"maps": [{"name": "m", "terrain": {"input": "dem.tif",
      "lander": "wide.json"}}],
      "landers": [{"name": "wide", "pieces": [[[-3, -3], [3, -3], [3, 3], [-3, 3]]]}],
      "methods": ["circle"], "option_sets": [{"name": "plain"}],
      "targets": {"per_map": 2, "seed": 1}})");
  const auto ok = read_plan(root_ / "wide_ok.json");
  ASSERT_TRUE(ok) << ok.error().message();
  ASSERT_TRUE(ok->maps[0].terrain);
  EXPECT_NEAR(ok->maps[0].terrain->lander_radius, 3.0 * std::sqrt(2.0), 1e-12);
}

// The raster is read once, with the plan: every cell of the entry, whatever its lander, is made
// from the scenario kept in the plan, even with the raster gone.
TEST_F(TerrainPlan, RasterIsVectorisedOnceWhenThePlanIsRead) {
  tmp_.write("plan.json", R"({"maps": [{"name": "m", "terrain": {"input": "dem.tif"}}],
      "landers": [{"name": "own", "from": "map"},
                  {"name": "box", "pieces": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]]}],
      "methods": ["circle"], "option_sets": [{"name": "a"}, {"name": "b", "margin": 0.1}],
      "targets": {"per_map": 2, "seed": 1}})");
  const auto plan = read_plan(root_ / "plan.json");
  ASSERT_TRUE(plan) << plan.error().message();
  ASSERT_TRUE(plan->maps[0].scenario && plan->maps[0].terrain);
  EXPECT_EQ(plan->maps[0].map_count(), 1U);
  EXPECT_GT(plan->maps[0].terrain->polygons, 0U);
  fs::remove(root_ / "dem.tif");
  const auto cells = cells_of(*plan);
  ASSERT_EQ(cells.size(), 4U);
  for (const Cell& cell : cells) {
    const auto scenario = cell_scenario(*plan, cell, 0);
    ASSERT_TRUE(scenario) << scenario.error().message();
    EXPECT_EQ(scenario->hazards.size(), plan->maps[0].scenario->hazards.size());
    EXPECT_EQ(scenario->lander.size(), cell.lander == 0 ? paper_lander().size() : 1U);
  }
}

// examples/campaign_terrain.json: one DEM under three slope limits. The detector fits the same
// plane at every cell whatever the limit, so a cell steeper than 15 degrees is steeper than 10
// and 8: the hazard cells of a higher limit are a subset, their count never larger.
TEST(TerrainExample, ReadsAndItsHazardsShrinkAsTheSlopeLimitGrows) {
  const auto plan = read_plan(example_path("campaign_terrain.json"));
  ASSERT_TRUE(plan) << plan.error().message();
  ASSERT_EQ(plan->maps.size(), 3U);
  for (const MapSource& m : plan->maps) ASSERT_TRUE(m.terrain) << m.name;
  EXPECT_GT(plan->maps[0].terrain->hazard_cells, plan->maps[1].terrain->hazard_cells);
  EXPECT_GT(plan->maps[1].terrain->hazard_cells, plan->maps[2].terrain->hazard_cells);
  // docs/terrain.md "Measurements": the default settings give 10 121 hazard cells.
  EXPECT_EQ(plan->maps[1].terrain->hazard_cells, 10121U);
}

std::string one_map_plan(const std::string& entry) {
  return R"({"maps": [{"name": "m", )" + entry + R"(}],
      "landers": [{"name": "own", "from": "map"}], "methods": ["circle"],
      "option_sets": [{"name": "plain"}], "targets": {"per_map": 2, "seed": 1}})";
}

std::string hash_of(const fs::path& plan) {
  const auto p = read_plan(plan);
  EXPECT_TRUE(p) << p.error().message();
  return p ? p->hash : std::string();
}

TEST_F(TerrainPlan, HashCoversTheRasterItsSidecarsAndItsOptions) {
  const fs::path plan = tmp_.write("plan.json", one_map_plan(R"("terrain": {"input": "dem.tif"})"));
  const std::string before = hash_of(plan);
  EXPECT_EQ(hash_of(plan), before);
  // Other options: another plan.
  tmp_.write("plan2.json", one_map_plan(R"("terrain": {"input": "dem.tif", "max-slope": 11})"));
  EXPECT_NE(hash_of(root_ / "plan2.json"), before);
  // Other heights in the same file name: another plan.
  ASSERT_TRUE(write_dem_geotiff(root_ / "dem.tif", boulder_dem(1.5)).has_value());
  const std::string changed = hash_of(plan);
  EXPECT_NE(changed, before);
  // A sidecar GDAL reads with the raster (its .aux.xml): another plan.
  tmp_.write("dem.tif.aux.xml",
             "<PAMDataset><Metadata><MDI key=\"NOTE\">a</MDI></Metadata></PAMDataset>\n");
  const std::string with_aux = hash_of(plan);
  EXPECT_NE(with_aux, changed);
  tmp_.write("dem.tif.aux.xml",
             "<PAMDataset><Metadata><MDI key=\"NOTE\">b</MDI></Metadata></PAMDataset>\n");
  EXPECT_NE(hash_of(plan), with_aux);
}

TEST_F(TerrainPlan, ResumeRefusesAFolderMadeBeforeTheRasterChanged) {
  const fs::path plan = tmp_.write("plan.json", one_map_plan(R"("terrain": {"input": "dem.tif"})"));
  const fs::path out = root_ / "out";
  ASSERT_EQ(run_landsite({"campaign", plan.string(), "--out", out.string(), "--quiet"}).exit_code,
            0);
  ASSERT_EQ(run_landsite({"campaign", plan.string(), "--out", out.string(), "--resume", "--quiet"})
                .exit_code,
            0);
  ASSERT_TRUE(write_dem_geotiff(root_ / "dem.tif", boulder_dem(1.5)).has_value());
  const ProcessResult r =
      run_landsite({"campaign", plan.string(), "--out", out.string(), "--resume"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("another plan"), std::string::npos) << r.err;
}

// A scenario whose hazards are a Shapefile: the .shp alone does not hold the layer's content.
class ShapefilePlan : public TerrainPlan {
 protected:
  // rocks.shp (+ .shx, .dbf, .prj) from one square with attribute `label`, CRS `srs`.
  void make_shapefile(const std::string& label, const std::string& srs) {
    tmp_.write("rocks.geojson", R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {"label": ")" +
                                    label + R"("},
       "geometry": {"type": "Polygon", "coordinates": [[[4, 4], [6, 4], [6, 6], [4, 6], [4, 4]]]}}]})");
    for (const char* ext : {".shp", ".shx", ".dbf", ".prj", ".DBF", ".PRJ"}) {
      fs::remove(root_ / (std::string("rocks") + ext));
    }
    ogr2ogr(root_ / "rocks.shp", root_ / "rocks.geojson", "-f 'ESRI Shapefile' -a_srs " + srs);
  }
  fs::path plan() {
    tmp_.write("map.json", R"({"region": {"min": [0, 0], "max": [20, 20]},
      "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
      "hazards": [{"file": "rocks.shp"}]})");
    return tmp_.write("plan.json", one_map_plan(R"("scenario": "map.json")"));
  }
};

TEST_F(ShapefilePlan, HashCoversEverySidecar) {
  make_shapefile("a", "EPSG:32633");
  const fs::path p = plan();
  const std::string shp = slurp(root_ / "rocks.shp");
  const std::string base = hash_of(p);
  ASSERT_FALSE(base.empty());
  // Another attribute: only the .dbf differs.
  make_shapefile("b", "EPSG:32633");
  ASSERT_EQ(slurp(root_ / "rocks.shp"), shp);
  const std::string other_dbf = hash_of(p);
  EXPECT_NE(other_dbf, base);
  // Another CRS: only the .prj differs.
  make_shapefile("a", "EPSG:32634");
  ASSERT_EQ(slurp(root_ / "rocks.shp"), shp);
  const std::string other_prj = hash_of(p);
  EXPECT_NE(other_prj, base);
  EXPECT_NE(other_prj, other_dbf);
  // A code page file, when present.
  make_shapefile("a", "EPSG:32633");
  EXPECT_EQ(hash_of(p), base);
  tmp_.write("rocks.cpg", "UTF-8");
  const std::string with_cpg = hash_of(p);
  EXPECT_NE(with_cpg, base);
  tmp_.write("rocks.cpg", "LATIN1");
  EXPECT_NE(hash_of(p), with_cpg);
  fs::remove(root_ / "rocks.cpg");
  // The index: a .shx that says something else about the same .shp (the record's length).
  std::string shx = slurp(root_ / "rocks.shx");
  ASSERT_GE(shx.size(), 108U);
  const std::string base_again = hash_of(p);
  EXPECT_EQ(base_again, base);
  shx.push_back('\0');  // a trailing byte: the header's length still says one record
  tmp_.write("rocks.shx", shx);
  EXPECT_NE(hash_of(p), base);
}

TEST_F(ShapefilePlan, UpperCaseSidecarsAreFoundAsGdalFindsThem) {
  make_shapefile("a", "EPSG:32633");
  fs::rename(root_ / "rocks.dbf", root_ / "rocks.DBF");
  fs::rename(root_ / "rocks.prj", root_ / "rocks.PRJ");
  const fs::path p = plan();
  const std::string base = hash_of(p);
  ASSERT_FALSE(base.empty());
  make_shapefile("b", "EPSG:32634");
  fs::rename(root_ / "rocks.dbf", root_ / "rocks.DBF");
  fs::rename(root_ / "rocks.prj", root_ / "rocks.PRJ");
  EXPECT_NE(hash_of(p), base);
}

TEST_F(ShapefilePlan, ResumeRefusesAFolderMadeBeforeTheDbfChanged) {
  make_shapefile("a", "EPSG:32633");
  const fs::path p = plan();
  const fs::path out = root_ / "out";
  ASSERT_EQ(run_landsite({"campaign", p.string(), "--out", out.string(), "--quiet"}).exit_code, 0);
  make_shapefile("b", "EPSG:32633");
  const ProcessResult r = run_landsite({"campaign", p.string(), "--out", out.string(), "--resume"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("another plan"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace landsite::campaign
