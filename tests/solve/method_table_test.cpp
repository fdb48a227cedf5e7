// The method table (landsite/methods.hpp) and the option table (landsite/options.hpp): every
// row names a method the Planner solves, and an option a method does not honour is refused.

#include <gtest/gtest.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "landsite/landsite.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

TEST(MethodTable, EveryRowParsesBackToItsMethod) {
  std::set<std::string_view> names;
  for (const MethodInfo& m : kMethods) {
    EXPECT_EQ(parse_method(m.name), m.id);
    EXPECT_EQ(to_string(m.id), m.name);
    EXPECT_EQ(&method_info(m.id), &m);
    EXPECT_FALSE(m.summary.empty()) << m.name;
    EXPECT_TRUE(names.insert(m.name).second) << "duplicate name " << m.name;
    // Every method honours what the Planner applies to all of them.
    for (SolveOption o : {SolveOption::kTimeLimit, SolveOption::kMargin, SolveOption::kAlternatives,
                          SolveOption::kSeparation}) {
      EXPECT_TRUE(m.options.contains(o)) << m.name;
    }
  }
  EXPECT_FALSE(parse_method("Exact").has_value());
  EXPECT_FALSE(parse_method("").has_value());
  EXPECT_EQ(method_names(), "sweep, exact, fine, coarse, circle");
}

TEST(MethodTable, RanksOrderTheCertifiedOptimumFirst) {
  std::set<int> ranks;
  for (const MethodInfo& m : kMethods) ranks.insert(m.rank);
  EXPECT_EQ(ranks.size(), kMethods.size());
  EXPECT_EQ(method_info(Method::kExact).rank, 0);
}

// Every row is a solver: the Planner answers it on the paper map with a status the row lists,
// and a pose that passes verify.
TEST(MethodTable, EveryMethodSolvesWithAStatusItsRowLists) {
  const Scenario s = testing::load_example("paper_map");
  ASSERT_FALSE(s.lander.empty());
  Planner planner(s);
  for (const MethodInfo& m : kMethods) {
    SolveSettings settings;
    settings.method = m.id;
    const SolveResult r = planner.solve(*s.target, settings);
    EXPECT_EQ(r.method, m.id);
    EXPECT_TRUE(m.statuses.contains(r.status)) << m.name << ": " << to_string(r.status);
    ASSERT_TRUE(r.pose.has_value()) << m.name;
    const VerifyReport v = verify(s, *r.pose);
    EXPECT_TRUE(v.safe && v.in_region) << m.name;
    EXPECT_FALSE(r.time_limit_reached) << m.name;
  }
}

TEST(OptionTable, NamesAreUniqueAndFoundByName) {
  std::set<std::string_view> names;
  for (const OptionInfo& o : solve_options()) {
    EXPECT_TRUE(names.insert(o.name).second) << o.name;
    EXPECT_EQ(find_solve_option(o.name), &o);
    EXPECT_FALSE(o.help.empty()) << o.name;
  }
  EXPECT_EQ(find_solve_option("method"), nullptr);
  EXPECT_EQ(find_solve_option("--margin"), nullptr);
}

TEST(OptionTable, ParsesValuesAsTheCommandLineDoes) {
  SolveSettings s;
  EXPECT_TRUE(find_solve_option("time-limit")->set(s, "0.25"));
  EXPECT_EQ(s.time_limit_s, 0.25);
  EXPECT_TRUE(find_solve_option("headings")->set(s, "72"));
  EXPECT_EQ(s.headings, 72);
  EXPECT_TRUE(find_solve_option("axes")->set(s, "complete"));
  ASSERT_TRUE(s.miqp.has_value());
  EXPECT_TRUE(s.miqp->complete_axes);
  EXPECT_TRUE(find_solve_option("prune")->set(s, "true"));
  EXPECT_TRUE(s.miqp->prune);
  EXPECT_TRUE(find_solve_option("margin")->set(s, "0.1"));
  EXPECT_EQ(s.margin, 0.1);
}

