// The slope and roughness detector on terrains whose answer is known (tilted planes, rocks on a
// plane, a nodata hole, a crater), against a direct least-squares fit (Eigen) cell by cell, and
// its refusal of settings that make no sense.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "terrain/terrain_test_support.hpp"

namespace landsite {
namespace {

using test::grid;
using test::sample;

constexpr double kDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

DetectionSettings defaults(double window) {
  DetectionSettings s;
  s.window = window;
  return s;
}

Detection detect(const ElevationGrid& dem, const DetectionSettings& s) {
  auto d = detect_hazards(dem, s);
  EXPECT_TRUE(d) << d.error().message();
  return d ? *d : Detection{};
}

ElevationGrid tilted(double slope_deg, double azimuth_deg) {
  const double t = std::tan(slope_deg * kDeg);
  const double cx = std::cos(azimuth_deg * kDeg), cy = std::sin(azimuth_deg * kDeg);
  return sample(grid(60, 50, 0.5, -7.0, 3.0),
                [&](Vec2 p) { return 100.0 + t * (cx * p.x + cy * p.y); });
}

TEST(Detect, PlaneTiltedFiveDegreesHasNoHazardAtTenDegrees) {
  for (const double azimuth : {0.0, 30.0, 90.0, 200.0}) {
    const Detection d = detect(tilted(5.0, azimuth), defaults(4.0));
    EXPECT_EQ(d.mask.count(), 0u) << azimuth;
  }
}

TEST(Detect, PlaneTiltedFifteenDegreesIsHazardEverywhere) {
  for (const double azimuth : {0.0, 30.0, 90.0, 200.0}) {
    const ElevationGrid dem = tilted(15.0, azimuth);
    const Detection d = detect(dem, defaults(4.0));
    EXPECT_EQ(d.mask.count(), dem.geometry.cells()) << azimuth;
    EXPECT_EQ(d.counts.slope, dem.geometry.cells());  // slope, never roughness: it is a plane
  }
}

struct Rock {
  Vec2 centre;
  double radius;
  double height;
  bool cylinder;  ///< else a hemisphere-like cap of the given height
  [[nodiscard]] double at(Vec2 p) const {
    const double r = norm(p - centre);
    if (r > radius) return 0.0;
    return cylinder ? height : height * std::sqrt(1.0 - (r / radius) * (r / radius));
  }
};

TEST(Detect, RocksOnFlatGroundAreFlaggedAndFarGroundIsFree) {
  const GridGeometry g = grid(96, 96, 0.5);
  const double window = 4.0;  // 9 x 9 cells
  const std::vector<Rock> rocks{{{10.0, 10.0}, 0.8, 1.0, true},
                                {{30.0, 12.0}, 1.2, 0.6, true},
                                {{12.0, 32.0}, 0.8, 0.8, false},
                                {{34.0, 34.0}, 1.5, 1.5, false}};
  const ElevationGrid dem = sample(g, [&](Vec2 p) {
    double z = 0.0;
    for (const Rock& r : rocks) z += r.at(p);
    return z;
  });
  const DetectionSettings s = defaults(window);
  const Detection d = detect(dem, s);
  const int cells_in_window = 9 * 9;
  for (const Rock& rock : rocks) {
    // With one rock in a full window centred on the cell, the fitted plane passes through the
    // window's mean height at the cell (its centroid), which is at most the rock's summed
    // height over the window's cells: any cell higher than that plus the limit is flagged.
    double rock_sum = 0.0;
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) rock_sum += rock.at(g.cell_centre(c, r));
    }
    const double mean_bound = rock_sum / cells_in_window;
    int flagged_on_rock = 0;
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        const double z = rock.at(g.cell_centre(c, r));
        if (z > s.max_roughness + mean_bound) {
          EXPECT_EQ(d.mask.hazard[g.index(c, r)], 1) << c << "," << r;
          ++flagged_on_rock;
        }
      }
    }
    EXPECT_GT(flagged_on_rock, 0);
  }
  // Ground farther than one window from every rock: a flat window, a flat plane, no hazard.
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      const Vec2 p = g.cell_centre(c, r);
      bool far = true;
      for (const Rock& rock : rocks) far = far && norm(p - rock.centre) > rock.radius + window;
      if (far) {
        EXPECT_EQ(d.mask.hazard[g.index(c, r)], 0) << c << "," << r;
      }
    }
  }
}

