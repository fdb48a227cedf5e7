// Vectorisation of hazard cells: the traced polygons are exactly the union of the hazard
// squares; the outward simplification covers every hazard cell's whole square (checked with
// Boost.Geometry's polygon difference, an independent implementation), keeps holes open and
// never makes polygons overlap; growing by a margin agrees with a brute-force distance check;
// the scenario text reads back.

#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <nlohmann/json.hpp>
#include <random>

#include "landsite/io.hpp"
#include "terrain/terrain_test_support.hpp"

namespace landsite {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;  // clockwise outer, closed
using BgMulti = bg::model::multi_polygon<BgPolygon>;

using test::grid;
using test::random_mask;

BgPolygon to_bg(const HazardPolygon& p) {
  BgPolygon out;
  for (const Vec2 v : p.outer) out.outer().push_back({v.x, v.y});
  for (const auto& h : p.holes) {
    out.inners().emplace_back();
    for (const Vec2 v : h) out.inners().back().push_back({v.x, v.y});
  }
  bg::correct(out);
  return out;
}

BgMulti to_bg(const std::vector<HazardPolygon>& ps) {
  BgMulti m;
  for (const auto& p : ps) m.push_back(to_bg(p));
  return m;
}

BgPolygon square(const Box2& b) {
  BgPolygon s;
  bg::append(s.outer(), BgPoint{b.min.x, b.min.y});
  bg::append(s.outer(), BgPoint{b.min.x, b.max.y});
  bg::append(s.outer(), BgPoint{b.max.x, b.max.y});
  bg::append(s.outer(), BgPoint{b.max.x, b.min.y});
  bg::append(s.outer(), BgPoint{b.min.x, b.min.y});
  return s;
}

// The area of the hazard cell squares left outside the polygons (0 when conservative).
double uncovered_area(const HazardMask& m, const std::vector<HazardPolygon>& polys) {
  const BgMulti all = to_bg(polys);
  const GridGeometry& g = m.geometry;
  double lost = 0.0;
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      if (!m.hazard[g.index(c, r)]) continue;
      BgMulti rest;
      bg::difference(square(g.cell_box(c, r)), all, rest);
      lost += bg::area(rest);
    }
  }
  return lost;
}

// The area of `inner` outside `outer`, both valid polygon sets.
double area_outside(const std::vector<HazardPolygon>& inner,
                    const std::vector<HazardPolygon>& outer) {
  BgMulti rest;
  bg::difference(to_bg(inner), to_bg(outer), rest);
  return bg::area(rest);
}

bool inside(const std::vector<HazardPolygon>& polys, Vec2 p) {
  const BgPoint q{p.x, p.y};
  for (const auto& poly : polys) {
    if (bg::within(q, to_bg(poly))) return true;
  }
  return false;
}

TEST(Trace, IsExactlyTheUnionOfTheHazardSquares) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    for (const double dy : {-0.5, 0.5}) {
      GridGeometry g{23, 17, 100.0, 200.0, 0.25, dy};
      const HazardMask m = random_mask(g, 0.45, seed);
      const auto polys = trace_hazard_cells(m);
      EXPECT_DOUBLE_EQ(total_area(polys), m.count() * g.cell_area());
      for (int r = 0; r < g.height; ++r) {
        for (int c = 0; c < g.width; ++c) {
          EXPECT_EQ(inside(polys, g.cell_centre(c, r)), m.hazard[g.index(c, r)] == 1);
        }
      }
      for (const auto& p : polys) {
        EXPECT_TRUE(bg::is_valid(to_bg(p)));
        EXPECT_GT(signed_area2(p.outer), 0.0);
        for (const auto& h : p.holes) EXPECT_LT(signed_area2(h), 0.0);
      }
      EXPECT_NEAR(uncovered_area(m, polys), 0.0, 1e-9);
    }
  }
}

