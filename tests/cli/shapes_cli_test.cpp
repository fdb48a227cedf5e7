// Shapes and GIS through the real executable: the crater field example, --geojson, --hazards,
// convert both ways, and the bad inputs of issue "any shape" (exit 2, nothing written).

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_test_support.hpp"

namespace landsite::testing {
namespace {

using Json = nlohmann::json;

TEST_F(CliTest, CraterFieldSolvesAndWritesGeoJson) {
  const std::string out = path("landing.geojson");
  const ProcessResult r =
      run_landsite({"solve", example_path("crater_field.json"), "--json", "--geojson", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json record = Json::parse(r.out);
  EXPECT_GT(record["hazard_pieces"].get<double>(), record["hazard_shapes"].get<double>());
  const Json g = Json::parse(std::ifstream(out));
  EXPECT_EQ(g["type"], "FeatureCollection");
  std::size_t footprints = 0;
  bool f_found = false;
  for (const Json& f : g["features"]) {
    if (f["properties"]["layer"] == "footprint") ++footprints;
    if (f["properties"]["layer"] == "F") {
      f_found = true;
      EXPECT_EQ(f["properties"]["pose"], record["pose"]);
    }
  }
  EXPECT_TRUE(f_found);
  EXPECT_EQ(footprints, 5u);  // the paper lander's five pieces
  // The pose is safe by the exact check, which names hazards as given.
  const ProcessResult v =
      run_landsite({"verify", example_path("crater_field.json"), "--pose",
                    std::to_string(record["pose"]["x"].get<double>()) + "," +
                        std::to_string(record["pose"]["y"].get<double>()) + "," +
                        std::to_string(record["pose"]["theta"].get<double>()),
                    "--json"});
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
}

TEST_F(CliTest, HazardsFromTheGisLayerGiveTheSameAnswer) {
  // The example's region, lander and target with no hazards of its own, plus the layer.
  Json base = Json::parse(std::ifstream(example_path("crater_field.json")));
  base["hazards"] = Json::array();
  const std::string scenario = put("base.json", base.dump());
  const ProcessResult gis = run_landsite(
      {"solve", scenario, "--json", "--hazards", example_path("crater_field_hazards.geojson")});
  const ProcessResult inline_map =
      run_landsite({"solve", example_path("crater_field.json"), "--json"});
  ASSERT_EQ(gis.exit_code, 0) << gis.err;
  ASSERT_EQ(inline_map.exit_code, 0);
  EXPECT_NEAR(Json::parse(gis.out)["offset"].get<double>(),
              Json::parse(inline_map.out)["offset"].get<double>(), 1e-9);
}

TEST_F(CliTest, ConvertBothWaysKeepsTheScenario) {
  const std::string geojson = path("field.geojson");
  ASSERT_EQ(run_landsite({"convert", example_path("crater_field.json"), "-o", geojson}).exit_code,
            0);
  const std::string back = path("back.json");
  const ProcessResult r = run_landsite({"convert", geojson, "-o", back});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ProcessResult a = run_landsite({"solve", example_path("crater_field.json"), "--json"});
  const ProcessResult b = run_landsite({"solve", back, "--json"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NEAR(Json::parse(a.out)["offset"].get<double>(),
              Json::parse(b.out)["offset"].get<double>(), 1e-9);
  const Json layers = Json::parse(std::ifstream(geojson));
  bool hole = false;
  for (const Json& f : layers["features"]) {
    if (f["properties"]["layer"] == "hazard" && f["geometry"]["coordinates"].size() == 2) {
      hole = true;
      EXPECT_GT(f["properties"]["pieces"].get<int>(), 1);
    }
  }
  EXPECT_TRUE(hole);
}

TEST_F(CliTest, BadShapesAndGisFilesAreRejectedAndNothingIsWritten) {
  const std::string bad = put("bad.json", R"({"region": {"min": [0, 0], "max": [10, 10]},
    "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
    "hazards": [[[1, 1], [2, 1], [2, 2]], [[1, 1], [2, 1], [2, 2]], [[1, 1], [2, 1], [2, 2]],
      {"outer": [[5, 5], [9, 5], [9, 9], [5, 9]], "holes": [[[8, 6], [10, 6], [10, 7], [8, 7]]]}],
    "target": [3, 3]})");
  const std::string out = path("out.geojson");
  expect_rejected(run_landsite({"solve", bad, "--geojson", out}), bad,
                  {"hazards[3].holes[0]: crosses the outer ring"});
  const std::string line = put("line.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "id": 7, "properties": {}, "geometry": {"type": "LineString",
     "coordinates": [[0, 0], [1, 1]]}}]})");
  expect_rejected(run_landsite({"solve", example_path("crater_field.json"), "--hazards", line,
                                "--geojson", out}),
                  line, {"feature 7", "Line String"});
  const std::string junk = put("junk.gpkg", "not a geopackage");
  expect_rejected(run_landsite({"solve", example_path("crater_field.json"), "--hazards", junk}),
                  junk, {"not a GIS vector file"});
  const std::string deg = put("deg.geojson", R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}},
    "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
     "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}}]})");
  expect_rejected(run_landsite({"solve", example_path("crater_field.json"), "--hazards", deg}), deg,
                  {"geographic", "ogr2ogr -t_srs"});
  expect_rejected(run_landsite({"convert", line, "-o", path("x.json")}), line,
                  {"features[0].geometry.type"});
  const std::vector<std::string> left = entries();
  for (const std::string& name : left) {
    EXPECT_TRUE(name == "bad.json" || name == "line.geojson" || name == "junk.gpkg" ||
                name == "deg.geojson")
        << "written: " << name;
  }
}

}  // namespace
}  // namespace landsite::testing
