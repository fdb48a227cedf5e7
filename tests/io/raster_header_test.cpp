// A raster too small for the lander is refused from its header, before a cell is read
// (docs/terrain.md "Input"): a 2 x 60,000,000-cell GeoTIFF, sparse so that it takes half a
// megabyte on disk, would take 1 GB of heights and seconds to read.

#include <cpl_string.h>
#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_srs_api.h>

#include <filesystem>
#include <string>
#include <vector>

#include "landsite/raster.hpp"
#include "support/files.hpp"

namespace landsite {
namespace {

namespace fs = std::filesystem;

constexpr int kColumns = 2;
constexpr int kRows = 60000000;
constexpr double kCell = 0.1;  // the map is 0.2 wide: no lander of radius 1 fits

// A Float32 GeoTIFF of kColumns x kRows cells in a local metric CRS, none of its blocks
// written (SPARSE_OK): GDAL reads them as zeros.
void write_sparse_geotiff(const fs::path& path) {
  GDALAllRegister();
  char** options = nullptr;
  options = CSLSetNameValue(options, "SPARSE_OK", "TRUE");
  options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
  GDALDatasetH ds = GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), kColumns, kRows, 1,
                               GDT_Float32, options);
  CSLDestroy(options);
  ASSERT_NE(ds, nullptr);
  double gt[6] = {0.0, kCell, 0.0, kRows * kCell, 0.0, -kCell};
  GDALSetGeoTransform(ds, gt);
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  OSRSetLocalCS(srs, "test frame");
  OSRSetLinearUnits(srs, SRS_UL_METER, 1.0);
  GDALSetSpatialRef(ds, srs);
  OSRDestroySpatialReference(srs);
  GDALClose(ds);
}

// A VRT of `tif` (header copied, pixels read from `tif`), then `tif` removed: any read of a
// cell fails, so that only a refusal from the header can succeed.
fs::path vrt_without_pixels(const fs::path& tif) {
  const fs::path vrt = fs::path(tif).replace_extension(".vrt");
  GDALDatasetH src = GDALOpen(tif.c_str(), GA_ReadOnly);
  EXPECT_NE(src, nullptr);
  GDALDatasetH copy = GDALCreateCopy(GDALGetDriverByName("VRT"), vrt.c_str(), src, FALSE, nullptr,
                                     nullptr, nullptr);
  EXPECT_NE(copy, nullptr);
  GDALClose(copy);
  GDALClose(src);
  fs::remove(tif);
  return vrt;
}

TerrainJob job_for(const fs::path& input) {
  TerrainJob job;
  job.input = input;
  const std::vector<Vec2> square = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  job.lander = {*ConvexPolygon::from_points(square)};
  return job;
}

void expect_too_small(const Expected<TerrainOutput>& out) {
  ASSERT_FALSE(out);
  EXPECT_NE(out.error().detail.find("smaller than the lander"), std::string::npos)
      << out.error().message();
  EXPECT_NE(out.error().detail.find("(0.2 x 6000000)"), std::string::npos) << out.error().message();
}

TEST(RasterHeader, AMapNarrowerThanTheLanderIsRefusedBeforeItsCellsAreRead) {
  testing::TempDir tmp;
  const fs::path tif = tmp.path() / "strip.tif";
  write_sparse_geotiff(tif);
  ASSERT_LT(fs::file_size(tif), 4u << 20);
  expect_too_small(run_terrain(job_for(tif)));
  // The same header with no readable cell: refused for its size, not for a failed read.
  expect_too_small(run_terrain(job_for(vrt_without_pixels(tif))));
}

TEST(RasterHeader, TheCheckSeesTheGridBeforeTheCells) {
  testing::TempDir tmp;
  const fs::path tif = tmp.path() / "strip.tif";
  write_sparse_geotiff(tif);
  const fs::path vrt = vrt_without_pixels(tif);
  GridGeometry seen;
  const Expected<ElevationGrid> r = read_raster(vrt, [&seen](const GridGeometry& g) {
    seen = g;
    return Expected<void>(make_error(ErrorCode::kInvalid, "", "refused by the test"));
  });
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().detail, "refused by the test");
  EXPECT_EQ(seen.width, kColumns);
  EXPECT_EQ(seen.height, kRows);
  EXPECT_DOUBLE_EQ(seen.dx, kCell);
  EXPECT_DOUBLE_EQ(seen.dy, -kCell);
}

}  // namespace
}  // namespace landsite
