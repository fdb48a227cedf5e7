// --time-limit inside the long loops of fine and coarse (docs/miqp.md "Time limit"). Timings
// are measured by scripts/measure-time-limit, not here: these tests count work instead. A node
// QP past its deadline scans at most kRowsPerClockRead rows more than one iteration's worth; a
// branch and bound past its deadline stops without a node and leaves its workspace as a fresh
// one; a solve on a large map past its limit says so and answers with a verified pose or none.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "miqp/branch_and_bound.hpp"
#include "miqp/formulation.hpp"
#include "miqp/node_qp.hpp"
#include "qp_instances.hpp"
#include "support/alloc_counter.hpp"
#include "support/maps.hpp"
#include "support/miqp_scenarios.hpp"

namespace landsite {
namespace {

using Clock = std::chrono::steady_clock;

// x . n_i <= 1 for n directions n_i around the circle: the disc's circumscribed n-gon, and a
// target far outside it, so that phase 2 walks along many of its sides (one iteration each).
test::OwnedQp polygon_qp(int n) {
  test::OwnedQp qp;
  qp.lo_box = {-10.0, -10.0, -0.3};
  qp.hi_box = {10.0, 10.0, 0.3};
  qp.target = {8.0, 0.5};
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    qp.add({std::cos(a), std::sin(a), 0.0}, -kInf, 1.0);
  }
  return qp;
}

TEST(NodeQpDeadline, NoDeadlineAndAFarOneGiveTheSameAnswer) {
  const test::OwnedQp qp = polygon_qp(2000);
  const QpSolution free = solve_node_qp(qp.view(), {-0.5, -0.9, 0.0}, {});
  QpView timed = qp.view();
  timed.deadline = Clock::now() + std::chrono::hours(1);
  const QpSolution far = solve_node_qp(timed, {-0.5, -0.9, 0.0}, {});
  ASSERT_EQ(free.status, QpStatus::kOptimal);
  EXPECT_EQ(far.status, QpStatus::kOptimal);
  EXPECT_EQ(far.z.x, free.z.x);
  EXPECT_EQ(far.z.y, free.z.y);
  EXPECT_EQ(far.iterations, free.iterations);
}

TEST(NodeQpDeadline, PastTheDeadlineAQpScansAtMostOneClockReadingOfRows) {
  for (const int n : {300, 2000, 9000}) {
    const test::OwnedQp qp = polygon_qp(n);
    const QpSolution free = solve_node_qp(qp.view(), {-0.5, -0.9, 0.0}, {});
    const auto rows_per_iteration = static_cast<std::size_t>(n) + 1;
    const std::size_t allowed = kRowsPerClockRead / rows_per_iteration + 1;
    // The QP is long enough for the deadline to matter: more iterations than it may take.
    ASSERT_GT(static_cast<std::size_t>(free.iterations), allowed) << n;
    QpView timed = qp.view();
    timed.deadline = Clock::now() - std::chrono::seconds(1);
    const QpSolution stopped = solve_node_qp(timed, {-0.5, -0.9, 0.0}, {});
    EXPECT_EQ(stopped.status, QpStatus::kTimeLimit) << n;
    EXPECT_LE(static_cast<std::size_t>(stopped.iterations), allowed) << n;
  }
}

TEST(NodeQpDeadline, ASmallQpDoesNotReadTheClock) {
  // Fewer rows than one reading's worth and few iterations: an expired deadline is never seen,
  // so the normal path of a small node costs nothing more.
  const test::OwnedQp qp = polygon_qp(8);
  const QpSolution free = solve_node_qp(qp.view(), {-0.5, -0.9, 0.0}, {});
  ASSERT_LT(static_cast<std::size_t>(free.iterations) * 9, kRowsPerClockRead);
  QpView timed = qp.view();
  timed.deadline = Clock::now() - std::chrono::seconds(1);
  const QpSolution same = solve_node_qp(timed, {-0.5, -0.9, 0.0}, {});
  EXPECT_EQ(same.status, free.status);
  EXPECT_EQ(same.z.x, free.z.x);
  EXPECT_EQ(same.z.y, free.z.y);
}

// The fine MIQP about `target` over every heading.
FormulationOptions options_for(const Scenario& s, Vec2 target) {
  FormulationOptions o = test::options_for(s, SearchSet::kFine, 0.0);
  o.theta_half_range_rad = kPi;
  o.target = target;
  return o;
}

TEST(BranchAndBoundDeadline, AnExpiredDeadlineStopsBeforeTheFirstNodeAndLeavesNoTrace) {
  const Scenario s = testing::random_map(15, 300, 40.0);
  const MiqpGeometry g = preprocess(s);
  std::vector<std::uint32_t> all(s.hazards.size());
  for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
  MiqpInstance inst;
  ASSERT_TRUE(build_instance(g, options_for(s, {20.0, 20.0}), all, inst));

  BnbSettings settings;
  settings.tol = 1e-11 * s.d_sr();
  BranchAndBound fresh;
  const BnbResult want = fresh.run(inst, settings);

  BranchAndBound reused;
  BnbSettings expired = settings;
  expired.deadline = Clock::now() - std::chrono::seconds(1);
  const BnbResult none = reused.run(inst, expired);
  EXPECT_FALSE(none.found);
  EXPECT_FALSE(none.exhausted);
  EXPECT_EQ(none.nodes, 0);
  // A search cut short at any point leaves the workspace as a fresh one would be.
  BnbSettings soon = settings;
  soon.deadline = Clock::now() + std::chrono::microseconds(300);
  reused.run(inst, soon);
  const BnbResult again = reused.run(inst, settings);
  EXPECT_EQ(again.found, want.found);
  EXPECT_EQ(again.nodes, want.nodes);
  EXPECT_EQ(again.cost, want.cost);
  EXPECT_EQ(again.z.x, want.z.x);
  EXPECT_EQ(again.z.y, want.z.y);
}

TEST(BuildInstanceDeadline, AnExpiredDeadlineBuildsNothingAndTheNextBuildIsWhole) {
  const Scenario s = testing::random_map(15, 300, 40.0);
  const MiqpGeometry g = preprocess(s);
  std::vector<std::uint32_t> all(s.hazards.size());
  for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
  MiqpInstance inst;
  FormulationOptions expired = options_for(s, {20.0, 20.0});
  expired.deadline = Clock::now() - std::chrono::seconds(1);
  EXPECT_FALSE(build_instance(g, expired, all, inst));
  MiqpInstance whole;
  ASSERT_TRUE(build_instance(g, options_for(s, {20.0, 20.0}), all, whole));
  ASSERT_TRUE(build_instance(g, options_for(s, {20.0, 20.0}), all, inst));
  EXPECT_EQ(inst.rows.size(), whole.rows.size());
  EXPECT_EQ(inst.levels, whole.levels);
  EXPECT_EQ(inst.pairs.size(), s.hazards.size() * s.lander.size());
}

TEST(BuildInstanceDeadline, AWarmBuildAndRunUnderADeadlineAllocateNothing) {
  // Every solve has a deadline (the default limit), so the timed paths are the normal ones:
  // the depth order's interruptible sort and the workspace's stepwise growth reuse their space.
  const Scenario s = testing::random_map(15, 300, 40.0);
  const MiqpGeometry g = preprocess(s);
  std::vector<std::uint32_t> all(s.hazards.size());
  for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
  FormulationOptions o = options_for(s, {20.0, 20.0});
  o.deadline = Clock::now() + std::chrono::hours(1);
  BnbSettings settings;
  settings.tol = 1e-11 * s.d_sr();
  settings.deadline = o.deadline;
  MiqpInstance inst;
  BranchAndBound bnb;
  ASSERT_TRUE(build_instance(g, o, all, inst));
  const BnbResult first = bnb.run(inst, settings);
  o.target = {12.0, 30.0};
  const long before_build = test::allocation_count();
  ASSERT_TRUE(build_instance(g, o, all, inst));
  EXPECT_EQ(test::allocation_count(), before_build);
  const long before_run = test::allocation_count();
  const BnbResult second = bnb.run(inst, settings);
  EXPECT_EQ(test::allocation_count(), before_run);
  EXPECT_GT(first.nodes, 0);
  EXPECT_GT(second.nodes, 0);
  // The interruptible sort orders the levels as std::sort does.
  MiqpInstance untimed;
  FormulationOptions plain = o;
  plain.deadline = Clock::time_point::max();
  ASSERT_TRUE(build_instance(g, plain, all, untimed));
  EXPECT_EQ(inst.levels, untimed.levels);
}

// The contract on a map large enough that one reference angle's instance and node QPs outlast
// the limit: time_limit_reached is set, the status is feasible or no_solution, and a pose has
// passed verify. The elapsed time is checked only against a coarse bound: the slack of 250 ms
// is what a shared 2-core machine under a load of 10 was seen to deschedule a process for; the
// allowance itself (10 % or 0.2 ms) is measured by scripts/measure-time-limit.
TEST(MiqpTimeLimit, ALargeMapStopsAtTheLimitWithAVerifiedPoseOrNone) {
  const Scenario s = testing::random_map(15, 3000, 100.0);
  Planner planner(s);
  for (const Method method : {Method::kFine, Method::kCoarse}) {
    for (const bool prune : {false, true}) {
      SolveSettings st;
      st.method = method;
      st.time_limit_s = 0.02;
      st.miqp_settings().prune = prune;
      const SolveResult r = planner.solve({50.0, 50.0}, st);
      SCOPED_TRACE(std::string(to_string(method)) + (prune ? " --prune" : ""));
      if (!prune) {
        EXPECT_TRUE(r.time_limit_reached);
      }
      EXPECT_TRUE(r.status == Status::kFeasible || r.status == Status::kNoSolution);
      if (r.pose) {
        const VerifyReport report = verify(s, *r.pose);
        EXPECT_TRUE(report.safe && report.in_region);
      }
      if (r.time_limit_reached) {
        EXPECT_LT(r.time_ms, 20.0 + 2.0 + 250.0);
      }
    }
  }
}

}  // namespace
}  // namespace landsite
