// Touchdown errors and the dispersion experiment's pieces, against independent code: the errors
// are assess's sampler, the touchdowns verify's verdicts, the counts a hand count with Wilson's
// interval written out, the document's section replaced in place, and the SVG plot's rules.

#include "experiments/dispersion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "experiments/plots.hpp"
#include "experiments/touchdowns.hpp"
#include "landsite/robust.hpp"
#include "landsite/verify.hpp"
#include "support/maps.hpp"

namespace landsite::experiments {
namespace {

// One square hazard [0, 1]^2 and a unit-square lander: a pose at F = (2, 0.5) has clearance
// 0.5; one at (1.5, 0.5) touches the hazard.
Scenario square_map() {
  Scenario s;
  s.region = {{-5.0, -5.0}, {5.0, 5.0}};
  s.hazards = {testing::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}})};
  s.lander = {testing::polygon({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})};
  return s;
}

SolveResult with_pose(Method m, Pose2 pose) {
  SolveResult r;
  r.method = m;
  r.status = Status::kOptimal;
  r.pose = pose;
  return r;
}

TEST(Touchdowns, ErrorsAreAssessSamplesAndVerdictsAreVerify) {
  const Scenario s = square_map();
  TrialGrid g;
  g.methods = {Method::kExact, Method::kCircle};
  for (int i = 0; i < 50; ++i) {
    g.targets.push_back({0.0, 0.0});
    g.results.push_back(with_pose(Method::kExact, {{1.5, 0.5}, 0.0}));  // touching
    SolveResult none;
    none.method = Method::kCircle;
    none.status = Status::kInfeasible;
    g.results.push_back(i % 5 == 0 ? none : with_pose(Method::kCircle, {{2.5, 0.5}, 0.1}));
  }
  const ErrorModel model{0.05, 0.05, 0.0, 0.02};
  const TouchdownRun run = sample_touchdowns(s, g, model, 11);
  ASSERT_EQ(run.errors.size(), 50u);
  int exact_safe = 0;
  for (std::size_t i = 0; i < 50; ++i) {
    const Pose2 e = sample_error(model, 11, i);
    EXPECT_EQ(run.errors[i].t.x, e.t.x);
    EXPECT_EQ(run.errors[i].theta, e.theta);
    const Touchdown& t = run.touchdowns[2 * i];
    ASSERT_TRUE(t.has_pose);
    const VerifyReport v = verify(s, {{1.5 + e.t.x, 0.5 + e.t.y}, e.theta});
    EXPECT_EQ(t.safe, v.safe);
    exact_safe += t.safe ? 1 : 0;
    EXPECT_EQ(run.touchdowns[2 * i + 1].has_pose, i % 5 != 0);
  }
  // A touching pose survives roughly half the draws: neither all nor none.
  EXPECT_GT(exact_safe, 5);
  EXPECT_LT(exact_safe, 45);

  const auto summary = summarize_touchdowns(g, run);
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].given_pose.samples, 50u);
  EXPECT_EQ(summary[0].given_pose.safe, static_cast<std::uint64_t>(exact_safe));
  const double n = 50.0, p = exact_safe / n, z = 1.959963984540054;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  EXPECT_NEAR(summary[0].given_pose.ci_low, centre - half, 1e-12);
  EXPECT_NEAR(summary[0].given_pose.ci_high, centre + half, 1e-12);
  // The circle's pose is 1 unit clear (0.5 after a 0.1 rad turn at most): all 40 land safely.
  EXPECT_EQ(summary[1].given_pose.samples, 40u);
  EXPECT_EQ(summary[1].given_pose.safe, 40u);
  EXPECT_DOUBLE_EQ(summary[1].safe_of_trials, 40.0 / 50.0);
}

TEST(Touchdowns, AMethodWithoutAnyPoseHasNoFraction) {
  TrialGrid g;
  g.methods = {Method::kExact};
  g.targets = {{0.0, 0.0}};
  g.results = {SolveResult{}};
  const TouchdownRun run = sample_touchdowns(square_map(), g, ErrorModel{0.1, 0.1, 0.0, 0.0}, 1);
  const auto summary = summarize_touchdowns(g, run);
  EXPECT_EQ(summary[0].given_pose.samples, 0u);
  EXPECT_TRUE(std::isnan(summary[0].given_pose.p_safe));
  EXPECT_EQ(summary[0].safe_of_trials, 0.0);
}

TEST(DispersionDocument, TheSectionIsAppendedOnceAndReplacedInPlace) {
  const std::string section = std::string(kDispersionBegin) + "\n## new\n" + kDispersionEnd + "\n";
  EXPECT_EQ(splice_dispersion_section("# Doc\ntext", section), "# Doc\ntext\n\n" + section);
  const std::string old = "# Doc\n\n" + std::string(kDispersionBegin) + "\n## old\n" +
                          kDispersionEnd + "\n\n## After\n";
  EXPECT_EQ(splice_dispersion_section(old, section), "# Doc\n\n" + section + "\n## After\n");
  EXPECT_EQ(splice_dispersion_section("", section), section);
}

TEST(DispersionConfig, BadConfigurationsAreUsageErrors) {
  DispersionConfig good;
  EXPECT_TRUE(check_dispersion_config(good).has_value());
  const auto bad = [&](auto change) {
    DispersionConfig c;
    change(c);
    const auto err = check_dispersion_config(c);
    return !err.has_value() && err.error().code == ErrorCode::kUsage;
  };
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.targets = 0; }));
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.probabilities = {0.9, 0.9}; }));
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.probabilities = {0.5, 1.0}; }));
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.probabilities = {}; }));
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.model = ErrorModel{}; }));
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.model.rho = 1.0; }));
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.model.sx = -0.1; }));
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.samples = 0; }));
  EXPECT_TRUE(bad([](DispersionConfig& c) { c.methods.clear(); }));
}

TEST(LinePlot, CurvesBreakAtMissingPointsAndTextIsEscaped) {
  const AxisTick ticks[] = {{0.0, "0.5"}, {1.0, "0.9"}, {2.0, "0.99"}};
  const LineSeries series[] = {{"a<b", 0x112233, {0.0, 1.0, 2.0}, {1.0, NAN, 3.0}},
                               {"c", 0x445566, {0.0, 1.0, 2.0}, {2.0, 2.5, 4.0}}};
  const auto svg = line_plot_svg("t & u", "x", "y", ticks, series);
  ASSERT_TRUE(svg);
  EXPECT_EQ(svg->rfind("<svg ", 0), 0u);
  EXPECT_NE(svg->find("t &amp; u"), std::string::npos);
  EXPECT_NE(svg->find("a&lt;b"), std::string::npos);
  std::size_t polylines = 0, circles = 0;
  for (std::size_t at = svg->find("<polyline"); at != std::string::npos;
       at = svg->find("<polyline", at + 1)) {
    ++polylines;
  }
  for (std::size_t at = svg->find("<circle"); at != std::string::npos;
       at = svg->find("<circle", at + 1)) {
    ++circles;
  }
  EXPECT_EQ(polylines, 3u);  // a: two runs of one point each; c: one run
  EXPECT_EQ(circles, 5u);
  EXPECT_NE(svg->find("#112233"), std::string::npos);
  EXPECT_FALSE(line_plot_svg("t", "x", "y", {}, series));
  const LineSeries ragged[] = {{"r", 0, {0.0, 1.0}, {1.0}}};
  EXPECT_FALSE(line_plot_svg("t", "x", "y", ticks, ragged));
}

}  // namespace
}  // namespace landsite::experiments