TEST(Detect, NodataCellsAreHazardsAndTheirNeighboursStillFitAPlane) {
  ElevationGrid dem = tilted(3.0, 45.0);
  const GridGeometry& g = dem.geometry;
  for (int r = 20; r < 26; ++r) {
    for (int c = 30; c < 34; ++c) dem.heights[g.index(c, r)] = kNaN;
  }
  const Detection d = detect(dem, defaults(4.0));
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      const bool hole = r >= 20 && r < 26 && c >= 30 && c < 34;
      EXPECT_EQ(d.mask.hazard[g.index(c, r)], hole ? 1 : 0) << c << "," << r;
    }
  }
  EXPECT_EQ(d.counts.nodata, 24u);
}

TEST(Detect, AllNodataIsAllHazard) {
  const ElevationGrid dem = sample(grid(8, 8, 1.0), [](Vec2) { return kNaN; });
  const Detection d = detect(dem, defaults(3.0));
  EXPECT_EQ(d.mask.count(), 64u);
}

TEST(Detect, CraterWallsSteeperThanTheLimitAreFlaggedFloorAndPlainsAreFree) {
  // A conical crater: flat floor to r = 4, walls at 20 degrees to the rim at r = 14 (depth
  // 3.64, depth/diameter 0.13), flat plains beyond.
  const Vec2 centre{20.0, 20.0};
  const double floor_r = 4.0, rim_r = 14.0, wall = std::tan(20.0 * kDeg);
  const GridGeometry g = grid(80, 80, 0.5);
  const ElevationGrid dem = sample(g, [&](Vec2 p) {
    const double r = norm(p - centre);
    return -wall * std::clamp(rim_r - r, 0.0, rim_r - floor_r);
  });
  const double window = 4.0;
  const Detection d = detect(dem, defaults(window));
  const double reach = window / 2.0 * std::sqrt(2.0) + 0.5;  // half-diagonal plus a cell
  int wall_cells = 0;
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      const double dist = norm(g.cell_centre(c, r) - centre);
      const std::uint8_t hz = d.mask.hazard[g.index(c, r)];
      if (dist > floor_r + reach && dist < rim_r - reach) {
        EXPECT_EQ(hz, 1) << "wall " << c << "," << r;
        ++wall_cells;
      }
      if (dist < floor_r - reach || dist > rim_r + reach) {
        EXPECT_EQ(hz, 0) << c << "," << r;
      }
    }
  }
  EXPECT_GT(wall_cells, 100);
}

