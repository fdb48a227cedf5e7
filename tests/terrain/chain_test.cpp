// The whole chain of `landsite terrain` (run_terrain) on a hazard raster (an ASCII grid): with a
// margin, every cell that comes closer than the margin to a hazard cell (brute-force distances
// between the cells' squares) lies inside the written polygons, so that the margin reaches the
// scenario and not only the hazard raster.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "landsite/raster.hpp"
#include "support/files.hpp"
#include "terrain/terrain_test_support.hpp"

namespace landsite {
namespace {

using test::random_mask;

// The mask as an ASCII grid (Esri AAIGrid), written here: rows from the top, square cells.
std::string ascii_grid(const HazardMask& m) {
  const GridGeometry& g = m.geometry;
  std::ostringstream out;
  out.precision(17);
  out << "ncols " << g.width << "\nnrows " << g.height << "\nxllcorner " << g.x0 << "\nyllcorner "
      << g.y0 + g.height * g.dy << "\ncellsize " << g.dx << "\n";
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) out << (c ? " " : "") << int{m.hazard[g.index(c, r)]};
    out << "\n";
  }
  return out.str();
}

// Whether p lies on the segment a-b (within a hair of rounding).
bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 e = b - a;
  const double len2 = dot(e, e);
  const double t = std::clamp(dot(p - a, e) / len2, 0.0, 1.0);
  const Vec2 q = a + e * t;
  return std::hypot(p.x - q.x, p.y - q.y) <= 1e-9;
}

// Crossing-number test of p against a ring; true also when p lies on the ring.
bool in_ring(const std::vector<Vec2>& ring, Vec2 p, bool& on_boundary) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[j], b = ring[i];
    if (on_segment(a, b, p)) on_boundary = true;
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside;
}

// Whether p lies in the closed polygon: inside the outer ring and in no hole's interior.
bool covered(const std::vector<Shape>& shapes, Vec2 p) {
  for (const Shape& s : shapes) {
    bool boundary = false;
    if (!in_ring(s.outer, p, boundary) && !boundary) continue;
    bool in_hole = false;
    for (const auto& hole : s.holes) {
      bool hole_boundary = false;
      if (in_ring(hole, p, hole_boundary) && !hole_boundary) in_hole = true;
    }
    if (!in_hole) return true;
  }
  return false;
}

// The box distance of every cell to the nearest hazard cell's square, by brute force.
std::vector<double> distance_to_hazard(const HazardMask& m) {
  const GridGeometry& g = m.geometry;
  std::vector<double> out(g.cells(), kInf);
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      const Box2 a = g.cell_box(c, r);
      for (int rr = 0; rr < g.height; ++rr) {
        for (int cc = 0; cc < g.width; ++cc) {
          if (!m.hazard[g.index(cc, rr)]) continue;
          const Box2 b = g.cell_box(cc, rr);
          const double gx = std::max({0.0, b.min.x - a.max.x, a.min.x - b.max.x});
          const double gy = std::max({0.0, b.min.y - a.max.y, a.min.y - b.max.y});
          out[g.index(c, r)] = std::min(out[g.index(c, r)], std::hypot(gx, gy));
        }
      }
    }
  }
  return out;
}

TEST(TerrainChain, MarginReachesTheWrittenPolygonsOnRandomMasksWithSolidBlocks) {
  testing::TempDir dir;
  const GridGeometry g{40, 32, 500.0, 900.0, 0.5, -0.5};
  HazardMask m = random_mask(g, 0.03, 7);
  for (const auto& [c0, r0, w, h] :
       std::vector<std::array<int, 4>>{{4, 5, 9, 11}, {22, 14, 12, 8}}) {
    for (int r = r0; r < r0 + h; ++r) {
      for (int c = c0; c < c0 + w; ++c) m.hazard[g.index(c, r)] = 1;
    }
  }
  const auto file = dir.write("mask.asc", ascii_grid(m));
  const std::vector<double> distance = distance_to_hazard(m);
  std::size_t near_cells = 0;
  for (const double margin : {0.3, 1.3}) {
    TerrainJob job;
    job.input = file;
    job.mask = true;
    const std::vector<Vec2> triangle{{-0.2, -0.2}, {0.2, -0.2}, {0.0, 0.25}};
    job.lander = {*ConvexPolygon::from_points(triangle)};
    job.margin = margin;
    job.simplify = 0.05;
    const auto out = run_terrain(job);
    ASSERT_TRUE(out) << out.error().message();
    ASSERT_EQ(out->decision.hazard, m.hazard);
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        const double d = distance[g.index(c, r)];
        if (!(d < margin - 1e-9)) continue;
        EXPECT_TRUE(covered(out->scenario.hazards, g.cell_centre(c, r)))
            << "margin " << margin << " cell " << c << "," << r << " at " << d;
        if (d > 0.0) ++near_cells;
      }
    }
  }
  EXPECT_GT(near_cells, 300u);
}

}  // namespace
}  // namespace landsite
