// Robust poses from every method, checked by independent dense sampling of touchdown errors
// with verify (true rotation, original hazards); the guaranteed probability confirmed by
// assess on the public maps; the record's fields.

#include "landsite/solve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "landsite/io.hpp"
#include "landsite/robust.hpp"
#include "landsite/verify.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::load_example;

// Positions on the ellipse's boundary and on a grid inside it, times headings across [-d, d]:
// every touchdown verified in the original scenario. Returns the number of unsafe ones.
int unsafe_touchdowns(const Scenario& s, const Pose2& pose, const ErrorBounds& b) {
  std::vector<Vec2> errors;
  const Dispersion& d = b.dispersion;
  for (int k = 0; k < 96; ++k) {
    const double phi = 2.0 * kPi * k / 96;
    errors.push_back(rotate(Vec2{d.a * std::cos(phi), d.b * std::sin(phi)}, d.angle_rad));
  }
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) {
      const Vec2 u{i / 4.0, j / 4.0};
      if (norm2(u) <= 1.0) errors.push_back(rotate(Vec2{d.a * u.x, d.b * u.y}, d.angle_rad));
    }
  }
  int unsafe = 0;
  for (const Vec2 e : errors) {
    for (int h = -10; h <= 10; ++h) {
      const double dh = b.heading_error_rad * h / 10.0;
      if (!verify(s, {pose.t + e, pose.theta + dh}).safe) ++unsafe;
    }
  }
  return unsafe;
}

TEST(RobustSolve, EveryMethodReturnsPosesSafeForDenseTouchdownErrors) {
  const Scenario s = load_example("paper_map");
  Planner planner(s);
  const ErrorBounds bounds{{0.25, 0.15, 30.0 * kPi / 180.0}, 3.0 * kPi / 180.0};
  for (const Method m : {Method::kExact, Method::kSweep, Method::kCircle, Method::kCoarse}) {
    SolveSettings settings;
    settings.method = m;
    settings.headings = 90;
    SolveResult plain = planner.solve(*s.target, settings);
    settings.error_bounds = bounds;
    const SolveResult r = planner.solve(*s.target, settings);
    ASSERT_TRUE(r.pose) << to_string(m);
    ASSERT_TRUE(r.error_bounds);
    EXPECT_EQ(unsafe_touchdowns(s, *r.pose, bounds), 0) << to_string(m);
    EXPECT_TRUE(verify(s, *r.pose).safe);
    EXPECT_GE(r.clearance, 0.0);
    if (m == Method::kExact) {
      // Robust is never closer than the plain optimum (its feasible set is smaller).
      ASSERT_TRUE(plain.pose);
      EXPECT_GE(r.offset, plain.offset - 1e-6 * s.d_sr());
      // The plain optimum touches a hazard: a touchdown error puts it on a rock.
      EXPECT_GT(unsafe_touchdowns(s, *plain.pose, bounds), 0);
    }
  }
}

TEST(RobustSolve, ConservativeOptimumLiesBetweenTheTrueRobustOptimaOfTheSlack) {
  // With a circular dispersion of radius r and no heading error the true robust problem is
  // the plain one on hazard (+) disc(r). The conservative model grows by the circumscribed
  // 16-gon, between disc(r) and disc(r + hazard_slack); --margin m grows by a polygon between
  // disc(m) and disc(1.0087 m). So the conservative optimum is no closer than the plain one
  // with margin 0.99 r (inside disc(r)) and no farther than with margin r + hazard_slack.
  const Scenario s = load_example("paper_map");
  Planner planner(s);
  const double r = 0.2;
  SolveSettings settings;
  settings.error_bounds = ErrorBounds{{r, r, 0.0}, 0.0};
  const SolveResult robust = planner.solve(*s.target, settings);
  SolveSettings inner;
  inner.margin = r * 0.99;
  const SolveResult inscribed = planner.solve(*s.target, inner);
  ASSERT_TRUE(robust.pose && inscribed.pose);
  EXPECT_GE(robust.offset, inscribed.offset - 1e-6 * s.d_sr());
  const ModelSlack slack = model_slack(s, *settings.error_bounds);
  inner.margin = r + slack.hazard_slack + 1e-6;
  const SolveResult outer = planner.solve(*s.target, inner);
  ASSERT_TRUE(outer.pose);
  EXPECT_LE(robust.offset, outer.offset + 1e-6 * s.d_sr());
}

