// The node QP solver against an independent solver: CGAL's exact QP solver (Gmpzf arithmetic)
// on random instances, fixed seeds. CGAL is included in this file only (compile time).
//
// f alone leaves theta undetermined, so the comparison is in two parts: the optimal value of f,
// (x, y) and the feasibility verdict against the plain QP; theta against CGAL's solution of the
// QP with a tiny theta^2 term, whose solution tends to the one nearest theta = 0 among the
// minimisers of f (the tie-break) as the term vanishes.

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "miqp/node_qp.hpp"
#include "qp_instances.hpp"

namespace landsite {
namespace {

using test::OwnedQp;
using test::QpGenerator;
using Program = CGAL::Quadratic_program<double>;
using Exact = CGAL::Gmpzf;

struct CgalAnswer {
  bool feasible = false;
  Vec3 z;
  double objective = 0.0;  // 1/2 qx (x - Lx)^2 + 1/2 qy (y - Ly)^2 (+ reg/2 theta^2)
};

CgalAnswer solve_with_cgal(const OwnedQp& qp, double theta_reg) {
  Program p(CGAL::LARGER, false, 0.0, false, 0.0);
  // Variables 0, 1, 2 = x, y, theta; CGAL minimises z' D z + c' z + c0 and set_d takes 2D.
  p.set_d(0, 0, qp.weights.x);
  p.set_d(1, 1, qp.weights.y);
  if (theta_reg > 0.0) p.set_d(2, 2, theta_reg);
  p.set_c(0, -qp.weights.x * qp.target.x);
  p.set_c(1, -qp.weights.y * qp.target.y);
  p.set_c0(0.5 *
           (qp.weights.x * qp.target.x * qp.target.x + qp.weights.y * qp.target.y * qp.target.y));
  const double lo[3] = {qp.lo_box.x, qp.lo_box.y, qp.lo_box.t};
  const double hi[3] = {qp.hi_box.x, qp.hi_box.y, qp.hi_box.t};
  for (int j = 0; j < 3; ++j) {
    p.set_l(j, true, lo[j]);
    p.set_u(j, true, hi[j]);
  }
  int row = 0;
  for (std::uint32_t i : qp.rows) {
    const Vec3 a = qp.a[i];
    for (int side = 0; side < 2; ++side) {
      const double bound = side == 0 ? qp.lo[i] : qp.hi[i];
      if (!std::isfinite(bound)) continue;
      p.set_a(0, row, a.x);
      p.set_a(1, row, a.y);
      p.set_a(2, row, a.t);
      p.set_b(row, bound);
      p.set_r(row, side == 0 ? CGAL::LARGER : CGAL::SMALLER);
      ++row;
    }
  }
  // Bland's pricing: the Farkas instances are degenerate, and the default strategy can cycle.
  CGAL::Quadratic_program_options options;
  options.set_pricing_strategy(CGAL::QP_BLAND);
  const CGAL::Quadratic_program_solution<Exact> s =
      CGAL::solve_quadratic_program(p, Exact(), options);
  CgalAnswer out;
  EXPECT_FALSE(s.is_unbounded());  // the box bounds every variable
  if (s.is_infeasible()) return out;
  out.feasible = true;
  out.objective = CGAL::to_double(s.objective_value());
  auto it = s.variable_values_begin();
  out.z.x = CGAL::to_double(*it++);
  out.z.y = CGAL::to_double(*it++);
  out.z.t = CGAL::to_double(*it);
  return out;
}

void cross_check(const OwnedQp& qp, int trial, int& feasible_count, int& infeasible_count) {
  const QpSolution ours =
      solve_node_qp(qp.view(), Vec3{qp.target.x, qp.target.y, 0.0}, QpWorkingSet{});
  ASSERT_NE(ours.status, QpStatus::kIterationLimit) << "trial " << trial;
  const CgalAnswer plain = solve_with_cgal(qp, 0.0);
  ASSERT_EQ(ours.status == QpStatus::kOptimal, plain.feasible) << "trial " << trial;
  if (!plain.feasible) {
    ++infeasible_count;
    return;
  }
  ++feasible_count;
  EXPECT_NEAR(ours.cost, plain.objective, 1e-9 * (1.0 + plain.objective)) << "trial " << trial;
  EXPECT_NEAR(ours.z.x, plain.z.x, 1e-5) << "trial " << trial;
  EXPECT_NEAR(ours.z.y, plain.z.y, 1e-5) << "trial " << trial;
  EXPECT_LE(max_violation(qp.view(), ours.z), 1e-9) << "trial " << trial;
  // The tie-break: a vanishing theta^2 term (1e-9 of the smaller weight).
  const double reg = 1e-9 * std::min(qp.weights.x, qp.weights.y);
  const CgalAnswer tie = solve_with_cgal(qp, reg);
  ASSERT_TRUE(tie.feasible);
  EXPECT_NEAR(ours.z.t, tie.z.t, 1e-4) << "trial " << trial;
}

TEST(NodeQpVsCgal, RandomFeasibleInstances) {
  QpGenerator gen(2024);
  int feasible = 0;
  int infeasible = 0;
  for (int trial = 0; trial < 250; ++trial) {
    cross_check(gen.random_case(gen.integer(1, 30), true), trial, feasible, infeasible);
  }
  EXPECT_EQ(infeasible, 0);  // built around a feasible point
  EXPECT_EQ(feasible, 250);
}

TEST(NodeQpVsCgal, RandomInstancesOfEitherVerdict) {
  QpGenerator gen(99);
  int feasible = 0;
  int infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    cross_check(gen.random_case(gen.integer(2, 30), false), trial, feasible, infeasible);
  }
  // Both verdicts occur, so that both are compared.
  EXPECT_GT(feasible, 30);
  EXPECT_GT(infeasible, 30);
}

TEST(NodeQpVsCgal, FarkasSliversEitherSide) {
  // Margins of either sign around the Farkas certificate: infeasible for margin > 0, a thin
  // sliver (or, through the box and the extra rows, still infeasible) for margin < 0.
  QpGenerator gen(5150);
  int feasible = 0;
  int infeasible = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double margin = (trial % 2 == 0 ? 1.0 : -1.0) * gen.uniform(1e-4, 0.5);
    cross_check(gen.farkas_case(margin, gen.integer(0, 10)), trial, feasible, infeasible);
  }
  EXPECT_GT(feasible, 10);
  EXPECT_GT(infeasible, 100);
}

TEST(NodeQpVsCgal, TheSavedCyclingInstance) {
  const test::SavedQp saved = test::load_saved_qp("cycling_root_qp.txt");
  ASSERT_TRUE(saved.ok);
  int feasible = 0;
  int infeasible = 0;
  cross_check(saved.qp, 0, feasible, infeasible);
  EXPECT_EQ(feasible, 1);
}

TEST(NodeQpVsCgal, KnownOptimaAgreeToo) {
  QpGenerator gen(31337);
  int feasible = 0;
  int infeasible = 0;
  for (int trial = 0; trial < 100; ++trial) {
    cross_check(gen.vertex_case(gen.integer(0, 20)).qp, trial, feasible, infeasible);
    cross_check(
        gen.theta_interval_case(trial % 3, -0.1 + 0.002 * trial, 0.15 + 0.001 * trial, 5).qp, trial,
        feasible, infeasible);
  }
  EXPECT_EQ(feasible, 200);
}

}  // namespace
}  // namespace landsite
