// Target generation and the multi-threaded runner: the same seed gives the same targets, and
// the results do not depend on the number of threads.

#include "experiments/trials.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "experiments/paper_run.hpp"
#include "landsite/io.hpp"
#include "support/maps.hpp"

namespace landsite::experiments {
namespace {

using testing::load_paper_map;

TEST(ExperimentsUniformRng, MapsTheTop53BitsOfTheSpecifiedEngine) {
  // The C++ standard fixes the 10000th output of a default-seeded (5489) mt19937_64.
  UniformRng rng(5489);
  for (int i = 0; i < 9999; ++i) rng.next();
  EXPECT_EQ(rng.next(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(ExperimentsUniformRng, StaysInTheHalfOpenUnitInterval) {
  UniformRng rng(7);
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.next();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(ExperimentsUniformTargets, SameSeedSameTargetsInsideTheRegion) {
  const Box2 region{{-3.0, 10.0}, {5.0, 12.0}};
  const auto a = uniform_targets(region, 5000, 42);
  const auto b = uniform_targets(region, 5000, 42);
  const auto c = uniform_targets(region, 5000, 43);
  ASSERT_EQ(a.size(), 5000U);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (Vec2 p : a) {
    ASSERT_GE(p.x, region.min.x);
    ASSERT_LT(p.x, region.max.x);
    ASSERT_GE(p.y, region.min.y);
    ASSERT_LT(p.y, region.max.y);
  }
  // Uniform: each quarter of the box holds about a quarter of the points (fixed seed; the
  // binomial standard deviation is ~31 points, the bound is over 4 of them).
  int quarters[4] = {0, 0, 0, 0};
  for (Vec2 p : a) quarters[(p.x < 1.0 ? 0 : 1) + (p.y < 11.0 ? 0 : 2)] += 1;
  for (int q : quarters) EXPECT_NEAR(q, 1250, 130);
}

TEST(ExperimentsUniformTargets, XThenYFromOneStream) {
  const Box2 region{{0.0, 0.0}, {20.0, 10.0}};
  const auto t = uniform_targets(region, 2, 9);
  UniformRng rng(9);
  const double x0 = 20.0 * rng.next();
  const double y0 = 10.0 * rng.next();
  const double x1 = 20.0 * rng.next();
  EXPECT_EQ(t[0].x, x0);
  EXPECT_EQ(t[0].y, y0);
  EXPECT_EQ(t[1].x, x1);
}

TEST(ExperimentsParseMethodList, AcceptsEveryMethodAndRejectsTheRest) {
  const auto all = parse_method_list("exact,fine,coarse,circle,sweep");
  ASSERT_TRUE(all.has_value());
  EXPECT_EQ(*all, (std::vector<Method>{Method::kExact, Method::kFine, Method::kCoarse,
                                       Method::kCircle, Method::kSweep}));
  const auto spaced = parse_method_list(" fine , coarse");
  ASSERT_TRUE(spaced.has_value());
  EXPECT_EQ(spaced->size(), 2U);
  const auto unknown = parse_method_list("exact,miqp");
  ASSERT_FALSE(unknown.has_value());
  EXPECT_EQ(unknown.error().item, "miqp");
  EXPECT_FALSE(parse_method_list("fine,fine").has_value());
  EXPECT_FALSE(parse_method_list("").has_value());
  EXPECT_FALSE(parse_method_list("exact,").has_value());
}

TEST(ExperimentsParseSeed, WholeNumbersOnly) {
  EXPECT_EQ(*parse_seed("0"), 0U);
  EXPECT_EQ(*parse_seed("18446744073709551615"), 18446744073709551615ULL);
  EXPECT_FALSE(parse_seed("18446744073709551616").has_value());
  EXPECT_FALSE(parse_seed("-1").has_value());
  EXPECT_FALSE(parse_seed("+1").has_value());
  EXPECT_FALSE(parse_seed("1.5").has_value());
  EXPECT_FALSE(parse_seed("").has_value());
  EXPECT_FALSE(parse_seed("12a").has_value());
}

TEST(ExperimentsRunTrials, RejectsNoMethodsAndNoThreads) {
  Scenario s;
  ASSERT_TRUE(load_paper_map(s));
  const std::vector<Method> none;
  EXPECT_FALSE(run_trials(s, {{1, 1}}, none, SolveSettings{}, 1).has_value());
  const Method sweep[] = {Method::kSweep};
  EXPECT_FALSE(run_trials(s, {{1, 1}}, sweep, SolveSettings{}, 0).has_value());
}

void expect_same(const SolveResult& a, const SolveResult& b, std::size_t trial) {
  SCOPED_TRACE("trial " + std::to_string(trial) + " method " + std::string(to_string(a.method)));
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.status, b.status);
  ASSERT_EQ(a.pose.has_value(), b.pose.has_value());
  if (a.pose) {
    EXPECT_EQ(a.pose->t, b.pose->t);
    EXPECT_EQ(a.pose->theta, b.pose->theta);
    EXPECT_EQ(a.offset, b.offset);
    EXPECT_EQ(a.clearance, b.clearance);
  }
  EXPECT_EQ(std::isnan(a.bound), std::isnan(b.bound));
  if (!std::isnan(a.bound)) {
    EXPECT_EQ(a.bound, b.bound);
  }
  ASSERT_EQ(a.counter_count, b.counter_count);
  for (std::size_t c = 0; c < a.counter_count; ++c) {
    EXPECT_STREQ(a.counters[c].name, b.counters[c].name);
    EXPECT_EQ(a.counters[c].value, b.counters[c].value) << a.counters[c].name;
  }
}

TEST(ExperimentsRunTrials, ResultsDoNotDependOnTheNumberOfThreads) {
  Scenario s;
  ASSERT_TRUE(load_paper_map(s));
  // Every method of the method table.
  std::vector<Method> methods;
  for (const MethodInfo& m : kMethods) methods.push_back(m.id);
  SolveSettings settings;
  settings.headings = 36;
  const auto targets = uniform_targets(s.region, 24, 3);
  const auto one = run_trials(s, targets, methods, settings, 1);
  const auto two = run_trials(s, targets, methods, settings, 2);
  const auto five = run_trials(s, targets, methods, settings, 5);
  ASSERT_TRUE(one && two && five);
  ASSERT_EQ(one->results.size(), targets.size() * methods.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    for (std::size_t k = 0; k < methods.size(); ++k) {
      EXPECT_EQ(one->at(i, k).method, methods[k]);
      EXPECT_EQ(one->at(i, k).target, targets[i]);
      expect_same(one->at(i, k), two->at(i, k), i);
      expect_same(one->at(i, k), five->at(i, k), i);
    }
  }
  // And the same as a fresh Planner solving each trial alone: no trial depends on the ones a
  // thread solved before it.
  for (std::size_t i = 0; i < targets.size(); i += 5) {
    Planner fresh(s);
    for (std::size_t k = 0; k < methods.size(); ++k) {
      SolveSettings per = settings;
      per.method = methods[k];
      expect_same(one->at(i, k), fresh.solve(targets[i], per), i);
    }
  }
}

TEST(ExperimentsRunTrials, KeptPlannersGiveTheResultsOfFreshOnes) {
  Scenario s;
  ASSERT_TRUE(load_paper_map(s));
  const std::vector<Method> methods{Method::kExact, Method::kCircle};
  const SolveSettings settings;
  const auto first = uniform_targets(s.region, 6, 8);
  const auto second = uniform_targets(s.region, 6, 9);
  PlannerSet planners(s, 3);
  const auto a = run_trials(planners, first, methods, settings);
  ASSERT_TRUE(a);
  const auto b = run_trials(planners, second, methods, settings);  // the same planners again
  const auto fresh = run_trials(s, second, methods, settings, 1);
  ASSERT_TRUE(b && fresh);
  for (std::size_t i = 0; i < second.size(); ++i) {
    for (std::size_t k = 0; k < methods.size(); ++k) expect_same(b->at(i, k), fresh->at(i, k), i);
  }
  // How many of the three threads get a trial varies from run to run, so the count is checked
  // with one slot: its thread takes every trial and builds one Planner, kept for both runs.
  PlannerSet single(s, 1);
  ASSERT_TRUE(run_trials(single, first, methods, settings));
  EXPECT_EQ(single.built(), 1U);
  ASSERT_TRUE(run_trials(single, second, methods, settings));
  EXPECT_EQ(single.built(), 1U);
  // A slot whose thread gets no trial builds no Planner.
  PlannerSet many(s, 4);
  const auto one = run_trials(many, uniform_targets(s.region, 1, 1), methods, settings);
  ASSERT_TRUE(one);
  EXPECT_EQ(many.built(), 1U);
  const std::vector<Method> no_methods;
  EXPECT_FALSE(run_trials(planners, first, no_methods, settings));
}

TEST(ExperimentsRunTrials, ReportsProgressUpToTheTotal) {
  Scenario s;
  ASSERT_TRUE(load_paper_map(s));
  const Method sweep[] = {Method::kSweep};
  SolveSettings settings;
  settings.headings = 12;
  std::size_t last_done = 0;
  std::size_t last_total = 0;
  bool monotone = true;
  const auto grid = run_trials(s, uniform_targets(s.region, 10, 1), sweep, settings, 2,
                               [&](std::size_t done, std::size_t total) {
                                 monotone &= done >= last_done;
                                 last_done = done;
                                 last_total = total;
                               });
  ASSERT_TRUE(grid.has_value());
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last_done, 10U);
  EXPECT_EQ(last_total, 10U);
}

}  // namespace
}  // namespace landsite::experiments
