// Layers without a CRS are read in map units, whatever the format says of "no CRS": a
// GeoPackage written without one (GDAL's "Undefined geographic SRS", srs_id 0), a GeoJSON file
// that a strict JSON reader refuses (NaN in a property) or that says `"crs": null`. A stated
// geographic CRS is still refused, and a NaN coordinate is refused by file and feature, never
// blamed on a CRS (FORMATS.md "GIS layers").

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "landsite/gis.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace landsite {
namespace {

namespace fs = std::filesystem;

// The rim of gis_test.cpp, far from the origin so that a reprojection would show.
const std::vector<Vec2> kRim = {{2, 2}, {8, 2}, {8, 4}, {4, 4}, {4, 8}, {2, 8}};

std::string rim_json() {
  std::string s = "[[";
  for (const Vec2& p : kRim) s += "[" + std::to_string(p.x) + ", " + std::to_string(p.y) + "], ";
  return s + "[2, 2]]]";
}

std::string feature_collection(const std::string& top, const std::string& properties) {
  return "{\"type\": \"FeatureCollection\", " + top +
         "\"features\": [{\"type\": \"Feature\", \"id\": 5, \"properties\": " + properties +
         ", \"geometry\": {\"type\": \"Polygon\", \"coordinates\": " + rim_json() + "}}]}";
}

// The outer ring as read, without GDAL's closing vertex.
std::vector<Vec2> outer_of(const std::vector<LayerShape>& shapes) {
  EXPECT_EQ(shapes.size(), 1u);
  if (shapes.empty()) return {};
  std::vector<Vec2> ring = shapes[0].shape.outer;
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

void expect_rim(const Expected<std::vector<LayerShape>>& shapes, const fs::path& file) {
  ASSERT_TRUE(shapes) << file << ": " << shapes.error().message();
  const std::vector<Vec2> ring = outer_of(*shapes);
  ASSERT_EQ(ring.size(), kRim.size()) << file;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    EXPECT_EQ(ring[i].x, kRim[i].x) << file << " vertex " << i;
    EXPECT_EQ(ring[i].y, kRim[i].y) << file << " vertex " << i;
  }
}

class GisCrsTest : public ::testing::Test {
 protected:
  testing::TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

TEST_F(GisCrsTest, GeoPackageWrittenWithoutCrsIsReadInMapUnits) {
  // A CSV layer has no CRS; GDAL writes it to the GeoPackage under srs_id 0.
  std::string wkt = "WKT,name\n\"POLYGON((";
  for (const Vec2& p : kRim) wkt += std::to_string(p.x) + " " + std::to_string(p.y) + ",";
  wkt += "2 2))\",rim\n";
  const fs::path csv = tmp_.write("rim.csv", wkt);
  const fs::path gpkg = dir_ / "rim.gpkg";
  const std::string cmd =
      std::string(LANDSITE_OGR2OGR) + " -q -f GPKG '" + gpkg.string() + "' '" + csv.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  expect_rim(read_gis_layer(gpkg, ""), gpkg);
  // Loaded as hazards of a scenario, the coordinates stay as written.
  Scenario s;
  s.region = {{0, 0}, {20, 20}};
  ASSERT_TRUE(add_gis_hazards(s, gpkg));
  ASSERT_EQ(s.hazard_shapes.size(), 1u);
  Box2 box;
  for (const Vec2& p : s.hazard_shapes[0].outer) box.expand(p);
  EXPECT_EQ(box.min, (Vec2{2, 2}));
  EXPECT_EQ(box.max, (Vec2{8, 8}));
}

TEST_F(GisCrsTest, GeoJsonWithNanInAPropertyIsReadInMapUnits) {
  const fs::path f = tmp_.write("nan.geojson", feature_collection("", R"({"depth": NaN})"));
  expect_rim(read_gis_layer(f, ""), f);
}

TEST_F(GisCrsTest, GeoJsonWithNullCrsIsReadInMapUnits) {
  const fs::path f = tmp_.write("null.geojson", feature_collection(R"("crs": null, )", "{}"));
  expect_rim(read_gis_layer(f, ""), f);
}

TEST_F(GisCrsTest, StatedGeographicCrsIsRefusedEvenBesideANan) {
  // The crs after the features, and a NaN before it: the scan must still find it.
  std::string text = feature_collection("", R"({"depth": NaN, "note": "\"crs\": null"})");
  text.insert(
      text.size() - 1,
      R"(, "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}})");
  const fs::path f = tmp_.write("stated.geojson", text);
  const Expected<std::vector<LayerShape>> r = read_gis_layer(f, "");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().detail.find("geographic"), std::string::npos) << r.error().detail;
}

TEST_F(GisCrsTest, NanCoordinateIsRefusedByFileAndFeature) {
  std::string text = feature_collection("", "{}");
  text.replace(text.find("[8.000000, 2.000000]"), 20, "[NaN, 2]");
  const fs::path f = tmp_.write("nan-vertex.geojson", text);
  const Expected<std::vector<LayerShape>> r = read_gis_layer(f, "");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().item, "feature 5");
  EXPECT_NE(r.error().detail.find("not finite"), std::string::npos) << r.error().detail;
  EXPECT_EQ(r.error().detail.find("CRS"), std::string::npos) << r.error().detail;

  // From the command line: exit 2, the message names the file, the feature and the reason.
  const fs::path scenario = tmp_.write("map.json", R"({"region": {"min": [0, 0], "max": [20, 20]},
    "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]], "hazards": [], "target": [15, 15]})");
  const testing::ProcessResult run =
      testing::run_landsite({"solve", scenario.string(), "--hazards", f.string()});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("nan-vertex.geojson"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("feature 5"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("not finite"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("CRS"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace landsite
