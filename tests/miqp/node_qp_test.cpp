// The node QP solver on instances whose answer is known by construction, the tie-break toward
// theta = 0, honest infeasibility verdicts, warm starts and degenerate cases.

#include "miqp/node_qp.hpp"

#include <gtest/gtest.h>

#include "qp_instances.hpp"

namespace landsite {
namespace {

using test::KnownQp;
using test::OwnedQp;
using test::QpGenerator;

void expect_near3(Vec3 got, Vec3 want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.t, want.t, tol);
}

QpSolution cold(const OwnedQp& qp) {
  return solve_node_qp(qp.view(), Vec3{qp.target.x, qp.target.y, 0.0}, QpWorkingSet{});
}

TEST(NodeQp, UnconstrainedOptimumIsTheTargetWithThetaZero) {
  OwnedQp qp;
  qp.target = {7.0, 3.0};
  const QpSolution s = solve_node_qp(qp.view(), {1.0, 19.0, 0.25}, {});
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  expect_near3(s.z, {7.0, 3.0, 0.0}, 1e-12);
  EXPECT_EQ(s.cost, 0.0);
}

TEST(NodeQp, TargetOutsideTheBoxGoesToTheNearestBoxPoint) {
  OwnedQp qp;
  qp.weights = {1.0, 4.0};
  qp.target = {-3.0, 25.0};
  const QpSolution s = cold(qp);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  expect_near3(s.z, {0.0, 20.0, 0.0}, 1e-12);
  EXPECT_NEAR(s.cost, 0.5 * (9.0 + 4.0 * 25.0), 1e-12);
}

TEST(NodeQp, OneRowWithThetaIsAbsorbedByTheta) {
  // x + 0.5 theta >= 10.1 with L = (10, 5): theta = 0.2 keeps F at L (f is flat in theta, and
  // 0.2 is the feasible theta nearest 0 there).
  OwnedQp qp;
  qp.target = {10.0, 5.0};
  qp.add({1.0, 0.0, 0.5}, 10.1, kInf);
  const QpSolution s = cold(qp);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  expect_near3(s.z, {10.0, 5.0, 0.2}, 1e-12);
  EXPECT_NEAR(s.cost, 0.0, 1e-20);
}

TEST(NodeQp, ThetaBoundForcesATranslation) {
  // x + 0.5 theta >= 11 needs theta = 2 at L, beyond the bound 0.3: theta = 0.3, x = 10.85.
  OwnedQp qp;
  qp.target = {10.0, 5.0};
  qp.add({1.0, 0.0, 0.5}, 11.0, kInf);
  const QpSolution s = cold(qp);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  expect_near3(s.z, {10.85, 5.0, 0.3}, 1e-12);
}

TEST(NodeQp, RowWithoutThetaKeepsThetaAtZero) {
  OwnedQp qp;
  qp.target = {10.0, 5.0};
  qp.add({0.6, 0.8, 0.0}, 0.6 * 10.0 + 0.8 * 5.0 + 1.0, kInf);
  const QpSolution s = solve_node_qp(qp.view(), {10.0, 5.0, -0.2}, {});
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  expect_near3(s.z, {10.6, 5.8, 0.0}, 1e-12);
}

TEST(NodeQp, VertexOptimaKnownByConstruction) {
  QpGenerator gen(42);
  for (int trial = 0; trial < 400; ++trial) {
    const KnownQp k = gen.vertex_case(gen.integer(0, 40));
    const QpSolution s = cold(k.qp);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << "trial " << trial;
    expect_near3(s.z, k.optimum, 1e-8);
    EXPECT_LE(max_violation(k.qp.view(), s.z), 1e-9);
  }
}

TEST(NodeQp, TieBreakTowardSmallestAbsTheta) {
  QpGenerator gen(7);
  const double intervals[][2] = {{-0.2, 0.25}, {0.05, 0.2}, {-0.28, -0.1}, {0.0, 0.1}, {-0.1, 0.0}};
  for (int trial = 0; trial < 300; ++trial) {
    const auto& iv = intervals[trial % 5];
    const KnownQp k = gen.theta_interval_case(trial % 3, iv[0], iv[1], gen.integer(0, 20));
    // Start at a theta far from the answer: the tie-break must still move it.
    const QpSolution s = solve_node_qp(k.qp.view(), {1.0, 1.0, 0.29}, {});
    ASSERT_EQ(s.status, QpStatus::kOptimal) << "trial " << trial;
    expect_near3(s.z, k.optimum, 1e-8);
  }
}

TEST(NodeQp, FarkasInfeasibleInstancesAreInfeasible) {
  QpGenerator gen(3);
  for (int trial = 0; trial < 300; ++trial) {
    const OwnedQp qp = gen.farkas_case(gen.uniform(1e-3, 1.0), gen.integer(0, 20));
    const QpSolution s = cold(qp);
    EXPECT_EQ(s.status, QpStatus::kInfeasible) << "trial " << trial;
  }
}

TEST(NodeQp, EmptyRowAndParallelContradictionsAreInfeasible) {
  OwnedQp qp;
  qp.target = {5.0, 5.0};
  qp.add({1.0, 0.0, 0.0}, 6.0, 5.0);  // lo > hi
  EXPECT_EQ(cold(qp).status, QpStatus::kInfeasible);

  OwnedQp par;
  par.target = {5.0, 5.0};
  par.add({0.6, 0.8, 0.3}, 7.0, kInf);
  par.add({-0.6, -0.8, -0.3}, -6.9, kInf);  // 0.6x + 0.8y + 0.3t <= 6.9
  EXPECT_EQ(cold(par).status, QpStatus::kInfeasible);

  OwnedQp outside;  // needs x >= 21 inside the box x <= 20 (theta cannot make up 1)
  outside.target = {5.0, 5.0};
  outside.add({1.0, 0.0, 0.5}, 21.0, kInf);
  EXPECT_EQ(cold(outside).status, QpStatus::kInfeasible);
}

TEST(NodeQp, ThinSliverIsFoundFeasible) {
  // Two nearly opposite rows leave a sliver 1e-6 wide: feasible, and the answer lies in it.
  OwnedQp qp;
  qp.target = {2.0, 2.0};
  qp.add({0.6, 0.8, 0.2}, 10.0, kInf);
  qp.add({-0.6, -0.8, -0.2}, -10.0 - 1e-6, kInf);
  const QpSolution s = cold(qp);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  const double v = 0.6 * s.z.x + 0.8 * s.z.y + 0.2 * s.z.t;
  EXPECT_GE(v, 10.0 - 1e-9);
  EXPECT_LE(v, 10.0 + 1e-6 + 1e-9);
}

TEST(NodeQp, DegenerateVertexWithManyActiveRows) {
  // The vertex case plus exact duplicates and scaled copies of every row: each active
  // constraint appears three times, so nine constraints are active at the optimum.
  QpGenerator gen(11);
  for (int trial = 0; trial < 200; ++trial) {
    KnownQp k = gen.vertex_case(5);
    const std::vector<std::uint32_t> original = k.qp.rows;
    for (std::uint32_t r : original) {
      const Vec3 a = k.qp.a[r];
      const double lo = k.qp.lo[r];
      const double hi = k.qp.hi[r];
      k.qp.add(a, lo, hi);
      k.qp.add(a * 2.0, 2.0 * lo, 2.0 * hi);
    }
    const QpSolution s = cold(k.qp);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << "trial " << trial;
    expect_near3(s.z, k.optimum, 1e-8);
  }
}

TEST(NodeQp, WarmStartGivesTheSameAnswer) {
  QpGenerator gen(5);
  for (int trial = 0; trial < 200; ++trial) {
    const KnownQp k = gen.vertex_case(gen.integer(0, 30));
    const QpSolution a = cold(k.qp);
    ASSERT_EQ(a.status, QpStatus::kOptimal);
    // From the optimum and its working set: nothing to do.
    const QpSolution b = solve_node_qp(k.qp.view(), a.z, a.working);
    ASSERT_EQ(b.status, QpStatus::kOptimal);
    expect_near3(b.z, k.optimum, 1e-8);
    // From a random point with a stale working set (its entries are not active there).
    const Vec3 z0{gen.uniform(0.0, 20.0), gen.uniform(0.0, 20.0), gen.uniform(-0.3, 0.3)};
    const QpSolution c = solve_node_qp(k.qp.view(), z0, a.working);
    ASSERT_EQ(c.status, QpStatus::kOptimal);
    expect_near3(c.z, k.optimum, 1e-8);
  }
}

TEST(NodeQp, ChildWarmStartedFromParentEqualsColdSolve) {
  // The branch and bound's use: solve a node, add one row that its solution violates, solve the
  // child from the parent's solution and working set.
  QpGenerator gen(13);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    OwnedQp qp = gen.random_case(gen.integer(2, 25), true);
    const QpSolution parent = cold(qp);
    if (parent.status != QpStatus::kOptimal) continue;
    const Vec3 a = gen.random_row(1.0);
    qp.add(a, dot(a, parent.z) + gen.uniform(0.01, 1.0), kInf);
    const QpSolution child = solve_node_qp(qp.view(), parent.z, parent.working);
    const QpSolution fresh = cold(qp);
    ASSERT_EQ(child.status, fresh.status) << "trial " << trial;
    if (fresh.status != QpStatus::kOptimal) continue;
    expect_near3(child.z, fresh.z, 1e-7);
    EXPECT_NEAR(child.cost, fresh.cost, 1e-8 * (1.0 + fresh.cost));
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(NodeQp, FarFromTheOriginIsTheSameProblemShifted) {
  QpGenerator gen(17);
  for (int trial = 0; trial < 100; ++trial) {
    const KnownQp k = gen.vertex_case(10);
    OwnedQp far = k.qp;
    const Vec2 shift{1e6, -2e6};
    far.target = far.target + shift;
    far.lo_box = {far.lo_box.x + shift.x, far.lo_box.y + shift.y, far.lo_box.t};
    far.hi_box = {far.hi_box.x + shift.x, far.hi_box.y + shift.y, far.hi_box.t};
    for (std::size_t i = 0; i < far.a.size(); ++i) {
      const double d = far.a[i].x * shift.x + far.a[i].y * shift.y;
      far.lo[i] += d;
      far.hi[i] += d;
    }
    far.tol = 1e-8;  // the caller scales the tolerance with the coordinates
    const QpSolution s = cold(far);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << "trial " << trial;
    expect_near3(s.z, {k.optimum.x + shift.x, k.optimum.y + shift.y, k.optimum.t}, 1e-6);
  }
}

TEST(NodeQp, NearlyZeroMultiplierDoesNotCycle) {
  // A real root node (data/cycling_root_qp.txt): a multiplier of -1e-11 on a near-degenerate
  // pair once made drop and re-add alternate until the iteration guard. It must end optimal, in
  // a handful of iterations, at a feasible point that no nearby point of lower cost beats.
  const test::SavedQp saved = test::load_saved_qp("cycling_root_qp.txt");
  ASSERT_TRUE(saved.ok);
  const QpSolution s = solve_node_qp(saved.qp.view(), saved.z_warm, {});
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  EXPECT_LT(s.iterations, 20);
  EXPECT_LE(max_violation(saved.qp.view(), s.z), 1e-9);
  EXPECT_NEAR(s.cost, 1.68928, 1e-5);
}

TEST(NodeQp, ThetaRangeAroundPlusMinusPi) {
  // The solver does not care where the attitude range lies: theta in [pi - 0.2, pi + 0.2] with
  // the tie-break toward the smallest |theta| picks the lower end.
  OwnedQp qp;
  qp.target = {4.0, 4.0};
  qp.lo_box.t = kPi - 0.2;
  qp.hi_box.t = kPi + 0.2;
  const QpSolution s = cold(qp);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  expect_near3(s.z, {4.0, 4.0, kPi - 0.2}, 1e-12);
  qp.lo_box.t = -kPi - 0.2;
  qp.hi_box.t = -kPi + 0.2;
  const QpSolution t = cold(qp);
  expect_near3(t.z, {4.0, 4.0, -kPi + 0.2}, 1e-12);
}

}  // namespace
}  // namespace landsite
