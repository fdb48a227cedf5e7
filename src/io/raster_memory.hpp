#pragma once
// A raster held in memory rather than in a file (GDAL's /vsimem/): for bytes that arrive
// without a file name, and for fuzzing the raster reader without touching the disk.

#include <span>

#include "landsite/expected.hpp"
#include "landsite/terrain.hpp"

namespace landsite {

/// As read_raster (landsite/raster.hpp), from the bytes of a raster file in any format GDAL
/// detects from its content; the same refusals, except that there is no file to be missing.
Expected<ElevationGrid> read_raster_bytes(std::span<const unsigned char> bytes);

}  // namespace landsite
