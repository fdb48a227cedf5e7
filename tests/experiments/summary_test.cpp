// Summary statistics against values computed by hand.

#include "experiments/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace landsite::experiments {
namespace {

TEST(ExperimentsQuantile, LinearInterpolationBetweenClosestRanks) {
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.5), 2.5);    // h = 1.5
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.95), 3.85);  // h = 2.85: 3 + 0.85 (4 - 3)
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 1.0), 4.0);
  const std::vector<double> one{7.0};
  EXPECT_DOUBLE_EQ(quantile_sorted(one, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(quantile_sorted(std::vector<double>{}, 0.5)));
}

TEST(ExperimentsDescribe, HandComputedSample) {
  const std::vector<double> v{3.0, 1.0, 4.0, 1.0, 5.0};
  const Stats s = describe(v);
  EXPECT_EQ(s.count, 5U);
  EXPECT_DOUBLE_EQ(s.mean, 2.8);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);  // sorted 1 1 3 4 5, h = 3.8
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
}

TEST(ExperimentsDescribe, EmptySampleIsAllNaN) {
  const Stats s = describe(std::vector<double>{});
  EXPECT_EQ(s.count, 0U);
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_TRUE(std::isnan(s.median));
  EXPECT_TRUE(std::isnan(s.p95));
  EXPECT_TRUE(std::isnan(s.min));
  EXPECT_TRUE(std::isnan(s.max));
}

// A result with a pose at offset_pct (D_sr = 20, so offset = offset_pct / 5).
SolveResult with_pose(Method m, Status st, double offset_pct, double time_ms) {
  SolveResult r;
  r.method = m;
  r.status = st;
  r.pose = Pose2{{0.0, 0.0}, 0.0};
  r.offset_pct = offset_pct;
  r.offset = offset_pct / 5.0;
  r.time_ms = time_ms;
  return r;
}

SolveResult without_pose(Method m, Status st, double time_ms) {
  SolveResult r;
  r.method = m;
  r.status = st;
  r.time_ms = time_ms;
  return r;
}

// Four trials, three methods, every number chosen so that the summary can be worked out by hand.
TrialGrid hand_grid() {
  TrialGrid g;
  g.targets = {{1, 1}, {2, 2}, {3, 3}, {4, 4}};
  g.methods = {Method::kExact, Method::kFine, Method::kCoarse};
  using S = Status;
  const Method x = Method::kExact, f = Method::kFine, c = Method::kCoarse;
  g.results = {// trial 0: everyone lands; fine at the optimum, coarse 1.0 farther.
               with_pose(x, S::kOptimal, 1.0, 4.0), with_pose(f, S::kFeasible, 1.0, 10.0),
               with_pose(c, S::kFeasible, 2.0, 8.0),
               // trial 1: fine 1.0 above the optimum, coarse gives up where a pose exists.
               with_pose(x, S::kOptimal, 2.0, 4.0), with_pose(f, S::kFeasible, 3.0, 20.0),
               without_pose(c, S::kNoSolution, 10.0),
               // trial 2: nobody can land, and exact proves it.
               without_pose(x, S::kInfeasible, 4.0), without_pose(f, S::kNoSolution, 5.0),
               without_pose(c, S::kNoSolution, 5.0),
               // trial 3: fine and coarse tie, 0.5 above the optimum.
               with_pose(x, S::kOptimal, 0.0, 4.0), with_pose(f, S::kFeasible, 0.5, 30.0),
               with_pose(c, S::kFeasible, 0.5, 20.0)};
  for (SolveResult& r : g.results) r.bound = r.status == S::kOptimal ? r.offset : r.bound;
  return g;
}

TEST(ExperimentsSummarize, PerMethodCountsAndStatistics) {
  const Summary s = summarize(hand_grid(), 20.0, 1e-4);
  ASSERT_EQ(s.methods.size(), 3U);
  const MethodSummary& fine = s.methods[1];
  EXPECT_EQ(fine.method, Method::kFine);
  EXPECT_EQ(fine.trials, 4U);
  EXPECT_EQ(fine.with_pose, 3U);
  EXPECT_EQ(fine.optimal, 0U);
  EXPECT_EQ(fine.no_solution, 1U);
  EXPECT_EQ(fine.infeasible, 0U);
  EXPECT_DOUBLE_EQ(fine.offset_pct.mean, 1.5);  // (1 + 3 + 0.5) / 3
  EXPECT_DOUBLE_EQ(fine.offset_pct.median, 1.0);
  EXPECT_DOUBLE_EQ(fine.offset_pct.max, 3.0);
  EXPECT_DOUBLE_EQ(fine.time_ms.mean, 16.25);   // (10 + 20 + 5 + 30) / 4
  EXPECT_DOUBLE_EQ(fine.time_ms.median, 15.0);  // sorted 5 10 20 30
  EXPECT_DOUBLE_EQ(fine.time_ms.p95, 28.5);     // h = 2.85: 20 + 0.85 x 10

  const MethodSummary& coarse = s.methods[2];
  EXPECT_EQ(coarse.with_pose, 2U);
  EXPECT_EQ(coarse.no_solution, 2U);
  EXPECT_DOUBLE_EQ(coarse.offset_pct.mean, 1.25);

  const MethodSummary& exact = s.methods[0];
  EXPECT_EQ(exact.optimal, 3U);
  EXPECT_EQ(exact.infeasible, 1U);
  EXPECT_EQ(exact.no_solution, 0U);
}