TEST(Trace, DiagonalNeighboursAreSeparatePolygonsAndARingKeepsItsHole) {
  // Row 0 is the top row.
  HazardMask m{grid(5, 5, 1.0), {1, 1, 1, 1, 1,  //
                                 1, 0, 0, 0, 1,  //
                                 1, 0, 0, 0, 1,  //
                                 1, 1, 1, 1, 1,  //
                                 0, 0, 0, 0, 0}};
  auto polys = trace_hazard_cells(m);
  ASSERT_EQ(polys.size(), 1u);
  EXPECT_EQ(polys[0].outer.size(), 4u);
  ASSERT_EQ(polys[0].holes.size(), 1u);
  EXPECT_EQ(polys[0].holes[0].size(), 4u);
  EXPECT_DOUBLE_EQ(polys[0].area(), 14.0);

  HazardMask diag{grid(2, 2, 1.0), {1, 0, 0, 1}};
  polys = trace_hazard_cells(diag);
  ASSERT_EQ(polys.size(), 2u);
  for (const auto& p : polys) EXPECT_EQ(p.outer.size(), 4u);
}

TEST(Simplify, CoversEveryHazardSquareAndEachResultItsInput) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const GridGeometry g = grid(40, 30, 0.5, -5.0, 7.0);
    const HazardMask m = random_mask(g, 0.35, seed);
    const auto exact = trace_hazard_cells(m);
    for (const double ratio : {0.02, 0.1, 0.5}) {
      const auto simple = simplify_outward(exact, ratio);
      ASSERT_TRUE(simple) << simple.error().message();
      for (const auto& p : *simple) EXPECT_TRUE(bg::is_valid(to_bg(p)));
      std::size_t before = 0, after = 0;
      for (const auto& p : exact) before += p.outer.size();
      for (const auto& p : *simple) after += p.outer.size();
      EXPECT_LE(after, before);
      EXPECT_GE(total_area(*simple), total_area(exact));
      // Each result covers its own input polygon, and the traced polygons are the hazard
      // squares' union (Trace tests), so every square is covered.
      ASSERT_EQ(simple->size(), exact.size());
      for (std::size_t k = 0; k < exact.size(); ++k) {
        EXPECT_NEAR(area_outside({exact[k]}, {(*simple)[k]}), 0.0, 1e-9);
      }
    }
  }
}

TEST(Simplify, HolesStayOpen) {
  // A thick ring of hazard around a safe 6 x 6 plain, with a jagged inner edge.
  const GridGeometry g = grid(20, 20, 1.0);
  HazardMask m{g, std::vector<std::uint8_t>(g.cells(), 0)};
  for (int r = 2; r < 18; ++r) {
    for (int c = 2; c < 18; ++c) {
      const bool plain = r >= 7 && r < 13 && c >= 7 && c < 13;
      const bool notch = (r == 6 && c % 2 == 0) || (c == 13 && r % 3 == 0);
      m.hazard[g.index(c, r)] = plain || notch ? 0 : 1;
    }
  }
  const auto exact = trace_hazard_cells(m);
  ASSERT_EQ(exact.size(), 1u);
  EXPECT_EQ(exact[0].holes.size(), 6u);  // the plain with its notches, and five lone cells
  const auto simple = simplify_outward(exact, 0.5);
  ASSERT_TRUE(simple);
  ASSERT_EQ(simple->size(), 1u);
  EXPECT_EQ((*simple)[0].holes.size(), 6u);
  EXPECT_FALSE(inside(*simple, g.cell_centre(10, 10)));  // the plain's middle stays safe
  EXPECT_NEAR(uncovered_area(m, *simple), 0.0, 1e-9);
}

TEST(Simplify, ZeroRatioKeepsThePolygonsAndANegativeOneIsRefused) {
  const HazardMask m = random_mask(grid(10, 10, 1.0), 0.3, 5);
  const auto exact = trace_hazard_cells(m);
  const auto same = simplify_outward(exact, 0.0);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->size(), exact.size());
  EXPECT_FALSE(simplify_outward(exact, -0.1));
  EXPECT_FALSE(simplify_outward(exact, std::nan("")));
}