// The detector's decision recomputed directly: the least-squares plane through the window's
// known cells in map units (Eigen's QR), its slope, the cell's residual.
TEST(Detect, AgreesWithADirectLeastSquaresFitOnRoughTerrain) {
  for (const double dy : {-0.7, 0.7}) {  // north-up and south-up rows, non-square cells
    GridGeometry g{41, 33, 5.0, -3.0, 0.5, dy};
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.15);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ElevationGrid dem{g, std::vector<double>(g.cells())};
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        const Vec2 p = g.cell_centre(c, r);
        dem.heights[g.index(c, r)] =
            u(rng) < 0.08 ? kNaN : 50.0 + 0.3 * std::sin(p.x) * p.y + noise(rng);
      }
    }
    DetectionSettings s;
    s.window = 2.9;  // 2 x 5 cells... half 2 columns, 2 rows
    s.max_slope_deg = 25.0;
    s.max_roughness = 0.2;
    const Detection d = detect(dem, s);
    const int hx = 2, hy = 2;
    int compared = 0;
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        const double zc = dem.heights[g.index(c, r)];
        const std::uint8_t got = d.mask.hazard[g.index(c, r)];
        if (std::isnan(zc)) {
          EXPECT_EQ(got, 1);
          continue;
        }
        std::vector<Eigen::Vector3d> rows;
        std::vector<double> zs;
        for (int rr = std::max(0, r - hy); rr <= std::min(g.height - 1, r + hy); ++rr) {
          for (int cc = std::max(0, c - hx); cc <= std::min(g.width - 1, c + hx); ++cc) {
            const double z = dem.heights[g.index(cc, rr)];
            if (std::isnan(z)) continue;
            const Vec2 p = g.cell_centre(cc, rr) - g.cell_centre(c, r);
            rows.emplace_back(1.0, p.x, p.y);
            zs.push_back(z);
          }
        }
        Eigen::MatrixXd a(rows.size(), 3);
        Eigen::VectorXd b(rows.size());
        for (std::size_t k = 0; k < rows.size(); ++k) {
          a.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
          b(static_cast<Eigen::Index>(k)) = zs[k];
        }
        const Eigen::Vector3d plane = a.colPivHouseholderQr().solve(b);
        const double slope = std::atan(std::hypot(plane(1), plane(2))) / kDeg;
        const double residual = std::abs(zc - plane(0));
        // Decisions within rounding of a threshold may go either way.
        if (std::abs(slope - s.max_slope_deg) < 1e-6 ||
            std::abs(residual - s.max_roughness) < 1e-9) {
          continue;
        }
        const bool expected = slope > s.max_slope_deg || residual > s.max_roughness;
        EXPECT_EQ(got, expected ? 1 : 0)
            << c << "," << r << " slope " << slope << " residual " << residual;
        ++compared;
      }
    }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(d.counts.slope, 0u);
    EXPECT_GT(d.counts.roughness, 0u);
  }
}

// The least-squares plane z = a + b x + c y through points (x, y, z) given relative to the
// fitted cell's centre, solved from its 3 x 3 normal equations by Cramer's rule; the fit
// written out here so that the detector is compared with a computation of its own.
struct Plane {
  double a = 0.0, b = 0.0, c = 0.0;
};

Plane fit_plane(const std::vector<std::array<double, 3>>& pts) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, sz = 0, sxz = 0, syz = 0;
  for (const auto& [x, y, z] : pts) {
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
    sz += z, sxz += x * z, syz += y * z;
  }
  const auto det3 = [](double a11, double a12, double a13, double a21, double a22, double a23,
                       double a31, double a32, double a33) {
    return a11 * (a22 * a33 - a23 * a32) - a12 * (a21 * a33 - a23 * a31) +
           a13 * (a21 * a32 - a22 * a31);
  };
  const double det = det3(n, sx, sy, sx, sxx, sxy, sy, sxy, syy);
  return {det3(sz, sx, sy, sxz, sxx, sxy, syz, sxy, syy) / det,
          det3(n, sz, sy, sx, sxz, sxy, sy, syz, syy) / det,
          det3(n, sx, sz, sx, sxx, sxz, sy, sxy, syz) / det};
}

// The window's half-size in cells from its definition (docs/terrain.md "Hazard detection"):
// the cells whose centres are at most half the window from the fitted cell's, counted step by
// step.
int half_window(double window, double step) {
  int k = 0;
  while ((k + 1) * step <= 0.5 * window * (1.0 + 1e-12)) ++k;
  return k;
}

