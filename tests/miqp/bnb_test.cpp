// Alg. 3 (branch_and_bound.hpp) against brute force: with an unlimited budget the branch and
// bound is exact for the MIQP at a reference angle, so on small instances (H <= 2, K <= 4) it
// must equal the enumeration of every leaf (one direction per pair), each leaf a node QP built
// from the Eigen matrices of Eq. 13 (a second path to the same problem). On a tiny instance
// every binary assignment that satisfies Eq. 10d is enumerated too.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "miqp/branch_and_bound.hpp"
#include "miqp/formulation.hpp"
#include "qp_instances.hpp"
#include "support/alloc_counter.hpp"
#include "support/miqp_scenarios.hpp"

namespace landsite {
namespace {

using test::all_hazards;
using test::options_for;

constexpr double kTol = 1e-10;

BnbSettings exact_settings() {
  BnbSettings b;
  b.iteration_factor = kInf;
  b.tol = kTol;
  return b;
}

// The node QP of a binary assignment, read off the matrices of Eq. 13: row i of Eq. 10c is
// l_i <= A_i,pose . x + sum_j A_i,j eps_j <= u_i with the binaries fixed.
test::OwnedQp node_from_matrices(const MiqpMatrices& m, const MiqpInstance& inst,
                                 const std::vector<int>& eps) {
  test::OwnedQp qp;
  qp.weights = {m.q.coeff(0, 0), m.q.coeff(1, 1)};
  qp.target = {-m.c(0) / qp.weights.x, -m.c(1) / qp.weights.y};
  qp.lo_box = {m.l(0), m.l(1), m.l(2)};
  qp.hi_box = {m.u(0), m.u(1), m.u(2)};
  qp.tol = kTol;
  const auto rows = static_cast<Eigen::Index>(inst.rows.size());
  for (Eigen::Index i = 3; i < 3 + rows; ++i) {
    Vec3 a;
    double shift = 0.0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(m.a, i); it; ++it) {
      if (it.col() == 0) a.x = it.value();
      if (it.col() == 1) a.y = it.value();
      if (it.col() == 2) a.t = it.value();
      if (it.col() >= 3) shift += it.value() * eps[static_cast<std::size_t>(it.col() - 3)];
    }
    qp.add(a, m.l(i) - shift, m.u(i) - shift);
  }
  return qp;
}

double solve_assignment(const MiqpMatrices& m, const MiqpInstance& inst,
                        const std::vector<int>& eps) {
  const test::OwnedQp qp = node_from_matrices(m, inst, eps);
  const QpSolution s = solve_node_qp(qp.view(), {qp.target.x, qp.target.y, 0.0}, {});
  EXPECT_NE(s.status, QpStatus::kIterationLimit);
  return s.status == QpStatus::kOptimal ? s.cost : kInf;
}

// min over every leaf: one active binary per pair.
double enumerate_leaves(const MiqpInstance& inst, long& leaves) {
  const MiqpMatrices m = assemble_matrices(inst);
  const std::size_t pairs = inst.pairs.size();
  std::vector<std::uint32_t> choice(pairs, 0);
  std::vector<int> eps(inst.binaries.size(), 0);
  double best = kInf;
  leaves = 0;
  for (;;) {
    std::fill(eps.begin(), eps.end(), 0);
    for (std::size_t p = 0; p < pairs; ++p) eps[inst.pairs[p].binary_begin + choice[p]] = 1;
    best = std::min(best, solve_assignment(m, inst, eps));
    ++leaves;
    std::size_t p = 0;
    for (; p < pairs; ++p) {
      if (++choice[p] < inst.pairs[p].binary_end - inst.pairs[p].binary_begin) break;
      choice[p] = 0;
    }
    if (p == pairs) break;
  }
  return best;
}

long leaf_count(const MiqpInstance& inst) {
  long n = 1;
  for (const MiqpPair& p : inst.pairs) n *= p.binary_end - p.binary_begin;
  return n;
}

TEST(BranchAndBound, UnlimitedBudgetEqualsLeafEnumeration) {
  std::mt19937 rng(1234);
  int compared = 0;
  int feasible = 0;
  for (int trial = 0; trial < 400 && compared < 120; ++trial) {
    const int pieces = 1 + trial % 2;
    const int hazards = 1 + (trial / 2) % 4;
    const SearchSet set = (trial / 8) % 2 == 0 ? SearchSet::kCoarse : SearchSet::kFine;
    const Scenario s = test::small_scenario(rng, pieces, hazards, set == SearchSet::kFine ? 4 : 6);
    const MiqpGeometry g = preprocess(s);
    FormulationOptions o = options_for(s, set, std::uniform_real_distribution<>(0, 6.28)(rng));
    o.vertex_form = (trial / 16) % 2 == 1;
    o.complete_axes = (trial / 32) % 3 == 2;
    MiqpInstance inst;
    build_instance(g, o, all_hazards(s), inst);
    if (leaf_count(inst) > 4000) continue;
    BranchAndBound bnb;
    const BnbResult r = bnb.run(inst, exact_settings());
    long leaves = 0;
    const double brute = enumerate_leaves(inst, leaves);
    EXPECT_TRUE(r.exhausted);
    EXPECT_EQ(r.qp_limits, 0);
    ASSERT_EQ(r.found, std::isfinite(brute)) << "trial " << trial;
    if (r.found) {
      EXPECT_NEAR(r.cost, brute, 1e-9 * (1.0 + brute)) << "trial " << trial;
      ++feasible;
    }
    ++compared;
  }
  EXPECT_GE(compared, 100);
  EXPECT_GE(feasible, 80);
}

TEST(BranchAndBound, EveryAssignmentOnATinyInstance) {
  // All 2^8 assignments of H = 1, K = 2, coarse that satisfy Eq. 10d. The tree only holds one
  // active binary per pair; more active binaries only add rows once the eps = 0 rows cannot
  // bite (a big D over a small map), and then the tree's optimum is the MIQP's.
  std::mt19937 rng(77);
  int equal = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Scenario s = test::small_scenario(rng, 1, 2, 5);
    const MiqpGeometry g = preprocess(s);
    FormulationOptions o = options_for(s, SearchSet::kCoarse, 0.3 * trial);
    const bool big_d = trial % 2 == 0;
    if (big_d) o.big_m = o.upper_bound = 1000.0;
    MiqpInstance inst;
    build_instance(g, o, all_hazards(s), inst);
    ASSERT_EQ(inst.binaries.size(), 8u);
    const MiqpMatrices m = assemble_matrices(inst);
    double full = kInf;
    std::vector<int> eps(8);
    for (int mask = 0; mask < 256; ++mask) {
      for (int b = 0; b < 8; ++b) eps[static_cast<std::size_t>(b)] = (mask >> b) & 1;
      if ((mask & 0x0F) == 0 || (mask & 0xF0) == 0) continue;  // Eq. 10d
      full = std::min(full, solve_assignment(m, inst, eps));
    }
    BranchAndBound bnb;
    const BnbResult r = bnb.run(inst, exact_settings());
    const double tree = r.found ? r.cost : kInf;
    EXPECT_LE(full, tree + 1e-9 * (1.0 + tree));  // the tree's leaves are assignments too
    if (big_d) {
      EXPECT_NEAR(full, tree, 1e-9 * (1.0 + full)) << "trial " << trial;
      ++equal;
    }
  }
  EXPECT_EQ(equal, 15);
}