TEST(Grow, MatchesABruteForceDistanceCheck) {
  for (const double margin : {0.3, 1.0, 1.7, 2.5}) {
    GridGeometry g{25, 21, 0.0, 0.0, 1.0, -0.6};
    const HazardMask m = random_mask(g, 0.04, 3);
    const HazardMask grown = grow_hazards(m, margin);
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        const Box2 a = g.cell_box(c, r);
        bool near = false;
        for (int rr = 0; rr < g.height && !near; ++rr) {
          for (int cc = 0; cc < g.width && !near; ++cc) {
            if (!m.hazard[g.index(cc, rr)]) continue;
            const Box2 b = g.cell_box(cc, rr);
            const double gx = std::max({0.0, b.min.x - a.max.x, a.min.x - b.max.x});
            const double gy = std::max({0.0, b.min.y - a.max.y, a.min.y - b.max.y});
            near = std::hypot(gx, gy) < margin - 1e-12;
          }
        }
        EXPECT_EQ(grown.hazard[g.index(c, r)], near ? 1 : 0) << margin << " " << c << "," << r;
      }
    }
  }
  const HazardMask m = random_mask(grid(5, 5, 1.0), 0.3, 1);
  EXPECT_EQ(grow_hazards(m, 0.0).hazard, m.hazard);
}

// Grown cells against their definition (landsite/terrain.hpp grow_hazards): a cell is a hazard
// when its square comes closer than the margin to a hazard square, by brute force over every
// pair of cells.
HazardMask grown_by_brute_force(const HazardMask& m, double margin) {
  const GridGeometry& g = m.geometry;
  HazardMask out{g, std::vector<std::uint8_t>(g.cells(), 0)};
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      const Box2 a = g.cell_box(c, r);
      for (int rr = 0; rr < g.height && !out.hazard[g.index(c, r)]; ++rr) {
        for (int cc = 0; cc < g.width; ++cc) {
          if (!m.hazard[g.index(cc, rr)]) continue;
          const Box2 b = g.cell_box(cc, rr);
          const double gx = std::max({0.0, b.min.x - a.max.x, a.min.x - b.max.x});
          const double gy = std::max({0.0, b.min.y - a.max.y, a.min.y - b.max.y});
          if (std::hypot(gx, gy) < margin - 1e-12) {
            out.hazard[g.index(c, r)] = 1;
            break;
          }
        }
      }
    }
  }
  return out;
}

// Scattered cells and solid blocks tall and wide enough that their inner edge cells (with a
// single safe neighbour, on one side) must carry the growth themselves: a boundary test that
// overlooks a neighbour leaves a strip of the margin uncovered.
TEST(Grow, SolidBlocksAndScatteredCellsMatchABruteForceDistanceCheck) {
  std::size_t differing_from_the_mask = 0;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    GridGeometry g{34, 30, 0.0, 0.0, 0.8, seed % 2 ? -0.5 : 0.5};
    HazardMask m = random_mask(g, 0.03, seed);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> col(1, 20), row(1, 16), size(6, 12);
    for (int block = 0; block < 3; ++block) {
      const int c0 = col(rng), r0 = row(rng), w = size(rng), h = size(rng);
      for (int r = r0; r < std::min(g.height, r0 + h); ++r) {
        for (int c = c0; c < std::min(g.width, c0 + w); ++c) m.hazard[g.index(c, r)] = 1;
      }
    }
    for (const double margin : {0.3, 1.3}) {
      const HazardMask grown = grow_hazards(m, margin);
      const HazardMask expected = grown_by_brute_force(m, margin);
      for (int r = 0; r < g.height; ++r) {
        for (int c = 0; c < g.width; ++c) {
          EXPECT_EQ(grown.hazard[g.index(c, r)], expected.hazard[g.index(c, r)])
              << "seed " << seed << " margin " << margin << " cell " << c << "," << r;
        }
      }
      differing_from_the_mask += expected.count() - m.count();
    }
  }
  EXPECT_GT(differing_from_the_mask, 300u);
}

