// Raster files through GDAL (docs/terrain.md "Input"): band 1 in map units, nodata as NaN, and
// the refusals that keep slopes meaningful (no geotransform, rotated grids, degrees).

#include "landsite/raster.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <fmt/format.h>
#include <gdal.h>
#include <ogr_srs_api.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <mutex>

#include "io/raster_memory.hpp"
#include "io/temp_file.hpp"

namespace landsite {
namespace {

void register_drivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

// GDAL's own messages are collected for our error instead of being printed.
class QuietGdal {
 public:
  QuietGdal() {
    register_drivers();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
  static std::string last() {
    const char* m = CPLGetLastErrorMsg();
    return m && *m ? std::string(": ") + m : std::string();
  }
};

struct Dataset {
  GDALDatasetH h = nullptr;
  ~Dataset() {
    if (h) GDALClose(h);
  }
};

Unexpected invalid(std::string detail) {
  return make_error(ErrorCode::kInvalid, "", std::move(detail));
}

Expected<void> check_crs(GDALDatasetH ds) {
  OGRSpatialReferenceH srs = GDALGetSpatialRef(ds);
  if (srs && OSRIsGeographic(srs)) {
    return make_error(ErrorCode::kInvalid, "crs",
                      "is geographic (degrees), so cell sizes are not lengths; reproject the "
                      "raster to a metric map projection first (for example gdalwarp -t_srs "
                      "with a local transverse Mercator or equirectangular projection)");
  }
  return {};
}

template <class Fill>
Expected<void> write_geotiff(const std::filesystem::path& path, const GridGeometry& g,
                             GDALDataType type, std::optional<double> nodata, Fill&& fill) {
  const auto fail = [](std::string detail) {
    return make_error(ErrorCode::kIo, "", std::move(detail));
  };
  QuietGdal quiet;
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  if (!driver) return fail("GDAL has no GeoTIFF driver");
  // GDAL writes the file by name: the temporary file is created (ours alone), closed, and
  // rewritten by GDAL; the destructor removes it on every failure.
  Expected<TempFile> file = TempFile::create_beside(path);
  if (!file) return Unexpected{file.error()};
  file->close_descriptor();
  const std::filesystem::path& temp = file->path();
  char** options = nullptr;
  options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
  options = CSLSetNameValue(options, "PREDICTOR", type == GDT_Float32 ? "3" : "2");
  options = CSLSetNameValue(options, "TILED", "YES");
  Dataset ds{GDALCreate(driver, temp.c_str(), g.width, g.height, 1, type, options)};
  CSLDestroy(options);
  if (!ds.h) return fail("cannot be created" + QuietGdal::last());
  double gt[6] = {g.x0, g.dx, 0.0, g.y0, 0.0, g.dy};
  GDALSetGeoTransform(ds.h, gt);
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  OSRSetLocalCS(srs, "landsite local metric frame");
  OSRSetLinearUnits(srs, SRS_UL_METER, 1.0);
  GDALSetSpatialRef(ds.h, srs);
  OSRDestroySpatialReference(srs);
  GDALRasterBandH band = GDALGetRasterBand(ds.h, 1);
  if (nodata) GDALSetRasterNoDataValue(band, *nodata);
  CPLErr err = CE_None;
  std::vector<typename std::invoke_result_t<Fill, std::size_t>> row(
      static_cast<std::size_t>(g.width));
  for (int r = 0; r < g.height && err == CE_None; ++r) {
    for (int c = 0; c < g.width; ++c) row[static_cast<std::size_t>(c)] = fill(g.index(c, r));
    err = GDALRasterIO(band, GF_Write, 0, r, g.width, 1, row.data(), g.width, 1, type, 0, 0);
  }
  GDALClose(ds.h);
  ds.h = nullptr;
  if (err != CE_None || CPLGetLastErrorType() >= CE_Failure) {
    return fail("cannot be written" + QuietGdal::last());
  }
  return file->commit();
}

// Band 1 of the dataset GDAL opens under `name` (a file or a /vsimem/ buffer); `accept` judges
// the grid from the header, before a cell is read.
Expected<ElevationGrid> read_dataset(const char* name, const RasterGridCheck& accept = {}) {
  QuietGdal quiet;
  Dataset ds{GDALOpen(name, GA_ReadOnly)};
  if (!ds.h)
    return make_error(ErrorCode::kParse, "", "is not a raster GDAL can read" + QuietGdal::last());
  if (GDALGetRasterCount(ds.h) < 1) return invalid("has no raster band");
  const int w = GDALGetRasterXSize(ds.h);
  const int h = GDALGetRasterYSize(ds.h);
  if (w < 2 || h < 2) {
    return invalid(fmt::format("is {} x {} cells; at least 2 x 2 are needed", w, h));
  }
  // A few bytes of header can declare any size (a sparse GeoTIFF of 5 MB said 200000 x 200000,
  // 320 GB of heights): refuse before allocating (docs/terrain.md "Input").
  if (static_cast<double>(w) * static_cast<double>(h) > static_cast<double>(kMaxRasterCells)) {
    return invalid(
        fmt::format("is {} x {} cells; at most {} cells are read (1 GB of heights): "
                    "cut or resample it first (gdal_translate -srcwin or -tr)",
                    w, h, kMaxRasterCells));
  }
  double gt[6];
  if (GDALGetGeoTransform(ds.h, gt) != CE_None) {
    return make_error(ErrorCode::kInvalid, "geotransform",
                      "missing: without it cell sizes are unknown; georeference the raster "
                      "first (for example gdal_edit.py -a_ullr or -a_srs)");
  }
  if (gt[2] != 0.0 || gt[4] != 0.0) {
    return make_error(ErrorCode::kInvalid, "geotransform",
                      "is rotated or sheared; resample it to a north-up grid first (gdalwarp)");
  }
  if (!(gt[1] > 0.0) || gt[5] == 0.0 || !std::isfinite(gt[0]) || !std::isfinite(gt[3]) ||
      !std::isfinite(gt[1]) || !std::isfinite(gt[5])) {
    return make_error(ErrorCode::kInvalid, "geotransform",
                      fmt::format("cell size {} x {} is not usable: columns must run east with a "
                                  "positive width; resample it first (gdalwarp)",
                                  gt[1], gt[5]));
  }
  if (auto crs = check_crs(ds.h); !crs) return Unexpected{crs.error()};

  ElevationGrid out{GridGeometry{w, h, gt[0], gt[3], gt[1], gt[5]}, {}};
  if (accept) {
    if (Expected<void> accepted = accept(out.geometry); !accepted)
      return Unexpected{accepted.error()};
  }
  out.heights.resize(out.geometry.cells());
  GDALRasterBandH band = GDALGetRasterBand(ds.h, 1);
  if (GDALRasterIO(band, GF_Read, 0, 0, w, h, out.heights.data(), w, h, GDT_Float64, 0, 0) !=
      CE_None) {
    return make_error(ErrorCode::kIo, "", "cannot be read" + QuietGdal::last());
  }
  int has_nodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  for (double& z : out.heights) {
    if (!std::isfinite(z) || (has_nodata && z == nodata)) z = std::nan("");
  }
  return out;
}

}  // namespace

Expected<ElevationGrid> read_raster(const std::filesystem::path& path,
                                    const RasterGridCheck& accept) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return make_error(ErrorCode::kIo, "", "no such file");
  if (std::filesystem::is_directory(path, ec)) {
    return make_error(ErrorCode::kIo, "", "is a directory, not a file");
  }
  return read_dataset(path.c_str(), accept);
}

std::vector<std::filesystem::path> raster_files(const std::filesystem::path& path) {
  QuietGdal quiet;
  std::vector<std::filesystem::path> files;
  const Dataset ds{GDALOpen(path.c_str(), GA_ReadOnly)};
  if (!ds.h) return files;
  char** list = GDALGetFileList(ds.h);
  for (char** name = list; name && *name; ++name) files.emplace_back(*name);
  CSLDestroy(list);
  return files;
}

Expected<ElevationGrid> read_raster_bytes(std::span<const unsigned char> bytes) {
  register_drivers();
  // A name of its own for every call, so that concurrent reads never share a buffer.
  static std::atomic<unsigned long> serial{0};
  const std::string name = fmt::format("/vsimem/landsite-{}-{}", ::getpid(), serial++);
  // GDAL only reads the buffer (bTakeOwnership false: it stays ours).
  VSILFILE* f = VSIFileFromMemBuffer(name.c_str(), const_cast<GByte*>(bytes.data()),
                                     static_cast<vsi_l_offset>(bytes.size()), FALSE);
  if (!f) return make_error(ErrorCode::kIo, "", "cannot be held in memory");
  VSIFCloseL(f);
  Expected<ElevationGrid> out = read_dataset(name.c_str());
  VSIUnlink(name.c_str());
  return out;
}

Expected<void> write_dem_geotiff(const std::filesystem::path& path, const ElevationGrid& dem) {
  return write_geotiff(path, dem.geometry, GDT_Float32, std::nan(""),
                       [&](std::size_t k) { return static_cast<float>(dem.heights[k]); });
}

Expected<void> write_mask_geotiff(const std::filesystem::path& path, const HazardMask& mask) {
  return write_geotiff(path, mask.geometry, GDT_Byte, std::nullopt,
                       [&](std::size_t k) { return mask.hazard[k]; });
}

}  // namespace landsite
