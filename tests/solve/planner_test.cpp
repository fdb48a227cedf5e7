// The Planner's option layer (docs/design.md "The option layer"): ranked alternatives for every
// method, the margin for every method, one deadline, and no allocation in a warm exact solve.

#include <gtest/gtest.h>

#include "landsite/landsite.hpp"
#include "support/alloc_counter.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

// Independent of the Planner's own check: every pose is safe by verify, and every F keeps the
// separation from every other.
void expect_ranked_and_separated(const Scenario& s, const SolveResult& r, double separation) {
  ASSERT_TRUE(r.pose.has_value());
  std::vector<Pose2> poses{*r.pose};
  for (const Alternative& a : r.alternatives) {
    const VerifyReport v = verify(s, a.pose);
    EXPECT_TRUE(v.safe && v.in_region);
    EXPECT_NEAR(a.clearance, v.clearance, 1e-12);
    EXPECT_NEAR(a.offset, weighted_offset(s.weights, a.pose.t, r.target), 1e-9);
    poses.push_back(a.pose);
  }
  // Ranked: listed by increasing offset (FORMATS.md "Alternatives").
  for (std::size_t k = 1; k < r.alternatives.size(); ++k) {
    EXPECT_LE(r.alternatives[k - 1].offset, r.alternatives[k].offset) << k;
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (std::size_t j = i + 1; j < poses.size(); ++j) {
      EXPECT_GE(norm(poses[i].t - poses[j].t), separation - s.tolerance()) << i << " " << j;
    }
  }
}

class PlannerEveryMethod : public ::testing::TestWithParam<Method> {};

// The MIQP's coarse search set finds the third keep-out-separated pose on the paper map only
// with more budget than its retries give (docs/FORMATS.md "Alternatives"): two are asked there.
std::size_t alternatives_reached(Method m) { return m == Method::kCoarse ? 2 : 3; }

TEST_P(PlannerEveryMethod, VerifiedSeparatedAlternatives) {
  const Scenario s = testing::load_example("paper_map");
  ASSERT_FALSE(s.lander.empty());
  Planner planner(s);
  SolveSettings settings;
  settings.method = GetParam();
  settings.alternatives = 3;
  const SolveResult r = planner.solve(*s.target, settings);
  ASSERT_GE(r.alternatives.size(), alternatives_reached(GetParam())) << to_string(GetParam());
  expect_ranked_and_separated(s, r, 2.0 * s.lander_radius());
  // With a separation given, that one.
  settings.separation = 3.0;
  const SolveResult wide = planner.solve(*s.target, settings);
  ASSERT_GE(wide.alternatives.size(), alternatives_reached(GetParam()) - 1)
      << to_string(GetParam());
  expect_ranked_and_separated(s, wide, 3.0);
}

TEST_P(PlannerEveryMethod, MarginKeepsEveryPieceThatFarFromEveryHazard) {
  const Scenario s = testing::load_example("paper_map");
  Planner planner(s);
  SolveSettings settings;
  settings.method = GetParam();
  settings.margin = 0.1;
  const SolveResult r = planner.solve(*s.target, settings);
  ASSERT_TRUE(r.pose.has_value()) << to_string(GetParam());
  EXPECT_EQ(r.counter("margin"), 0.1);
  // The true clearance against the original hazards is at least the margin.
  EXPECT_GE(verify(s, *r.pose).clearance, 0.1 - 1e-9) << to_string(GetParam());
}

TEST_P(PlannerEveryMethod, AnExpiredDeadlineAnswersHonestly) {
  const Scenario s = testing::load_example("paper_map");
  Planner planner(s);
  SolveSettings settings;
  settings.method = GetParam();
  settings.time_limit_s = 1e-9;
  const SolveResult r = planner.solve(*s.target, settings);
  EXPECT_TRUE(method_info(GetParam()).statuses.contains(r.status));
  // No proof can come out of a search that was stopped.
  if (r.time_limit_reached) {
    EXPECT_NE(r.status, Status::kInfeasible);
    if (GetParam() == Method::kExact) {
      EXPECT_NE(r.status, Status::kOptimal);
    }
  }
  if (r.pose) {
    EXPECT_TRUE(verify(s, *r.pose).safe);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, PlannerEveryMethod,
                         ::testing::Values(Method::kSweep, Method::kExact, Method::kFine,
                                           Method::kCoarse, Method::kCircle),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(Planner, EveryMethodOfTheTableIsTested) {
  EXPECT_EQ(kMethods.size(), 5u) << "add the new method to PlannerEveryMethod";
}

TEST(Planner, WarmExactSolveDoesNotAllocate) {
  const Scenario s = testing::load_example("paper_map");
  Planner planner(s);
  const SolveSettings settings;  // exact
  const Vec2 target{7.3, 11.9};
  const SolveResult first = planner.solve(target, settings);
  ASSERT_EQ(first.status, Status::kOptimal);
  const long before = test::allocation_count();
  const SolveResult second = planner.solve(target, settings);
  EXPECT_EQ(test::allocation_count(), before);
  ASSERT_TRUE(second.pose.has_value());
  EXPECT_EQ(second.pose->t, first.pose->t);
  EXPECT_EQ(second.offset, first.offset);
}

TEST(Planner, ScanningEveryHazardGivesTheSameAnswers) {
  const Scenario s = testing::random_map(3, 80, 20.0);
  Planner indexed(s);
  Planner scanning(s, PlannerOptions{.scan_every_hazard = true});
  for (const MethodInfo& m : kMethods) {
    SolveSettings settings;
    settings.method = m.id;
    const SolveResult a = indexed.solve(*s.target, settings);
    const SolveResult b = scanning.solve(*s.target, settings);
    ASSERT_EQ(a.status, b.status) << m.name;
    ASSERT_EQ(a.pose.has_value(), b.pose.has_value()) << m.name;
    if (a.pose) {
      EXPECT_EQ(a.pose->t, b.pose->t) << m.name;
    }
  }
}

}  // namespace
}  // namespace landsite