// A staircase of cells: every step is a concave corner that the outward hull may fill, so the
// simplified polygon has fewer vertices than the traced one and still covers every cell.
TEST(Simplify, AStaircaseLosesVerticesAndStaysCovered) {
  const GridGeometry g = grid(16, 16, 0.5, 3.0, -2.0);
  HazardMask m{g, std::vector<std::uint8_t>(g.cells(), 0)};
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c <= r; ++c) m.hazard[g.index(c, r)] = 1;  // row 0 at the top: a staircase
  }
  const auto exact = trace_hazard_cells(m);
  ASSERT_EQ(exact.size(), 1u);
  ASSERT_EQ(exact[0].outer.size(), 34u);  // 31 on the steps, 3 at the straight corners
  for (const double ratio : {0.05, 0.2, 1.0}) {
    const auto simple = simplify_outward(exact, ratio);
    ASSERT_TRUE(simple) << simple.error().message();
    ASSERT_EQ(simple->size(), 1u);
    EXPECT_LT((*simple)[0].outer.size(), exact[0].outer.size()) << "ratio " << ratio;
    EXPECT_GT(total_area(*simple), total_area(exact)) << "ratio " << ratio;
    EXPECT_LE(total_area(*simple), (1.0 + ratio) * total_area(exact) + 1e-9);
    EXPECT_NEAR(uncovered_area(m, *simple), 0.0, 1e-9) << "ratio " << ratio;
    EXPECT_TRUE(bg::is_valid(to_bg((*simple)[0])));
  }
}

TEST(TerrainJson, WritesVertexListsAndPolygonsWithHolesThatReadBack) {
  HazardMask m{grid(5, 5, 1.0), {1, 1, 1, 1, 1,  //
                                 1, 0, 0, 0, 1,  //
                                 1, 1, 1, 1, 1,  //
                                 0, 0, 0, 0, 0,  //
                                 0, 0, 1, 0, 0}};
  ScenarioShapes sc;
  sc.name = "a \"test\"";
  sc.region = {{1.0, 1.0}, {4.0, 4.0}};
  sc.lander.push_back(Shape{{{-0.1, -0.1}, {0.1, -0.1}, {0.0, 0.1}}, {}});
  for (HazardPolygon& p : trace_hazard_cells(m))
    sc.hazards.push_back(Shape{std::move(p.outer), std::move(p.holes)});
  sc.target = Vec2{2.5, 0.1};
  const std::string text = scenario_to_json_text(sc);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["name"], sc.name);
  EXPECT_EQ(j["region"]["max"][0], 4.0);
  ASSERT_EQ(j["hazards"].size(), 2u);
  EXPECT_TRUE(j["hazards"][0].is_array());  // the single cell (lowest first)
  EXPECT_EQ(j["hazards"][0].size(), 4u);
  ASSERT_TRUE(j["hazards"][1].is_object());
  EXPECT_EQ(j["hazards"][1]["outer"].size(), 4u);
  EXPECT_EQ(j["hazards"][1]["holes"].size(), 1u);
  EXPECT_EQ(j["target"][1], 0.1);
  EXPECT_EQ(j["lander"][0].size(), 3u);
  EXPECT_FALSE(j.contains("weights"));

  // Reading the value is reading the text.
  const Expected<LoadedScenario> from_text = parse_scenario(text);
  const Expected<LoadedScenario> from_value = scenario_from_shapes(sc);
  ASSERT_TRUE(from_text) << from_text.error().message();
  ASSERT_TRUE(from_value) << from_value.error().message();
  EXPECT_EQ(scenario_to_json_text(from_value->scenario),
            scenario_to_json_text(from_text->scenario));
  EXPECT_EQ(scenario_to_json_text(convex_pieces(from_value->scenario)),
            scenario_to_json_text(convex_pieces(from_text->scenario)));

  // and refuses what the text would refuse, naming the same item.
  ScenarioShapes bad = sc;
  bad.hazards[1].holes[0][0].x = 1e80;
  const Expected<LoadedScenario> refused = scenario_from_shapes(bad);
  ASSERT_FALSE(refused);
  const Expected<LoadedScenario> refused_text = parse_scenario(scenario_to_json_text(bad));
  ASSERT_FALSE(refused_text);
  EXPECT_EQ(refused.error().message(), refused_text.error().message());
}

}  // namespace
}  // namespace landsite