// Cells twice as tall as wide with a window of 2.2: two cells either way across the columns,
// one across the rows, so a detector that took one half-size for the other fits its planes
// over the wrong cells. Each decision against the fit above.
TEST(Detect, NonSquareCellsWithDifferentHalfWindowsAgreeWithADirectFit) {
  for (const double dy : {-1.0, 1.0}) {
    const GridGeometry g{30, 24, -7.5, dy < 0.0 ? 12.0 : -12.0, 0.5, dy};  // about (0, 0)
    DetectionSettings s;
    s.window = 2.2;
    s.max_slope_deg = 20.0;
    s.max_roughness = 0.15;
    const int hx = half_window(s.window, g.dx);
    const int hy = half_window(s.window, std::abs(g.dy));
    ASSERT_EQ(hx, 2);
    ASSERT_EQ(hy, 1);
    std::mt19937 rng(29);
    std::normal_distribution<double> noise(0.0, 0.08);
    const ElevationGrid dem = sample(g, [&](Vec2 p) {
      return 20.0 + 0.2 * p.x + 0.2 * std::sin(1.7 * p.y) + 0.02 * p.x * p.y + noise(rng);
    });
    const Detection d = detect(dem, s);
    int compared = 0, flagged = 0;
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        std::vector<std::array<double, 3>> pts;
        for (int rr = std::max(0, r - hy); rr <= std::min(g.height - 1, r + hy); ++rr) {
          for (int cc = std::max(0, c - hx); cc <= std::min(g.width - 1, c + hx); ++cc) {
            const Vec2 p = g.cell_centre(cc, rr) - g.cell_centre(c, r);
            pts.push_back({p.x, p.y, dem.heights[g.index(cc, rr)]});
          }
        }
        const Plane plane = fit_plane(pts);
        const double slope = std::atan(std::hypot(plane.b, plane.c)) / kDeg;
        const double residual = std::abs(dem.heights[g.index(c, r)] - plane.a);
        if (std::abs(slope - s.max_slope_deg) < 1e-6 ||
            std::abs(residual - s.max_roughness) < 1e-9) {
          continue;  // within rounding of a threshold: either answer is right
        }
        const bool expected = slope > s.max_slope_deg || residual > s.max_roughness;
        EXPECT_EQ(d.mask.hazard[g.index(c, r)], expected ? 1 : 0)
            << c << "," << r << " slope " << slope << " residual " << residual;
        ++compared;
        flagged += expected ? 1 : 0;
      }
    }
    EXPECT_GT(compared, 700);
    // Both answers are common, so a wrong window shows.
    EXPECT_GT(flagged, 100);
    EXPECT_LT(flagged, compared - 100);
  }
}

TEST(Detect, RefusesSettingsThatMakeNoSense) {
  const GridGeometry g = grid(20, 10, 1.0);
  const auto refused = [&](DetectionSettings s, const char* item) {
    const auto checked = check_detection(g, s);
    ASSERT_FALSE(checked.has_value()) << item;
    EXPECT_EQ(checked.error().item, item);
    EXPECT_EQ(checked.error().code, ErrorCode::kUsage);
  };
  DetectionSettings ok = defaults(3.0);
  EXPECT_TRUE(check_detection(g, ok).has_value());
  for (const double v : {-1.0, 0.0, 90.0, 120.0, kNaN}) {
    DetectionSettings s = ok;
    s.max_slope_deg = v;
    refused(s, "max_slope");
  }
  for (const double v : {-0.1, 0.0, kNaN, std::numeric_limits<double>::infinity()}) {
    DetectionSettings s = ok;
    s.max_roughness = v;
    refused(s, "max_roughness");
  }
  for (const double v : {0.5, 1.0, 1.9, 10.5, kNaN, -2.0}) {  // below two cells, above the map
    DetectionSettings s = ok;
    s.window = v;
    refused(s, "window");
  }
  DetectionSettings whole = ok;
  whole.window = 10.0;  // exactly the map's short side
  EXPECT_TRUE(check_detection(g, whole).has_value());
  EXPECT_FALSE(detect_hazards(sample(g, [](Vec2) { return 0.0; }), DetectionSettings{}));
}

TEST(Detect, MaskFromValuesAndThreshold) {
  ElevationGrid v{grid(3, 1, 1.0), {0.0, 0.4, kNaN}};
  EXPECT_EQ(mask_from_values(v, std::nullopt).hazard, (std::vector<std::uint8_t>{0, 1, 1}));
  EXPECT_EQ(mask_from_values(v, 0.5).hazard, (std::vector<std::uint8_t>{0, 0, 1}));
  EXPECT_EQ(mask_from_values(v, 0.3).hazard, (std::vector<std::uint8_t>{0, 1, 1}));
}

}  // namespace
}  // namespace landsite
