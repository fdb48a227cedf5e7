// libFuzzer harness: the raster reader on arbitrary bytes, through GDAL's in-memory files
// (read_raster_bytes: any format GDAL detects from the content). Invariants: no crash or
// sanitizer report; a rejection names a reason in a bounded message; an accepted raster has the
// shape docs/terrain.md "Input" promises (at least 2 x 2 cells, a north-up grid with a positive
// cell width, one height per cell, every height finite or NaN); and writing it as a GeoTIFF
// (write_dem_geotiff, Float32) and reading that back gives the same grid and the same heights
// rounded to float (NaN where a height was NaN or beyond float's range), for rasters of up to
// 2^18 cells.

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <span>
#include <string>

#include "fuzz_check.hpp"
#include "io/raster_memory.hpp"
#include "landsite/raster.hpp"

namespace landsite::fuzz {
namespace {

// A private folder for the round trip's file, removed when the fuzzer exits.
const std::filesystem::path& scratch_file() {
  static const std::filesystem::path path = [] {
    std::string folder = (std::filesystem::temp_directory_path() / "landsite-fuzz-XXXXXX").string();
    FUZZ_CHECK(::mkdtemp(folder.data()) != nullptr);
    static const std::string keep = folder;
    std::atexit([] { std::filesystem::remove_all(keep); });
    return std::filesystem::path(folder) / "dem.tif";
  }();
  return path;
}

// What a Float32 GeoTIFF keeps of a height (FORMATS.md: NaN is nodata).
double as_float32(double z) {
  if (std::isnan(z) || std::abs(z) > std::numeric_limits<float>::max()) return std::nan("");
  const double kept = static_cast<float>(z);
  return std::isfinite(kept) ? kept : std::nan("");
}

void check_grid(const ElevationGrid& g) {
  const GridGeometry& geo = g.geometry;
  FUZZ_CHECK(geo.width >= 2 && geo.height >= 2);
  FUZZ_CHECK(geo.dx > 0.0 && std::isfinite(geo.dx) && geo.dy != 0.0 && std::isfinite(geo.dy));
  FUZZ_CHECK(std::isfinite(geo.x0) && std::isfinite(geo.y0));
  FUZZ_CHECK(g.heights.size() == geo.cells());
  for (double z : g.heights) FUZZ_CHECK(std::isfinite(z) || std::isnan(z));
}

void check_round_trip(const ElevationGrid& g) {
  const std::filesystem::path& file = scratch_file();
  const Expected<void> written = write_dem_geotiff(file, g);
  FUZZ_CHECK(written.has_value());
  const Expected<ElevationGrid> back = read_raster(file);
  FUZZ_CHECK(back.has_value());
  const GridGeometry& a = g.geometry;
  const GridGeometry& b = back->geometry;
  FUZZ_CHECK(a.width == b.width && a.height == b.height);
  FUZZ_CHECK(a.x0 == b.x0 && a.y0 == b.y0 && a.dx == b.dx && a.dy == b.dy);
  for (std::size_t k = 0; k < g.heights.size(); ++k) {
    const double want = as_float32(g.heights[k]);
    const double got = back->heights[k];
    FUZZ_CHECK(std::isnan(want) ? std::isnan(got) : got == want);
  }
}

}  // namespace
}  // namespace landsite::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace landsite;
  const Expected<ElevationGrid> grid = read_raster_bytes(std::span(data, size));
  if (!grid) {
    fuzz::check_error(grid.error());
    return 0;
  }
  fuzz::check_grid(*grid);
  // The round trip writes a compressed GeoTIFF: kept to rasters small enough to do it at the
  // fuzzer's pace (the reader's limit itself is 2^27 cells, kMaxRasterCells).
  if (grid->geometry.cells() <= (std::size_t{1} << 18)) fuzz::check_round_trip(*grid);
  return 0;
}