TEST(BranchAndBound, LimitedBudgetNeverBeatsTheExhaustiveSearch) {
  std::mt19937 rng(4321);
  for (int trial = 0; trial < 60; ++trial) {
    const Scenario s = test::small_scenario(rng, 2, 4, 5);
    const MiqpGeometry g = preprocess(s);
    MiqpInstance inst;
    build_instance(g, options_for(s, SearchSet::kFine, 0.5 * trial), all_hazards(s), inst);
    BranchAndBound bnb;
    const BnbResult full = bnb.run(inst, exact_settings());
    BnbSettings limited;
    limited.tol = kTol;
    const BnbResult r = bnb.run(inst, limited);  // Lambda = 20 x depth, zeta = 1/2
    EXPECT_LE(static_cast<double>(r.nodes), 20.0 * r.depth + 1.0);
    if (r.found) {
      ASSERT_TRUE(full.found);
      EXPECT_GE(r.cost, full.cost - 1e-9 * (1.0 + full.cost));
    }
    // The same budget twice gives the same answer (no state leaks between runs).
    const BnbResult again = bnb.run(inst, limited);
    EXPECT_EQ(again.found, r.found);
    EXPECT_EQ(again.nodes, r.nodes);
    if (r.found) {
      EXPECT_EQ(again.cost, r.cost);
    }
  }
}

TEST(BranchAndBound, NoHazardsMeansTheRootIsTheLeaf) {
  Scenario s;
  s.region = {{0, 0}, {10, 10}};
  s.target = Vec2{3.0, 4.0};
  s.lander = {test::polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})};
  const MiqpGeometry g = preprocess(s);
  MiqpInstance inst;
  build_instance(g, options_for(s, SearchSet::kFine, 0.0), {}, inst);
  BranchAndBound bnb;
  const BnbResult r = bnb.run(inst, BnbSettings{});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.depth, 0);
  EXPECT_EQ(r.nodes, 1);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_EQ(r.z, (Vec3{3.0, 4.0, 0.0}));
}

TEST(BranchAndBound, WarmRunAllocatesNothing) {
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  const std::vector<std::uint32_t> hazards = all_hazards(s);
  MiqpInstance inst;
  build_instance(g, options_for(s, SearchSet::kFine, 0.0), hazards, inst);
  BranchAndBound bnb;
  const BnbResult first = bnb.run(inst, BnbSettings{});
  // A second target, same sizes: the workspaces of the instance and the tree are reused.
  FormulationOptions o = options_for(s, SearchSet::kFine, 2.0);
  o.target = {12.0, 6.5};
  const long before_build = test::allocation_count();
  build_instance(g, o, hazards, inst);
  EXPECT_EQ(test::allocation_count(), before_build);
  const long before = test::allocation_count();
  const BnbResult second = bnb.run(inst, BnbSettings{});
  EXPECT_EQ(test::allocation_count(), before);
  EXPECT_GT(first.nodes, 0);
  EXPECT_GT(second.nodes, 0);
}

TEST(NodeQp, SolveAllocatesNothing) {
  test::QpGenerator gen(1);
  const test::KnownQp k = gen.vertex_case(30);
  const QpView view = k.qp.view();
  const long before = test::allocation_count();
  const QpSolution sol = solve_node_qp(view, {0.0, 0.0, 0.0}, {});
  EXPECT_EQ(test::allocation_count(), before);
  EXPECT_EQ(sol.status, QpStatus::kOptimal);
}

}  // namespace
}  // namespace landsite
