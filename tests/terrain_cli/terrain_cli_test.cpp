// `landsite terrain` and `landsite generate --dem` end to end on raster files written by GDAL:
// the chain writes what it says, its polygons cover every cell of its own hazard raster, and
// every bad input is refused with exit code 2, a message naming the file and the reason, and
// nothing written.

#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_srs_api.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "cli/cli_test_support.hpp"
#include "landsite/raster.hpp"

namespace landsite::testing {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;
using BgMulti = bg::model::multi_polygon<BgPolygon>;

constexpr double kDeg = kPi / 180.0;

struct RasterSpec {
  int width = 40;
  int height = 30;
  double gt[6] = {1000.0, 0.5, 0.0, 2000.0, 0.0, -0.5};
  const char* crs = nullptr;  ///< "EPSG:4326" or a WKT; none when null
  std::optional<double> nodata;
  const char* driver = "GTiff";
};

// Writes band 1 of a raster file with GDAL; z(col, row) gives the values.
template <class Z>
void write_raster(const std::string& path, const RasterSpec& s, Z&& z) {
  GDALAllRegister();
  GDALDriverH drv = GDALGetDriverByName(s.driver);
  ASSERT_NE(drv, nullptr);
  GDALDatasetH mem =
      GDALCreate(GDALGetDriverByName("MEM"), "", s.width, s.height, 1, GDT_Float64, nullptr);
  double gt[6];
  std::copy(std::begin(s.gt), std::end(s.gt), gt);
  GDALSetGeoTransform(mem, gt);
  if (s.crs) {
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    ASSERT_EQ(OSRSetFromUserInput(srs, s.crs), OGRERR_NONE);
    GDALSetSpatialRef(mem, srs);
    OSRDestroySpatialReference(srs);
  }
  GDALRasterBandH band = GDALGetRasterBand(mem, 1);
  if (s.nodata) GDALSetRasterNoDataValue(band, *s.nodata);
  std::vector<double> v(static_cast<std::size_t>(s.width) * s.height);
  for (int r = 0; r < s.height; ++r) {
    for (int c = 0; c < s.width; ++c) v[static_cast<std::size_t>(r) * s.width + c] = z(c, r);
  }
  ASSERT_EQ(GDALRasterIO(band, GF_Write, 0, 0, s.width, s.height, v.data(), s.width, s.height,
                         GDT_Float64, 0, 0),
            CE_None);
  GDALDatasetH out = GDALCreateCopy(drv, path.c_str(), mem, FALSE, nullptr, nullptr, nullptr);
  ASSERT_NE(out, nullptr);
  GDALClose(out);
  GDALClose(mem);
}

class TerrainCli : public CliTest {
 public:
  using CliTest::entries;
};

std::vector<std::vector<Vec2>> rings_of(const nlohmann::json& ring_list) {
  std::vector<std::vector<Vec2>> out;
  for (const auto& ring : ring_list) {
    out.emplace_back();
    for (const auto& v : ring) out.back().push_back({v[0].get<double>(), v[1].get<double>()});
  }
  return out;
}

BgMulti hazards_of(const nlohmann::json& scenario) {
  BgMulti m;
  for (const auto& h : scenario["hazards"]) {
    BgPolygon p;
    const bool with_holes = h.is_object();
    const auto outer = rings_of(nlohmann::json::array({with_holes ? h["outer"] : h}))[0];
    for (const Vec2 v : outer) p.outer().push_back({v.x, v.y});
    if (with_holes) {
      for (const auto& hole : rings_of(h["holes"])) {
        p.inners().emplace_back();
        for (const Vec2 v : hole) p.inners().back().push_back({v.x, v.y});
      }
    }
    bg::correct(p);
    // Hazards may overlap, which a multipolygon may not: their union, one at a time.
    BgMulti next;
    bg::union_(m, p, next);
    m = std::move(next);
  }
  return m;
}

// Every hazard cell of the raster lies wholly inside the scenario's polygons: the exact union of
// the hazard squares, minus the polygons, has no area.
void expect_conservative(const std::string& raster, const std::string& scenario_file) {
  const auto grid = read_raster(raster);
  ASSERT_TRUE(grid) << grid.error().message();
  const HazardMask mask = mask_from_values(*grid, std::nullopt);
  BgMulti cells;
  for (const HazardPolygon& p : trace_hazard_cells(mask)) {
    BgPolygon q;
    for (const Vec2 v : p.outer) q.outer().push_back({v.x, v.y});
    for (const auto& hole : p.holes) {
      q.inners().emplace_back();
      for (const Vec2 v : hole) q.inners().back().push_back({v.x, v.y});
    }
    bg::correct(q);
    cells.push_back(q);
  }
  std::ifstream in(scenario_file);
  const nlohmann::json sc = nlohmann::json::parse(in);
  BgMulti rest;
  bg::difference(cells, hazards_of(sc), rest);
  EXPECT_NEAR(bg::area(rest), 0.0, 1e-9 * bg::area(cells) + 1e-12);
  EXPECT_GT(mask.count(), 0u);
}

TEST_F(TerrainCli, GeneratedTerrainToScenarioCoversEveryHazardCell) {
  const std::string dem = path("dem.tif");
  ProcessResult r = run_landsite(
      {"generate", "--dem", dem, "--size", "160,120", "--cell", "0.25", "--seed", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("craters"), std::string::npos);
  for (const std::string margin : {"0", "0.3"}) {
    const std::string sc = path("terrain" + margin + ".json");
    const std::string hz = path("hazards" + margin + ".tif");
    const std::string svg = path("preview" + margin + ".svg");
    r = run_landsite({"terrain", dem, "-o", sc, "--hazard-raster", hz, "--svg", svg, "--margin",
                      margin, "--target", "20,15"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("polygon area"), std::string::npos) << r.out;
    if (margin == "0") expect_conservative(hz, sc);
    std::ifstream in(sc);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["target"][0], 20.0);
    EXPECT_EQ(j["lander"].size(), 5u);  // the default four-legged lander: body and four feet
    EXPECT_GT(j["hazards"].size(), 0u);
    const std::string text = slurp(svg);
    EXPECT_NE(text.find("<svg"), std::string::npos);
    EXPECT_NE(text.find("data:image/png;base64,"), std::string::npos);
  }
}

TEST_F(TerrainCli, RandomMasksInAnAsciiGridAreCoveredExactly) {
  for (const int seed : {1, 2, 3}) {
    const std::string in = path("mask" + std::to_string(seed) + ".asc");
    RasterSpec s;
    s.driver = "AAIGrid";
    s.gt[1] = 0.5;
    s.gt[5] = -0.5;
    std::mt19937 rng(static_cast<unsigned>(seed));
    write_raster(in, s, [&](int, int) { return rng() % 3 == 0 ? 1.0 : 0.0; });
    const std::string sc = path("mask" + std::to_string(seed) + ".json");
    const std::string hz = path("mask" + std::to_string(seed) + ".tif");
    const ProcessResult r = run_landsite({"terrain", in, "--mask", "-o", sc, "--hazard-raster", hz,
                                          "--lander", example_path("paper_map.json")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_conservative(hz, sc);
  }
}

TEST_F(TerrainCli, ThresholdedProbabilityRaster) {
  const std::string in = path("p.tif");
  write_raster(in, RasterSpec{}, [](int c, int) { return c / 40.0; });
  const std::string hz = path("hz.tif");
  const ProcessResult r = run_landsite(
      {"terrain", in, "--mask", "--threshold", "0.5", "-o", path("s.json"), "--hazard-raster", hz});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto mask = read_raster(hz);
  ASSERT_TRUE(mask);
  for (int c = 0; c < 40; ++c)
    EXPECT_EQ(mask->heights[static_cast<std::size_t>(c)], c > 20 ? 1 : 0);
}

TEST_F(TerrainCli, TiltedPlanesThroughAGeoTiff) {
  for (const double deg : {5.0, 15.0}) {
    const std::string in = path("plane.tif");
    RasterSpec s;
    s.crs = "EPSG:32633";  // a metric projection (UTM)
    write_raster(in, s, [&](int c, int r) {
      return std::tan(deg * kDeg) * 0.5 * (c + 0.3 * r) / std::hypot(1.0, 0.3);
    });
    const std::string hz = path("plane_hz.tif");
    const ProcessResult r = run_landsite(
        {"terrain", in, "-o", path("plane.json"), "--hazard-raster", hz, "--window", "4"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto mask = read_raster(hz);
    ASSERT_TRUE(mask);
    const std::size_t flagged = mask_from_values(*mask, std::nullopt).count();
    EXPECT_EQ(flagged, deg < 10.0 ? 0u : 1200u) << deg;
  }
}

// Exit 2, the file and the reason named, and nothing but the inputs left in the folder.
void expect_refused(const TerrainCli& t, const ProcessResult& r, const std::string& file,
                    const std::vector<std::string>& phrases, std::size_t inputs) {
  expect_rejected(r, file, phrases);
  EXPECT_EQ(t.entries().size(), inputs);
}

TEST_F(TerrainCli, BadRastersAreRefusedAndNothingIsWritten) {
  const std::string text = put("notes.tif", "this is not a raster\n");
  const auto run = [&](const std::string& in) {
    return run_landsite({"terrain", in, "-o", path("out.json"), "--hazard-raster", path("out.tif"),
                         "--svg", path("out.svg")});
  };
  expect_refused(*this, run(text), text, {"not a raster"}, 1);

  const std::string tiny = path("tiny.tif");
  RasterSpec one;
  one.width = one.height = 1;
  write_raster(tiny, one, [](int, int) { return 0.0; });
  expect_refused(*this, run(tiny), tiny, {"1 x 1 cells"}, 2);

  const std::string unknown = path("nodata.tif");
  RasterSpec nd;
  nd.nodata = -9999.0;
  write_raster(unknown, nd, [](int, int) { return -9999.0; });
  expect_refused(*this, run(unknown), unknown, {"every cell is nodata"}, 3);

  const std::string degrees = path("geographic.tif");
  RasterSpec geo;
  geo.crs = "EPSG:4326";
  geo.gt[0] = 10.0, geo.gt[1] = 0.0001, geo.gt[3] = 45.0, geo.gt[5] = -0.0001;
  write_raster(degrees, geo, [](int, int) { return 0.0; });
  expect_refused(*this, run(degrees), degrees, {"crs", "geographic", "reproject"}, 4);

  const std::string rotated = path("rotated.tif");
  RasterSpec rot;
  rot.gt[2] = 0.1;
  rot.gt[4] = 0.1;
  write_raster(rotated, rot, [](int, int) { return 0.0; });
  expect_refused(*this, run(rotated), rotated, {"geotransform", "rotated", "gdalwarp"}, 5);

  const std::string missing = path("missing.tif");
  expect_refused(*this, run(missing), missing, {"no such file"}, 5);
}

TEST_F(TerrainCli, ARasterDeclaringMoreCellsThanTheLimitIsRefusedBeforeAllocating) {
  // Found by tests/fuzz/fuzz_raster_reader: a sparse GeoTIFF of a few kilobytes declares
  // 20000 x 20000 cells (3.2 GB of heights); one of 200000 x 200000 crashed the reader.
  const std::string huge =
      (source_dir() / "tests/fuzz/corpus/fuzz_raster_reader/declared_huge.tif").string();
  const ProcessResult r = run_landsite({"terrain", huge, "-o", path("out.json")});
  expect_rejected(r, huge, {"20000 x 20000 cells", "at most 134217728 cells", "gdal_translate"});
  EXPECT_TRUE(entries().empty());
}

TEST_F(TerrainCli, AbsurdSettingsAreUsageErrorsAndNothingIsWritten) {
  const std::string in = path("flat.tif");
  write_raster(in, RasterSpec{}, [](int, int) { return 0.0; });  // 20 m x 15 m, 0.5 m cells
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--max-slope", "-5"}, "--max-slope"},
      {{"--max-slope", "nan"}, "--max-slope"},
      {{"--max-slope", "95"}, "--max-slope"},
      {{"--max-roughness", "-0.1"}, "--max-roughness"},
      {{"--max-roughness", "nan"}, "--max-roughness"},
      {{"--window", "0.3"}, "--window"},  // smaller than a cell
      {{"--window", "40"}, "--window"},   // larger than the map
      {{"--window", "-1"}, "--window"},
      {{"--margin", "-1"}, "--margin"},
      {{"--threshold", "0.5"}, "--threshold"},  // without --mask
      {{"--target", "1"}, "--target"},
  };
  for (const auto& [extra, option] : cases) {
    std::vector<std::string> args{"terrain",      in, "-o", path("out.json"), "--hazard-raster",
                                  path("out.tif")};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = run_landsite(args);
    expect_usage_error(r, option);
    EXPECT_EQ(entries().size(), 1u) << option;
  }
  // A map smaller than the lander.
  const std::string small = path("small.tif");
  RasterSpec s;
  s.width = s.height = 4;
  write_raster(small, s, [](int, int) { return 0.0; });
  expect_refused(*this, run_landsite({"terrain", small, "-o", path("out.json"), "--window", "1.5"}),
                 small, {"smaller than the lander"}, 2);
}

TEST_F(TerrainCli, GenerateDemRefusesBadSizes) {
  expect_usage_error(run_landsite({"generate", "--dem", path("d.tif"), "--size", "1,5"}), "--size");
  expect_usage_error(run_landsite({"generate", "--dem", path("d.tif"), "--cell", "0"}), "--cell");
  expect_usage_error(run_landsite({"generate", "--dem", path("d.tif"), "--boulder-alpha", "-1"}),
                     "--boulder-alpha");
  expect_usage_error(run_landsite({"generate"}), "OUTPUT");
  EXPECT_TRUE(entries().empty());
}

// End to end: the written hazards (non-convex, with holes that may touch at cell corners) are
// solved as written, and every returned pose is checked against every hazard cell of the
// written hazard raster with the true rotation.
TEST_F(TerrainCli, SolvedPosesKeepTheLanderOffEveryHazardCell) {
  const std::string dem = path("dem.tif");
  ASSERT_EQ(
      run_landsite({"generate", "--dem", dem, "--size", "200,160", "--cell", "0.25", "--seed", "2"})
          .exit_code,
      0);
  const std::string sc = path("t.json");
  const std::string hz = path("hz.tif");
  ProcessResult r = run_landsite({"terrain", dem, "-o", sc, "--hazard-raster", hz});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(sc);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto mask = read_raster(hz);
  ASSERT_TRUE(mask);
  const GridGeometry& g = mask->geometry;
  std::vector<ConvexPolygon> lander;
  for (const auto& piece : rings_of(j["lander"]))
    lander.push_back(*ConvexPolygon::from_points(piece));
  int poses = 0;
  for (const std::string target : {"10,10", "25,20", "40,30", "12,30"}) {
    r = run_landsite({"solve", sc, "--target", target, "--json"});
    ASSERT_EQ(r.exit_code, 0) << target << "\n" << r.err;
    const nlohmann::json rec = nlohmann::json::parse(r.out);
    const Pose2 pose{{rec["pose"]["x"].get<double>(), rec["pose"]["y"].get<double>()},
                     rec["pose"]["theta"].get<double>()};
    ++poses;
    for (const ConvexPolygon& piece : lander) {
      const ConvexPolygon placed = piece.transformed(pose);
      for (int row = 0; row < g.height; ++row) {
        for (int col = 0; col < g.width; ++col) {
          if (mask->heights[g.index(col, row)] == 0.0) continue;
          const Box2 b = g.cell_box(col, row);
          const auto cell = ConvexPolygon::from_points(
              std::vector<Vec2>{b.min, {b.max.x, b.min.y}, b.max, {b.min.x, b.max.y}});
          EXPECT_FALSE(overlaps(placed, *cell, 1e-9)) << target << " cell " << col << "," << row;
        }
      }
    }
  }
  EXPECT_EQ(poses, 4);
}

// The bundled terrain example through `terrain` and `solve`: its hazards have holes that touch
// their outer rings at cell corners, which the loader moves off (docs/shapes.md "Validation").
TEST_F(TerrainCli, BundledTerrainExampleSolves) {
  const std::string sc = path("small.json");
  const std::string tif = example_path("terrain_small.tif");
  ProcessResult r = run_landsite({"terrain", tif, "-o", sc});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The report's piece count is the one the scenario reader makes.
  const std::size_t at = r.out.find(" convex pieces");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::size_t from = r.out.rfind(' ', at - 1) + 1;
  const int reported = std::stoi(r.out.substr(from, at - from));
  r = run_landsite({"solve", sc, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rec = nlohmann::json::parse(r.out);
  EXPECT_EQ(rec["status"], "optimal");
  EXPECT_EQ(rec["hazard_pieces"].get<int>(), reported);
}

}  // namespace
}  // namespace landsite::testing