TEST(ExperimentsSummarize, PairedDifferencesLikeFig10) {
  const Summary s = summarize(hand_grid(), 20.0, 1e-4);
  ASSERT_EQ(s.paired.size(), 1U);  // exact is compared through the gaps, not paired
  const PairedSummary& p = s.paired[0];
  EXPECT_EQ(p.a, Method::kFine);
  EXPECT_EQ(p.b, Method::kCoarse);
  EXPECT_EQ(p.both, 2U);  // trials 0 and 3
  EXPECT_EQ(p.only_a, 1U);
  EXPECT_EQ(p.only_b, 0U);
  EXPECT_EQ(p.a_closer, 1U);
  EXPECT_EQ(p.b_closer, 0U);
  EXPECT_EQ(p.ties, 1U);
  EXPECT_DOUBLE_EQ(p.offset_diff_pct.mean, -0.5);  // (-1 + 0) / 2
  EXPECT_DOUBLE_EQ(p.offset_diff_pct.min, -1.0);
  EXPECT_DOUBLE_EQ(p.offset_diff_pct.max, 0.0);
  // 100 (10 / 8 - 1) = 25 and 100 (30 / 20 - 1) = 50.
  EXPECT_DOUBLE_EQ(p.time_increase_pct.mean, 37.5);
  EXPECT_DOUBLE_EQ(p.time_increase_pct.min, 25.0);
  EXPECT_DOUBLE_EQ(p.time_increase_pct.max, 50.0);
}

TEST(ExperimentsSummarize, GapsToTheCertifiedOptimum) {
  const Summary s = summarize(hand_grid(), 20.0, 1e-4);
  ASSERT_EQ(s.gaps.size(), 2U);
  const GapSummary& fine = s.gaps[0];
  EXPECT_EQ(fine.method, Method::kFine);
  EXPECT_EQ(fine.certified, 3U);
  EXPECT_EQ(fine.compared, 3U);
  EXPECT_EQ(fine.at_optimum, 1U);
  EXPECT_EQ(fine.missed, 0U);
  EXPECT_EQ(fine.proven_none, 1U);
  EXPECT_EQ(fine.below_bound, 0U);
  EXPECT_DOUBLE_EQ(fine.gap_pct.mean, 0.5);  // (0 + 1 + 0.5) / 3
  EXPECT_DOUBLE_EQ(fine.gap_pct.max, 1.0);

  const GapSummary& coarse = s.gaps[1];
  EXPECT_EQ(coarse.compared, 2U);
  EXPECT_EQ(coarse.missed, 1U);                 // trial 1
  EXPECT_DOUBLE_EQ(coarse.gap_pct.mean, 0.75);  // (1 + 0.5) / 2
}

TEST(ExperimentsSummarize, APoseBelowTheProvenBoundIsFlagged) {
  TrialGrid g;
  g.targets = {{0, 0}};
  g.methods = {Method::kExact, Method::kFine};
  SolveResult x = with_pose(Method::kExact, Status::kOptimal, 2.0, 1.0);
  x.bound = 0.35;  // units: 1.75% of D_sr = 20
  g.results = {x, with_pose(Method::kFine, Status::kFeasible, 1.0, 1.0)};
  const Summary s = summarize(g, 20.0, 1e-4);
  ASSERT_EQ(s.gaps.size(), 1U);
  EXPECT_EQ(s.gaps[0].below_bound, 1U);
  EXPECT_DOUBLE_EQ(s.gaps[0].gap_pct.mean, -1.0);
}

TEST(ExperimentsSummarize, NoExactNoGaps) {
  TrialGrid g = hand_grid();
  // Keep fine and coarse only.
  TrialGrid h;
  h.targets = g.targets;
  h.methods = {Method::kFine, Method::kCoarse};
  for (std::size_t i = 0; i < g.targets.size(); ++i) {
    h.results.push_back(g.at(i, 1));
    h.results.push_back(g.at(i, 2));
  }
  const Summary s = summarize(h, 20.0, 1e-4);
  EXPECT_TRUE(s.gaps.empty());
  ASSERT_EQ(s.paired.size(), 1U);
  EXPECT_EQ(s.paired[0].both, 2U);
}

}  // namespace
}  // namespace landsite::experiments
