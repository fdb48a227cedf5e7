// GIS vector input through GDAL (gis.hpp): GeoJSON, Shapefile and GeoPackage files made by
// GDAL's own ogr2ogr from one GeoJSON layer load the same shapes; bad layers name the feature.

#include "landsite/gis.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/files.hpp"

namespace landsite {
namespace {

namespace fs = std::filesystem;

class GisTest : public ::testing::Test {
 protected:
  // ogr2ogr OUT IN [args]: a file made by GDAL itself.
  fs::path convert(const fs::path& in, const std::string& out, const std::string& args = "") const {
    const fs::path p = dir_ / out;
    const std::string cmd = std::string(LANDSITE_OGR2OGR) + " -q " + args + " '" + p.string() +
                            "' '" + in.string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return p;
  }
  testing::TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

// An L-shaped rim, a square with a hole, and a MultiPolygon of two triangles.
const char* kLayer = R"({"type": "FeatureCollection", "features": [
 {"type": "Feature", "id": 1, "properties": {"name": "rim"}, "geometry": {"type": "Polygon",
  "coordinates": [[[2, 2], [8, 2], [8, 4], [4, 4], [4, 8], [2, 8], [2, 2]]]}},
 {"type": "Feature", "id": 2, "properties": {"name": "patch"}, "geometry": {"type": "Polygon",
  "coordinates": [[[10, 10], [18, 10], [18, 18], [10, 18], [10, 10]],
                  [[12, 12], [12, 16], [16, 16], [16, 12], [12, 12]]]}},
 {"type": "Feature", "id": 3, "properties": {"name": "pair"}, "geometry": {"type": "MultiPolygon",
  "coordinates": [[[[1, 12], [3, 12], [2, 14], [1, 12]]], [[[5, 12], [7, 12], [6, 14], [5, 12]]]]}}
]})";

double total_area(const std::vector<LayerShape>& shapes) {
  double a = 0.0;
  for (const LayerShape& s : shapes) {
    Expected<std::vector<ConvexPolygon>> pieces = decompose(s.shape);
    EXPECT_TRUE(pieces) << pieces.error().message();
    if (pieces) {
      for (const ConvexPolygon& p : *pieces) a += p.area();
    }
  }
  return a;
}

TEST_F(GisTest, GeoJsonShapefileAndGeoPackageReadTheSameShapes) {
  const fs::path geojson = tmp_.write("rocks.geojson", kLayer);
  const double want = (12.0 + 8.0) + (64.0 - 16.0) + 2.0 * 2.0;
  // GDAL gives a GeoJSON file without crs the RFC 7946 default (WGS 84) when it converts it;
  // a real map states its metric CRS, here a UTM zone.
  const std::string utm = "-a_srs EPSG:32633";
  for (const fs::path& file : {geojson, convert(geojson, "rocks.shp", utm),
                               convert(geojson, "rocks.gpkg", "-f GPKG " + utm)}) {
    Expected<std::vector<LayerShape>> shapes = read_gis_layer(file, "");
    ASSERT_TRUE(shapes) << file << ": " << shapes.error().message();
    ASSERT_EQ(shapes->size(), 4u) << file;
    EXPECT_NEAR(total_area(*shapes), want, 1e-9) << file;
    EXPECT_EQ((*shapes)[1].shape.holes.size(), 1u) << file;
  }
}

TEST_F(GisTest, ScenarioEntryPathIsRelativeToTheScenarioFile) {
  tmp_.write("rocks.geojson", kLayer);
  const fs::path scenario = tmp_.write("map.json", R"({"region": {"min": [0, 0], "max": [20, 20]},
    "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
    "hazards": [[[0, 18], [1, 18], [1, 19]], {"file": "rocks.geojson"}]})");
  Expected<LoadedScenario> s = load_scenario_with_gis(scenario);
  ASSERT_TRUE(s) << s.error().message();
  EXPECT_EQ(s->scenario.hazard_shapes.size(), 5u);
  // Without the GIS reader the entry is an error that says so.
  Expected<LoadedScenario> plain = load_scenario(scenario);
  ASSERT_FALSE(plain);
  EXPECT_EQ(plain.error().item, "hazards[1]");
}

TEST_F(GisTest, LayerByName) {
  const fs::path gpkg = convert(tmp_.write("a.geojson", kLayer), "two.gpkg",
                                "-f GPKG -a_srs EPSG:32633 -nln craters");
  EXPECT_TRUE(read_gis_layer(gpkg, "craters"));
  const Expected<std::vector<LayerShape>> missing = read_gis_layer(gpkg, "boulders");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().detail.find("no layer 'boulders'"), std::string::npos);
}

TEST_F(GisTest, LineStringIsRefusedNamingTheFeature) {
  const fs::path f = tmp_.write("line.geojson", R"({"type": "FeatureCollection", "features": [
   {"type": "Feature", "id": 7, "properties": {}, "geometry": {"type": "LineString",
    "coordinates": [[0, 0], [1, 1]]}}]})");
  const Expected<std::vector<LayerShape>> r = read_gis_layer(f, "");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().item, "feature 7");
  EXPECT_NE(r.error().detail.find("Line String"), std::string::npos) << r.error().detail;
}

TEST_F(GisTest, FileThatIsNotGisAtAll) {
  const Expected<std::vector<LayerShape>> r =
      read_gis_layer(tmp_.write("notes.txt", "hello\x01\x02"), "");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().detail.find("not a GIS vector file"), std::string::npos);
}

TEST_F(GisTest, GeographicCrsIsRefusedWithHowToReproject) {
  const fs::path geojson = tmp_.write("rocks.geojson", kLayer);
  const fs::path gpkg = convert(geojson, "deg.gpkg", "-f GPKG -a_srs EPSG:4326");
  const Expected<std::vector<LayerShape>> r = read_gis_layer(gpkg, "");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().detail.find("geographic"), std::string::npos);
  EXPECT_NE(r.error().detail.find("ogr2ogr -t_srs"), std::string::npos);
  // A GeoJSON file that states a geographic crs is refused too ...
  std::string stated = kLayer;
  stated.insert(
      1, R"("crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}}, )");
  EXPECT_FALSE(read_gis_layer(tmp_.write("stated.geojson", stated), ""));
  // ... a projected one is read, and one without crs is read in the scenario's units.
  EXPECT_TRUE(read_gis_layer(convert(geojson, "utm.gpkg", "-f GPKG -a_srs EPSG:32633"), ""));
  EXPECT_TRUE(read_gis_layer(geojson, ""));
}

TEST_F(GisTest, InvalidPolygonNamesTheFeatureAndTheRing) {
  tmp_.write("bad.geojson", R"({"type": "FeatureCollection", "features": [
   {"type": "Feature", "id": 4, "properties": {}, "geometry": {"type": "Polygon",
    "coordinates": [[[0, 0], [9, 0], [9, 9], [0, 9], [0, 0]], [[8, 1], [12, 1], [12, 2], [8, 1]]]}}]})");
  Scenario s;
  s.region = {{0, 0}, {20, 20}};
  const Expected<void> added = add_gis_hazards(s, dir_ / "bad.geojson");
  ASSERT_FALSE(added);
  EXPECT_EQ(added.error().item, "feature 4.holes[0]");
  EXPECT_NE(added.error().detail.find("crosses the outer ring"), std::string::npos)
      << added.error().detail;
}

}  // namespace
}  // namespace landsite