TEST(RobustSolve, GuaranteedProbabilityIsConfirmedByAssessOnThePublicMaps) {
  for (const std::string name : {"paper_map", "grid_map"}) {
    const Scenario s = load_example(name);
    Planner planner(s);
    SolveSettings settings;
    const ErrorModel model{0.08, 0.05, 0.3, 1.0 * kPi / 180.0};
    settings.error_model = model;
    settings.min_safe_probability = 0.99;
    const Vec2 target = s.target.value_or((s.region.min + s.region.max) * 0.5);
    const SolveResult r = planner.solve(target, settings);
    ASSERT_TRUE(r.pose) << name;
    EXPECT_GE(r.safe_probability_bound, 0.99) << name;
    const Assessment a = assess(s, *r.pose, model, 100000, 1, 2);
    EXPECT_GE(a.ci_high, 0.99) << name << " p_safe " << a.p_safe;
    const std::string record = result_to_json(r, s);
    EXPECT_NE(record.find("\"dispersion\":["), std::string::npos);
    EXPECT_NE(record.find("\"heading_error\":"), std::string::npos);
    EXPECT_NE(record.find("\"safe_probability_bound\":"), std::string::npos);
  }
}

// One deadline for the whole robust solve (docs/certificate.md section 4, "Time limit"): an
// expired one tries no split of a guaranteed probability and no inner search, and says so;
// never a proof (optimal, infeasible) from it.
TEST(RobustSolve, AnExpiredLimitTriesNothingAndSaysSo) {
  const Scenario s = load_example("paper_map");
  Planner planner(s);
  for (const Method m : {Method::kExact, Method::kSweep}) {
    SolveSettings settings;
    settings.method = m;
    settings.time_limit_s = 0.0;
    settings.error_model = ErrorModel{0.08, 0.05, 0.3, 1.0 * kPi / 180.0};
    settings.min_safe_probability = 0.99;
    const SolveResult p = planner.solve(*s.target, settings);
    EXPECT_TRUE(p.time_limit_reached) << to_string(m);
    EXPECT_EQ(p.status, Status::kNoSolution) << to_string(m);
    EXPECT_EQ(p.counter("split_alpha"), -1.0) << "no split tried";
    settings.min_safe_probability.reset();
    settings.error_model.reset();
    settings.error_bounds = ErrorBounds{{0.25, 0.15, 0.5}, 3.0 * kPi / 180.0};
    const SolveResult b = planner.solve(*s.target, settings);
    EXPECT_TRUE(b.time_limit_reached) << to_string(m);
    EXPECT_EQ(b.status, Status::kNoSolution) << to_string(m);
  }
}

// A limit that stops the splits' solves part way: whatever is returned is flagged, verified
// with the true rotation, and never claimed optimal. The limits are fractions of the time the
// same solve takes unlimited on this machine (the faster of two runs), so each is reached.
TEST(RobustSolve, AShortLimitStopsTheSplitsHonestly) {
  const Scenario s = load_example("paper_map");
  Planner planner(s);
  SolveSettings unlimited;
  unlimited.error_model = ErrorModel{0.08, 0.05, 0.3, 1.0 * kPi / 180.0};
  unlimited.min_safe_probability = 0.99;
  const SolveResult full = planner.solve(*s.target, unlimited);
  ASSERT_FALSE(full.time_limit_reached);
  const double full_s = std::min(full.time_ms, planner.solve(*s.target, unlimited).time_ms) / 1e3;
  std::size_t stopped = 0;
  for (const double fraction : {1e-3, 1e-2, 0.1}) {
    SolveSettings settings = unlimited;
    settings.time_limit_s = fraction * full_s;
    const SolveResult r = planner.solve(*s.target, settings);
    EXPECT_TRUE(r.time_limit_reached) << fraction << " of " << full_s << " s";
    if (!r.time_limit_reached) continue;
    ++stopped;
    EXPECT_NE(r.status, Status::kOptimal);
    EXPECT_NE(r.status, Status::kInfeasible);
    if (r.pose) {
      EXPECT_TRUE(verify(s, *r.pose).safe);
      EXPECT_GE(r.safe_probability_bound, 0.99);
    }
  }
  EXPECT_EQ(stopped, 3U);
}

}  // namespace
}  // namespace landsite
