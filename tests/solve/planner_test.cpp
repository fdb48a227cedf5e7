// The Planner's option layer (docs/design.md "The option layer"): ranked alternatives for every
// method, the margin for every method, one deadline, and no allocation in a warm exact solve.

#include <gtest/gtest.h>

#include <cmath>

#include "landsite/landsite.hpp"
#include "solve/reference_planner.hpp"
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

TEST_P(PlannerEveryMethod, VerifiedSeparatedAlternatives) {
  const Scenario s = testing::load_example("paper_map");
  ASSERT_FALSE(s.lander.empty());
  Planner planner(s);
  SolveSettings settings;
  settings.method = GetParam();
  settings.alternatives = 3;
  const SolveResult r = planner.solve(*s.target, settings);
  ASSERT_EQ(r.alternatives.size(), 3u) << to_string(GetParam());
  expect_ranked_and_separated(s, r, 2.0 * s.lander_radius());
  // With a separation given, that one.
  settings.separation = 3.0;
  const SolveResult wide = planner.solve(*s.target, settings);
  ASSERT_EQ(wide.alternatives.size(), 3u) << to_string(GetParam());
  expect_ranked_and_separated(s, wide, 3.0);
}

// The coarse search set's branch and bound reaches no leaf in the third round on the paper map
// (docs/miqp.md "Never an unsafe answer"): that round is the exact repair at the reference
// headings, counted in the record; the method's own answer is still the branch and bound's.
TEST(Planner, CoarseAlternativeBeyondTheBudgetIsRepairedAndCounted) {
  const Scenario s = testing::load_example("paper_map");
  Planner planner(s);
  SolveSettings settings;
  settings.method = Method::kCoarse;
  const SolveResult alone = planner.solve(*s.target, settings);
  ASSERT_TRUE(alone.pose.has_value());
  EXPECT_FALSE(alone.counter("reference_repair").has_value());
  EXPECT_FALSE(alone.counter("alternatives_repaired").has_value());
  settings.alternatives = 3;
  const SolveResult r = planner.solve(*s.target, settings);
  ASSERT_EQ(r.alternatives.size(), 3u);
  EXPECT_GE(r.counter("alternatives_repaired").value_or(0.0), 1.0);
  // The answer itself is unchanged by asking for alternatives.
  EXPECT_EQ(r.pose->t.x, alone.pose->t.x);
  EXPECT_EQ(r.pose->t.y, alone.pose->t.y);
  for (const Alternative& a : r.alternatives) EXPECT_TRUE(verify(s, a.pose).safe);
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
                         [](const auto& p) { return std::string(to_string(p.param)); });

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

// Each method's solver is built on the first solve with that method (Planner::Impl::prepare):
// a planner that ran every other method first, plain, with a margin and with error bounds,
// answers each method exactly as a planner that never ran another.
TEST(Planner, EachMethodAnswersAsIfItRanAlone) {
  const Scenario s = testing::load_example("paper_map");
  const std::vector<Vec2> targets{*s.target, {7.3, 11.9}, {14.0, 4.5}};
  ErrorBounds bounds;
  bounds.dispersion = {0.15, 0.05, 0.4};
  bounds.heading_error_rad = 0.02;
  const auto settings_for = [&](Method m, int variant) {
    SolveSettings settings;
    settings.method = m;
    if (m == Method::kSweep) settings.headings = 36;
    if (m == Method::kFine || m == Method::kCoarse) {
      settings.miqp = MiqpSettings{};
      settings.miqp->reference_angles = 2;
    }
    if (variant == 1) settings.margin = 0.1;
    if (variant == 2) settings.error_bounds = bounds;
    return settings;
  };
  for (int variant = 0; variant < 3; ++variant) {
    Planner shared(s);
    for (const MethodInfo& m : kMethods) {
      Planner alone(s);
      // The MIQP methods are the slowest: one target each.
      const bool miqp = m.id == Method::kFine || m.id == Method::kCoarse;
      for (const Vec2 t : miqp ? std::vector<Vec2>{targets.front()} : targets) {
        const SolveSettings settings = settings_for(m.id, variant);
        const SolveResult a = alone.solve(t, settings);
        const SolveResult b = shared.solve(t, settings);
        ASSERT_EQ(a.status, b.status) << m.name << " variant " << variant;
        // Every target of the paper map has a safe pose nearby, so nothing is compared vacuously.
        ASSERT_TRUE(a.pose.has_value() && b.pose.has_value()) << m.name << " variant " << variant;
        EXPECT_EQ(a.pose->t, b.pose->t) << m.name << " variant " << variant;
        EXPECT_EQ(a.pose->theta, b.pose->theta) << m.name << " variant " << variant;
        EXPECT_EQ(a.offset, b.offset) << m.name << " variant " << variant;
        // NaN where the method proves no bound.
        EXPECT_TRUE(a.bound == b.bound || (std::isnan(a.bound) && std::isnan(b.bound)))
            << m.name << " variant " << variant << ": " << a.bound << " " << b.bound;
      }
    }
  }
}

TEST(Planner, ScanningEveryHazardGivesTheSameAnswers) {
  const Scenario s = testing::random_map(3, 80, 20.0);
  Planner indexed(s);
  Planner scanning = make_scanning_planner(s);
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
