// Alg. 1 and Alg. 2 (formulation.hpp): preprocessing values, sizes as the paper states them,
// the meaning of a row (the intent of Eq. 2 / Eq. 8), the linearisation of Eq. 15, the
// orderings, and the Eigen matrices of Eq. 13 against the compressed rows.

#include "miqp/formulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "landsite/verify.hpp"
#include "support/miqp_scenarios.hpp"

namespace landsite {
namespace {

using test::all_hazards;
using test::options_for;
using test::polygon;

TEST(Preprocess, CentroidsAndSupportValues) {
  Scenario s;
  s.region = {{0, 0}, {10, 10}};
  s.lander = {polygon({{0, 0}, {2, 0}, {0, 1}})};
  s.hazards = {polygon({{0, 0}, {3, 0}, {0, 3}}), polygon({{4, 4}, {6, 4}, {6, 6}, {4, 6}})};
  const MiqpGeometry g = preprocess(s);
  // Lander triangle: vertex average (2/3, 1/3); extents about it along +/- f1, f2.
  EXPECT_NEAR(g.pieces[0].centroid.x, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(g.pieces[0].centroid.y, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(g.pieces[0].extent_pos.x, 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(g.pieces[0].extent_pos.y, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(g.pieces[0].extent_neg.x, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(g.pieces[0].extent_neg.y, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(g.pieces[0].radius_about_f, 2.0, 1e-15);
  // Hazard triangle: centroid (1, 1); rho along its normals (0,-1), (1,1)/sqrt2, (-1,0).
  const HazardGeometry& t = g.hazards[0];
  EXPECT_NEAR(t.centroid.x, 1.0, 1e-15);
  EXPECT_NEAR(t.centroid.y, 1.0, 1e-15);
  ASSERT_EQ(t.normals.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec2 n = t.normals[i];
    const double want = (n.x > 0.5 && n.y > 0.5) ? 1.0 / std::sqrt(2.0) : 1.0;
    EXPECT_NEAR(t.rho_fine[i], want, 1e-15);
  }
  // Coarse: +s1 (3 - 1), +s2 (3 - 1), -s1 (1), -s2 (1).
  EXPECT_NEAR(t.rho_coarse[0], 2.0, 1e-15);
  EXPECT_NEAR(t.rho_coarse[1], 2.0, 1e-15);
  EXPECT_NEAR(t.rho_coarse[2], 1.0, 1e-15);
  EXPECT_NEAR(t.rho_coarse[3], 1.0, 1e-15);
  for (double rho : g.hazards[1].rho_fine) EXPECT_NEAR(rho, 1.0, 1e-15);
}

TEST(BuildInstance, SizesAsThePaperStatesThem) {
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  const auto hz = all_hazards(s);
  const std::size_t h = s.lander.size();
  const std::size_t k = s.hazards.size();
  std::size_t k_q = 0;
  for (const ConvexPolygon& p : s.hazards) k_q += p.size();
  MiqpInstance inst;

  build_instance(g, options_for(s, SearchSet::kCoarse, 0.0), hz, inst);
  EXPECT_EQ(inst.binaries.size(), 4 * h * k);  // "coarse: 4 H K binaries"
  EXPECT_EQ(inst.rows.size(), 4 * h * k);
  EXPECT_EQ(inst.pairs.size(), h * k);
  MiqpMatrices m = assemble_matrices(inst);
  EXPECT_EQ(m.variables(), static_cast<Eigen::Index>(3 + 4 * h * k));
  EXPECT_EQ(m.constraints(), static_cast<Eigen::Index>(3 + 4 * h * k + h * k));

  build_instance(g, options_for(s, SearchSet::kFine, 0.0), hz, inst);
  EXPECT_EQ(inst.binaries.size(), h * k_q);  // n = 3 + H K_q
  m = assemble_matrices(inst);
  EXPECT_EQ(m.variables(), static_cast<Eigen::Index>(3 + h * k_q));
  EXPECT_EQ(m.constraints(), static_cast<Eigen::Index>(3 + h * k_q + h * k));

  FormulationOptions vf = options_for(s, SearchSet::kFine, 0.0);
  vf.vertex_form = true;
  build_instance(g, vf, hz, inst);
  std::size_t lander_vertices = 0;
  for (const ConvexPolygon& p : s.lander) lander_vertices += p.size();
  EXPECT_EQ(inst.binaries.size(), h * k_q);
  EXPECT_EQ(inst.rows.size(), lander_vertices * k_q);

  FormulationOptions ca = options_for(s, SearchSet::kCoarse, 0.0);
  ca.complete_axes = true;
  build_instance(g, ca, hz, inst);
  EXPECT_EQ(inst.binaries.size(), 4 * h * k + lander_vertices * k);
}

// The lander term n . p_alpha of a row (its value at theta_F/R = 0 minus n . F): the bound is
// l = support - n . p_alpha - D.
double lander_term(const MiqpRow& row, const MiqpInstance& inst) {
  return inst.binaries[row.binary].support - inst.big_m - row.l;
}

TEST(BuildInstance, PaperFormRowIsTheBoxExtentOppositeToN) {
  // The intent of Eq. 2 / Eq. 8: with eps = 1 and theta_F/R = 0 the row says that the piece's
  // F-frame bounding box, placed at (F, theta_R), lies beyond the hazard's support line along
  // n. Checked against the placed box corners for every direction and reference angle.
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  const auto hz = all_hazards(s);
  MiqpInstance inst;
  int printed_wrong = 0;
  for (int j = 0; j < 18; ++j) {
    const double theta_ref = 2.0 * kPi * j / 18.0;
    build_instance(g, options_for(s, SearchSet::kFine, theta_ref), hz, inst);
    for (const MiqpRow& row : inst.rows) {
      const MiqpBinary& bin = inst.binaries[row.binary];
      const PieceGeometry& piece = g.pieces[inst.pairs[bin.pair].piece];
      const Vec2 lo = piece.centroid - piece.extent_neg;
      const Vec2 hi = piece.centroid + piece.extent_pos;
      double min_corner = kInf;
      for (Vec2 c : {lo, hi, Vec2{lo.x, hi.y}, Vec2{hi.x, lo.y}}) {
        min_corner = std::min(min_corner, dot(bin.n, rotate(c, theta_ref)));
      }
      EXPECT_NEAR(lander_term(row, inst), min_corner, 1e-12);
      // The printed Alg. 2 line 13: p = r_C - [rho_1, rho_2] for every n.
      const Vec2 printed = piece.centroid - piece.extent_pos;
      if (dot(bin.n, rotate(printed, theta_ref)) > min_corner + 1e-9) ++printed_wrong;
    }
  }
  // The print overstates the clearance for many directions (the reason for the departure).
  EXPECT_GT(printed_wrong, 1000);
}

TEST(BuildInstance, VertexFormIsExactSatAlongNAtTheReferenceHeading) {
  // Every active row of a binary holds at theta_F/R = 0 exactly when the placed piece lies
  // beyond the hazard's support line along n.
  std::mt19937 rng(8);
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  const auto hz = all_hazards(s);
  MiqpInstance inst;
  std::uniform_real_distribution<> u(0.0, 20.0);
  for (int j = 0; j < 6; ++j) {
    const double theta_ref = 2.0 * kPi * j / 6.0 + 0.1;
    FormulationOptions o = options_for(s, SearchSet::kFine, theta_ref);
    o.vertex_form = true;
    build_instance(g, o, hz, inst);
    for (int trial = 0; trial < 50; ++trial) {
      const Vec2 f{u(rng), u(rng)};
      for (const MiqpBinary& bin : inst.binaries) {
        bool rows_hold = true;
        for (std::uint32_t r = bin.row_begin; r < bin.row_end; ++r) {
          const MiqpRow& row = inst.rows[r];
          const double v = row.a.x * f.x + row.a.y * f.y - inst.big_m;
          if (v < row.l) rows_hold = false;
        }
        const ConvexPolygon& piece = s.lander[inst.pairs[bin.pair].piece];
        double min_placed = kInf;
        for (Vec2 v : piece.vertices()) {
          min_placed = std::min(min_placed, dot(bin.n, f + rotate(v, theta_ref)));
        }
        const bool separated = min_placed >= bin.support;
        if (std::abs(min_placed - bin.support) > 1e-9) {
          EXPECT_EQ(rows_hold, separated);
        }
      }
    }
  }
}

TEST(BuildInstance, LinearisationMatchesTheTrueRotationToSecondOrder) {
  // Eq. 15: n . (p_alpha + p_theta theta) = n . R(theta_R - theta) p + O(theta^2): the heading
  // of a solution is theta_R/S - theta_F/R.
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  const auto hz = all_hazards(s);
  MiqpInstance inst;
  FormulationOptions o = options_for(s, SearchSet::kFine, 1.1);
  o.vertex_form = true;
  build_instance(g, o, hz, inst);
  for (double theta : {1e-3, -1e-3, 1e-2}) {
    for (const MiqpRow& row : inst.rows) {
      const MiqpBinary& bin = inst.binaries[row.binary];
      const Vec2 v = g.pieces[inst.pairs[bin.pair].piece].vertices[row.vertex];
      const double linear = (bin.support - inst.big_m - row.l) + row.a.t * theta;
      const double exact = dot(bin.n, rotate(v, inst.heading(theta)));
      EXPECT_NEAR(linear, exact, norm(v) * theta * theta);
    }
  }
  EXPECT_DOUBLE_EQ(inst.heading(0.1), 1.1 - 0.1);
}

TEST(BuildInstance, OrderingsFollowAlgorithm2) {
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  MiqpInstance inst;
  build_instance(g, options_for(s, SearchSet::kFine, 0.7), all_hazards(s), inst);
  ASSERT_EQ(inst.levels.size(), inst.pairs.size());
  for (std::size_t d = 0; d < inst.pairs.size(); ++d) {
    const MiqpPair& p = inst.pairs[inst.levels[d]];
    EXPECT_NEAR(p.big_gamma, norm(*s.target - g.hazards[p.hazard].centroid), 1e-12);
    if (d > 0) {
      EXPECT_GE(inst.pairs[inst.levels[d - 1]].big_gamma, p.big_gamma);
    }
    for (std::uint32_t i = p.binary_begin + 1; i < p.binary_end; ++i) {
      EXPECT_GE(inst.binaries[inst.lateral[i - 1]].gamma, inst.binaries[inst.lateral[i]].gamma);
    }
  }
  // The first level is the hazard farthest from L.
  double far = 0.0;
  for (const HazardGeometry& h : g.hazards) far = std::max(far, norm(*s.target - h.centroid));
  EXPECT_NEAR(inst.pairs[inst.levels[0]].big_gamma, far, 1e-12);
}

TEST(AssembleMatrices, AgreeWithTheCompressedRows) {
  std::mt19937 rng(21);
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  MiqpInstance inst;
  for (SearchSet set : {SearchSet::kCoarse, SearchSet::kFine}) {
    for (bool vertex : {false, true}) {
      FormulationOptions o = options_for(s, set, 0.35);
      o.vertex_form = vertex;
      build_instance(g, o, all_hazards(s), inst);
      const MiqpMatrices m = assemble_matrices(inst);
      std::uniform_real_distribution<> u(-1.0, 1.0);
      Eigen::VectorXd z(m.variables());
      for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = i < 3 ? 10.0 * u(rng) : u(rng) > 0.0;
      const Eigen::VectorXd az = m.a * z;
      EXPECT_EQ(az(0), z(0));
      EXPECT_EQ(az(1), z(1));
      EXPECT_EQ(az(2), z(2));
      for (std::size_t r = 0; r < inst.rows.size(); ++r) {
        const MiqpRow& row = inst.rows[r];
        const auto i = static_cast<Eigen::Index>(3 + r);
        const double want = row.a.x * z(0) + row.a.y * z(1) + row.a.t * z(2) -
                            inst.big_m * z(3 + static_cast<Eigen::Index>(row.binary));
        EXPECT_NEAR(az(i), want, 1e-12);
        EXPECT_EQ(m.l(i), row.l);
        EXPECT_EQ(m.u(i), row.u);
      }
      for (std::size_t p = 0; p < inst.pairs.size(); ++p) {
        const auto i = static_cast<Eigen::Index>(3 + inst.rows.size() + p);
        double sum = 0.0;
        for (std::uint32_t b = inst.pairs[p].binary_begin; b < inst.pairs[p].binary_end; ++b) {
          sum += z(3 + static_cast<Eigen::Index>(b));
        }
        EXPECT_EQ(az(i), sum);
        EXPECT_EQ(m.l(i), 1.0);
        EXPECT_EQ(m.u(i), inst.pairs[p].binary_end - inst.pairs[p].binary_begin);
      }
      // Objective: 1/2 z'Qz + c'z + constant = 1/2 weighted offset^2.
      const double v = 0.5 * z.dot(m.q * z) + m.c.dot(z) + m.objective_constant;
      const Vec2 f{z(0), z(1)};
      const double off = weighted_offset(s.weights, f, *s.target);
      EXPECT_NEAR(v, 0.5 * off * off, 1e-11);
    }
  }
}

TEST(BuildInstance, InactiveUpperBoundBitesNearTheFarCorner) {
  // With eps = 0, Eq. 10c still bounds a row above by D_sr; for a diagonal direction n . F
  // exceeds D_sr near the region's far corner (documented in docs/miqp.md).
  Scenario s;
  s.region = {{0, 0}, {20, 20}};
  s.target = Vec2{19.5, 19.5};
  s.lander = {polygon({{-0.4, -0.4}, {0.4, -0.4}, {0.4, 0.4}, {-0.4, 0.4}})};
  s.hazards = {polygon({{2, 2}, {3, 1}, {4, 2}, {3, 3}})};  // normals along the diagonals
  const MiqpGeometry g = preprocess(s);
  MiqpInstance inst;
  build_instance(g, options_for(s, SearchSet::kFine, 0.0), all_hazards(s), inst);
  bool bites = false;
  for (const MiqpRow& row : inst.rows) {
    const double v = row.a.x * 19.5 + row.a.y * 19.5;  // eps = 0, theta = 0
    if (v > row.u) bites = true;
  }
  EXPECT_TRUE(bites);
}

}  // namespace
}  // namespace landsite