TEST(OptionTable, BadValuesNameTheOption) {
  SolveSettings s;
  const struct {
    const char* name;
    const char* value;
  } bad[] = {{"time-limit", "-1"},      {"time-limit", "0"},        {"time-limit", "nan"},
             {"time-limit", "soon"},    {"headings", "0"},          {"headings", "2.5"},
             {"headings", "many"},      {"tolerance", "-1e-6"},     {"margin", "-0.1"},
             {"margin", "inf"},         {"alternatives", "-1"},     {"zeta", "1.5"},
             {"axes", "diagonal"},      {"constraint-form", "row"}, {"prune", "maybe"},
             {"footprint-radius", "0"}, {"separation", "-2"}};
  for (const auto& b : bad) {
    const auto set = find_solve_option(b.name)->set(s, b.value);
    ASSERT_FALSE(set.has_value()) << b.name << " " << b.value;
    EXPECT_EQ(set.error().code, ErrorCode::kUsage);
    EXPECT_EQ(set.error().item, std::string("--") + b.name);
  }
  // Nothing was stored by a refused value.
  EXPECT_EQ(options_set(s).contains(SolveOption::kTimeLimit), false);
  EXPECT_FALSE(s.headings.has_value());
}

// The number reader of every front end (the option table, the command line's points and
// poses): a field is a finite decimal, a leading '+' and spaces around it allowed.
TEST(OptionTable, NumberListsAcceptEveryFieldOrNone) {
  const std::optional<std::vector<double>> read = parse_numbers(" 1.5, +2 ,-3e2,0");
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(*read, (std::vector<double>{1.5, 2.0, -300.0, 0.0}));
  EXPECT_EQ(parse_numbers("7"), (std::vector<double>{7.0}));
  for (const char* bad : {"", " ", "1,", ",1", "1,,2", "1;2", "1,two", "1,inf", "nan", "1e999",
                          "0x10", "1 2", "++1", "1,2 ,+"}) {
    EXPECT_FALSE(parse_numbers(bad).has_value()) << "'" << bad << "'";
  }
  EXPECT_EQ(parse_number(" +0.25 "), 0.25);
  EXPECT_FALSE(parse_number("0.25m").has_value());
}

TEST(CheckSettings, AnOptionTheMethodIgnoresIsAUsageErrorNamingBoth) {
  struct Case {
    Method method;
    const char* option;
    const char* value;
  };
  const Case refused[] = {
      {Method::kCircle, "headings", "10"},       {Method::kExact, "headings", "10"},
      {Method::kExact, "footprint-radius", "1"}, {Method::kSweep, "reference-angles", "4"},
      {Method::kFine, "tolerance", "1e-3"},      {Method::kCircle, "prune", "true"}};
  for (const Case& c : refused) {
    SolveSettings s;
    s.method = c.method;
    ASSERT_TRUE(find_solve_option(c.option)->set(s, c.value));
    const auto checked = check_settings(s);
    ASSERT_FALSE(checked.has_value()) << c.option;
    EXPECT_EQ(checked.error().code, ErrorCode::kUsage);
    EXPECT_NE(checked.error().detail.find(std::string(to_string(c.method))), std::string::npos)
        << checked.error().message();
  }
  // Each method accepts the options of its own row.
  for (const MethodInfo& m : kMethods) {
    for (const OptionInfo& o : solve_options()) {
      // The landing-error options depend on each other: LandingErrorOptions below.
      if (!m.options.contains(o.group) || o.group == SolveOption::kLandingErrors) continue;
      SolveSettings s;
      s.method = m.id;
      const std::string value = o.is_flag()                                        ? "true"
                                : o.name == "axes" || o.name == "constraint-form"  ? "paper"
                                : o.name == "alternatives" || o.name == "headings" ? "2"
                                : o.name == "zeta"                                 ? "0.5"
                                                                                   : "1";
      ASSERT_TRUE(o.set(s, value)) << o.name;
      if (o.name == "separation") s.alternatives = 1;
      EXPECT_TRUE(check_settings(s)) << m.name << " --" << o.name;
    }
  }
}

