// Methods fine and coarse through the Planner on the public maps: never an unsafe pose, never
// better than the certified optimum of the exact method (nor than the exact optimum at their
// own heading), the record fields, repair of linearisation overlaps, and the
// statuses.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/hazard_index.hpp"
#include "exact/heading_solver.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "miqp/miqp_solver.hpp"
#include "support/miqp_scenarios.hpp"

namespace landsite {
namespace {

std::vector<Vec2> random_targets(const Scenario& s, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<> ux(s.region.min.x, s.region.max.x);
  std::uniform_real_distribution<> uy(s.region.min.y, s.region.max.y);
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double x = ux(rng);
    out.push_back({x, uy(rng)});
  }
  return out;
}

struct Tally {
  int solved = 0;
  int repaired = 0;
};

// The checks every fine / coarse result must pass.
void check_result(const Scenario& s, HeadingSolver& exact_at_heading, const SolveResult& r,
                  const SolveResult& certified, Tally& tally) {
  // The exact method's certificate: its bound is a proven lower bound on every safe pose.
  ASSERT_TRUE(certified.status == Status::kOptimal || certified.status == Status::kInfeasible);
  ASSERT_TRUE(r.method == Method::kFine || r.method == Method::kCoarse);
  ASSERT_TRUE(r.counter("nodes") && r.counter("qp_solves") && r.counter("depth") &&
              r.counter("repaired"));
  EXPECT_LE(*r.counter("qp_solves"), *r.counter("nodes"));
  EXPECT_TRUE(std::isnan(r.bound));  // a limited B&B proves nothing
  if (!r.pose) {
    EXPECT_EQ(r.status, Status::kNoSolution);
    return;
  }
  ++tally.solved;
  ASSERT_EQ(certified.status, Status::kOptimal);  // a safe pose exists, so no proof otherwise
  EXPECT_GE(r.offset, certified.bound - 1e-9 * s.d_sr());
  EXPECT_EQ(r.status, Status::kFeasible);
  // Never an unsafe answer: verify with the true rotation.
  const VerifyReport v = verify(s, *r.pose);
  EXPECT_TRUE(v.safe);
  EXPECT_TRUE(v.in_region);
  EXPECT_GE(r.clearance, 0.0);
  EXPECT_NEAR(r.clearance, v.clearance, 1e-12);
  EXPECT_NEAR(r.offset, weighted_offset(s.weights, r.pose->t, r.target), 1e-12);
  // Never better than the exact optimum at its own heading (which is itself no better than the
  // certified optimum over every heading).
  const auto best = exact_at_heading.solve(r.pose->theta, r.target);
  ASSERT_TRUE(best.has_value());
  EXPECT_GE(r.offset, best->distance - 1e-9 * s.d_sr());
  ASSERT_TRUE(r.counter("reference_angle") && r.counter("linearised_clearance"));
  const double ref = *r.counter("reference_angle");
  EXPECT_GE(ref, 0.0);
  EXPECT_LT(ref, 360.0);
  const double lin = *r.counter("linearised_clearance");
  if (*r.counter("repaired") > 0.0) {
    ++tally.repaired;
    EXPECT_LT(lin, 0.0);  // repaired because the MIQP's own pose overlapped
  } else {
    EXPECT_NEAR(lin, r.clearance, 1e-12);
  }
}

void property_run(const std::string& map, Method method, const MiqpSettings& miqp, int n,
                  Tally& tally) {
  const Scenario s = test::example(map);
  Planner planner(s);
  const HazardIndex index(s.hazards);
  HeadingSolver exact_at_heading(s, index);
  SolveSettings st;
  st.method = method;
  st.miqp = miqp;
  SolveSettings certified;
  certified.method = Method::kExact;
  for (Vec2 t : random_targets(s, n, 99)) {
    const SolveResult r = planner.solve(t, st);
    EXPECT_EQ(r.target, t);
    check_result(s, exact_at_heading, r, planner.solve(t, certified), tally);
  }
}

TEST(MiqpSolver, FineOnPaperMapIsSafeAndNeverBeatsTheExactOptimum) {
  Tally t;
  property_run("paper_map", Method::kFine, {}, 60, t);
  EXPECT_GE(t.solved, 55);
  EXPECT_GE(t.repaired, 1);  // the linearisation does leave overlaps, and they get repaired
}

TEST(MiqpSolver, CoarseOnPaperMapIsSafeAndNeverBeatsTheExactOptimum) {
  Tally t;
  property_run("paper_map", Method::kCoarse, {}, 60, t);
  EXPECT_GE(t.solved, 40);
}

TEST(MiqpSolver, GridMapBothSets) {
  Tally t;
  property_run("grid_map", Method::kFine, {}, 25, t);
  property_run("grid_map", Method::kCoarse, {}, 25, t);
  EXPECT_GE(t.solved, 40);
}

TEST(MiqpSolver, BeyondThePaperSwitchesAreSafeToo) {
  Tally t;
  MiqpSettings m;
  m.complete_axes = true;
  property_run("paper_map", Method::kFine, m, 15, t);
  m = {};
  m.prune = true;
  property_run("paper_map", Method::kFine, m, 25, t);
  property_run("paper_map", Method::kCoarse, m, 25, t);
  m = {};
  m.vertex_form = true;
  property_run("paper_map", Method::kCoarse, m, 15, t);
  m.prune = m.complete_axes = true;
  property_run("grid_map", Method::kFine, m, 15, t);
  EXPECT_GE(t.solved, 85);
}

TEST(MiqpSolver, FreeTargetLandsOnItWithTheFirstReferenceHeading) {
  // No hazard reaches L: every reference angle costs 0, the first (0 deg) wins, and the
  // tie-break keeps theta_F/R = 0.
  const Scenario s = test::example("paper_map");
  Planner planner(s);
  SolveSettings st;
  st.method = Method::kFine;
  // (12.75, 6.5) is 1.87 from every hazard; the lander's radius is 1.24.
  const SolveResult r = planner.solve({12.75, 6.5}, st);
  ASSERT_TRUE(r.pose);
  EXPECT_EQ(r.pose->t, (Vec2{12.75, 6.5}));
  EXPECT_EQ(r.pose->theta, 0.0);
  EXPECT_EQ(r.offset, 0.0);
  EXPECT_EQ(*r.counter("reference_angle"), 0.0);
  EXPECT_EQ(*r.counter("repaired"), 0.0);
  EXPECT_EQ(*r.counter("depth"), 70.0);  // 5 pieces x 14 hazards
}

TEST(MiqpSolver, OneReferenceAngle) {
  const Scenario s = test::example("paper_map");
  Planner planner(s);
  SolveSettings st;
  st.method = Method::kCoarse;
  st.miqp_settings().reference_angle_deg = 40.0;
  const SolveResult r = planner.solve({12.75, 6.5}, st);
  ASSERT_TRUE(r.pose);
  EXPECT_EQ(*r.counter("reference_angle"), 40.0);
  EXPECT_NEAR(r.pose->theta, 40.0 * kPi / 180.0, 1e-15);
  // One tree of depth 70 with the paper's budget Lambda = 20 x 70 (+1 for the check at line 4).
  EXPECT_LE(*r.counter("nodes"), 20.0 * 70.0 + 1.0);
}

TEST(MiqpSolver, NothingFitsMeansNoSolution) {
  // A hazard covering the whole region: no pose anywhere; the record says no_solution.
  Scenario s;
  s.region = {{0, 0}, {5, 5}};
  s.lander = test::paper_lander();
  s.hazards = {test::polygon({{-1, -1}, {6, -1}, {6, 6}, {-1, 6}})};
  Planner planner(s);
  for (Method m : {Method::kFine, Method::kCoarse}) {
    SolveSettings st;
    st.method = m;
    const SolveResult r = planner.solve({2.5, 2.5}, st);
    EXPECT_EQ(r.status, Status::kNoSolution);
    EXPECT_FALSE(r.pose);
    EXPECT_FALSE(r.counter("reference_angle"));
    EXPECT_EQ(*r.counter("repaired"), 0.0);
  }
}

TEST(MiqpSolver, RepairMakesALinearisedOverlapSafe) {
  // A 6 x 0.2 bar and a channel 0.3 wide at 30 degrees through the target. With 4 reference
  // angles (attitude +/- 45 degrees) no reference heading is near 30 degrees, and the linearised
  // DCM turns the bar by atan(theta), not theta: the MIQP's bar lies along the channel only in
  // the linear model, and overlaps a wall at the true rotation. The pose must be repaired.
  Scenario s;
  s.region = {{0, 0}, {20, 20}};
  s.lander = {test::polygon({{-3.0, -0.1}, {3.0, -0.1}, {3.0, 0.1}, {-3.0, 0.1}})};
  const Vec2 c{10.0, 10.0};
  const Vec2 u{std::cos(kPi / 6.0), std::sin(kPi / 6.0)};
  const Vec2 n = perp(u);
  for (double side : {-1.0, 1.0}) {
    const Vec2 m = c + n * (side * (0.15 + 0.5));  // wall centre line, walls 1 thick
    s.hazards.push_back(test::polygon({m - u * 8.0 - n * 0.5, m + u * 8.0 - n * 0.5,
                                       m + u * 8.0 + n * 0.5, m - u * 8.0 + n * 0.5}));
  }
  Planner planner(s);
  SolveSettings st;
  st.method = Method::kFine;
  st.miqp_settings().reference_angles = 4;
  const SolveResult r = planner.solve(c, st);
  ASSERT_TRUE(r.pose);
  EXPECT_TRUE(verify(s, *r.pose).safe);
  EXPECT_EQ(*r.counter("repaired"), 1.0);
  EXPECT_LT(*r.counter("linearised_clearance"), 0.0);
  EXPECT_GE(r.clearance, 0.0);
}

TEST(MiqpSolver, TimeLimitZeroStillAnswersHonestly) {
  const Scenario s = test::example("paper_map");
  Planner planner(s);
  SolveSettings st;
  st.method = Method::kFine;
  st.time_limit_s = 0.0;
  const SolveResult r = planner.solve({6.0, 8.5}, st);
  if (r.pose) {
    EXPECT_EQ(r.status, Status::kFeasible);
    EXPECT_TRUE(verify(s, *r.pose).safe);
  } else {
    EXPECT_EQ(r.status, Status::kNoSolution);
  }
}

TEST(MiqpSolver, SameTargetSameAnswer) {
  // Workspaces are reused across targets: solving others in between changes nothing.
  const Scenario s = test::example("paper_map");
  Planner planner(s);
  SolveSettings st;
  st.method = Method::kFine;
  const SolveResult a = planner.solve({6.0, 8.5}, st);
  planner.solve({15.0, 3.0}, st);
  planner.solve({2.0, 19.0}, st);
  const SolveResult b = planner.solve({6.0, 8.5}, st);
  ASSERT_TRUE(a.pose && b.pose);
  EXPECT_EQ(a.pose->t, b.pose->t);
  EXPECT_EQ(a.pose->theta, b.pose->theta);
  EXPECT_EQ(*a.counter("nodes"), *b.counter("nodes"));
}

}  // namespace
}  // namespace landsite
