// Shapes of any form (docs/shapes.md): decomposing a 10^4-vertex outline, loading a
// 100,000-feature GeoPackage through GDAL, and solving a non-convex map against the same map
// given as its convex pieces.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "landsite/gis.hpp"
#include "landsite/io.hpp"
#include "landsite/shape.hpp"
#include "landsite/solve.hpp"
#include "reference/shapes.hpp"

namespace landsite {
namespace {

void BM_Decompose10kOutline(benchmark::State& state) {
  std::mt19937 rng(3);
  const Shape s{testing::random_star(rng, 10000, {0, 0}, 90.0, 100.0), {}};
  std::size_t pieces = 0;
  for (auto _ : state) {
    Expected<std::vector<ConvexPolygon>> p = decompose(s);
    pieces = p ? p->size() : 0;
    benchmark::DoNotOptimize(pieces);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_Decompose10kOutline)->Unit(benchmark::kMillisecond);

// 100,000 small squares (every fifth an L-shape), written as GeoJSON and turned into a
// GeoPackage by GDAL's ogr2ogr once.
std::filesystem::path geopackage_100k() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "landsite_bench";
    std::filesystem::create_directories(dir);
    const std::filesystem::path gpkg = dir / "rocks_100k_utm.gpkg";
    if (std::filesystem::exists(gpkg)) return gpkg;
    const std::filesystem::path geojson = dir / "rocks_100k.geojson";
    std::ofstream out(geojson);
    out << R"({"type": "FeatureCollection", "features": [)";
    for (int i = 0; i < 100000; ++i) {
      const double x = (i % 400) * 2.0;
      const double y = (i / 400) * 2.0;
      out << (i ? ",\n" : "\n") << R"({"type": "Feature", "properties": {}, "geometry": )"
          << R"({"type": "Polygon", "coordinates": [[)";
      if (i % 5 == 0) {
        out << "[" << x << "," << y << "],[" << x + 1 << "," << y << "],[" << x + 1 << ","
            << y + 0.5 << "],[" << x + 0.5 << "," << y + 0.5 << "],[" << x + 0.5 << "," << y + 1
            << "],[" << x << "," << y + 1 << "],[" << x << "," << y << "]";
      } else {
        out << "[" << x << "," << y << "],[" << x + 1 << "," << y << "],[" << x + 1 << "," << y + 1
            << "],[" << x << "," << y + 1 << "],[" << x << "," << y << "]";
      }
      out << "]]}}";
    }
    out << "]}\n";
    out.close();
    // A metric CRS (a UTM zone): converted GeoJSON would get RFC 7946's WGS 84, in degrees,
    // which the reader refuses (docs/FORMATS.md "GIS layers").
    const std::string cmd =
        "ogr2ogr -q -f GPKG -a_srs EPSG:32633 '" + gpkg.string() + "' '" + geojson.string() + "'";
    if (std::system(cmd.c_str()) != 0) std::abort();
    return gpkg;
  }();
  return path;
}

void BM_LoadGeoPackage100k(benchmark::State& state) {
  const std::filesystem::path gpkg = geopackage_100k();
  std::size_t pieces = 0;
  for (auto _ : state) {
    Scenario s;
    if (!add_gis_hazards(s, gpkg)) state.SkipWithError("load failed");
    pieces = s.hazards.size();
    benchmark::DoNotOptimize(pieces);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_LoadGeoPackage100k)->Unit(benchmark::kMillisecond)->Iterations(3);

Scenario crater_field(bool as_pieces) {
  Expected<LoadedScenario> loaded =
      load_scenario(std::filesystem::path(LANDSITE_SOURCE_DIR) / "examples/crater_field.json");
  if (!loaded) std::abort();
  Scenario s = std::move(loaded->scenario);
  if (as_pieces) {
    // The same map as its convex pieces, as a user who decomposed it by hand would give it.
    s.hazard_shapes.clear();
    s.hazard_shape_of.clear();
    s.lander_shapes.clear();
    s.lander_shape_of.clear();
  }
  return s;
}

void solve_targets(benchmark::State& state, bool as_pieces) {
  Planner planner(crater_field(as_pieces));
  const Vec2 targets[] = {{24.5, 6.0}, {9, 9}, {27, 20}, {14, 16}, {36, 20}, {20, 5}};
  SolveSettings settings;
  for (auto _ : state) {
    for (Vec2 t : targets) benchmark::DoNotOptimize(planner.solve(t, settings).offset);
  }
  state.counters["hazard_pieces"] = static_cast<double>(planner.scenario().hazards.size());
}

void BM_SolveCraterFieldNonConvex(benchmark::State& state) { solve_targets(state, false); }
void BM_SolveCraterFieldAsConvexPieces(benchmark::State& state) { solve_targets(state, true); }
BENCHMARK(BM_SolveCraterFieldNonConvex)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveCraterFieldAsConvexPieces)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace landsite