TEST(OptionTable, LandingErrorOptions) {
  SolveSettings s;
  EXPECT_TRUE(find_solve_option("dispersion")->set(s, "0.3,0.2,30"));
  EXPECT_TRUE(find_solve_option("heading-error")->set(s, "4"));
  ASSERT_TRUE(s.error_bounds.has_value());
  EXPECT_EQ(s.error_bounds->dispersion.a, 0.3);
  EXPECT_EQ(s.error_bounds->dispersion.b, 0.2);
  EXPECT_NEAR(s.error_bounds->dispersion.angle_rad, kPi / 6.0, 1e-15);
  EXPECT_NEAR(s.error_bounds->heading_error_rad, 4.0 * kPi / 180.0, 1e-15);
  // Every method honours them (the Planner solves the conservative scenario for all).
  for (const MethodInfo& m : kMethods) {
    s.method = m.id;
    EXPECT_TRUE(check_settings(s)) << m.name;
  }
  const struct {
    const char* name;
    const char* value;
  } bad[] = {{"dispersion", "0.3"},         {"dispersion", "1,2,3,4"},
             {"dispersion", "-1,1"},        {"dispersion", "nan,1"},
             {"dispersion", "1,,2"},        {"heading-error", "180"},
             {"heading-error", "-1"},       {"sigma", "0.1"},
             {"sigma", "0.1,0.1,1"},        {"sigma", "0.1,-0.1"},
             {"sigma-heading", "200"},      {"min-safe-probability", "1"},
             {"min-safe-probability", "0"}, {"min-safe-probability", "nan"}};
  for (const auto& b : bad) {
    SolveSettings t;
    const auto set = find_solve_option(b.name)->set(t, b.value);
    ASSERT_FALSE(set.has_value()) << b.name << " " << b.value;
    EXPECT_EQ(set.error().item, std::string("--") + b.name);
    EXPECT_EQ(options_set(t).contains(SolveOption::kLandingErrors), false) << b.name;
  }
  // A model needs the probability it must guarantee, which excludes explicit bounds.
  SolveSettings m;
  ASSERT_TRUE(find_solve_option("sigma")->set(m, "0.1,0.1"));
  EXPECT_FALSE(check_settings(m).has_value());
  ASSERT_TRUE(find_solve_option("min-safe-probability")->set(m, "0.99"));
  EXPECT_TRUE(check_settings(m));
  ASSERT_TRUE(find_solve_option("heading-error")->set(m, "2"));
  EXPECT_FALSE(check_settings(m).has_value());
  SolveSettings p;
  ASSERT_TRUE(find_solve_option("min-safe-probability")->set(p, "0.9"));
  EXPECT_FALSE(check_settings(p).has_value());
}

TEST(CheckSettings, SeparationWithoutAlternativesIsRefused) {
  SolveSettings s;
  s.separation = 2.0;
  EXPECT_FALSE(check_settings(s).has_value());
  s.alternatives = 2;
  EXPECT_TRUE(check_settings(s));
}

TEST(CheckSettings, SeveralMethodsNeedOneThatUsesEachOption) {
  SolveSettings s;
  s.headings = 36;
  const Method with_sweep[] = {Method::kExact, Method::kSweep};
  const Method without[] = {Method::kExact, Method::kCircle};
  EXPECT_TRUE(check_settings_for_any(s, with_sweep));
  EXPECT_FALSE(check_settings_for_any(s, without).has_value());
  // settings_for hands each method only what it honours.
  EXPECT_FALSE(settings_for(s, Method::kExact).headings.has_value());
  EXPECT_EQ(settings_for(s, Method::kSweep).headings, 36);
  EXPECT_EQ(settings_for(s, Method::kSweep).method, Method::kSweep);
}

}  // namespace
}  // namespace landsite
