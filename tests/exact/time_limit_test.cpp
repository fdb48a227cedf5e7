// --time-limit inside the exact layer (docs/certificate.md section 4, "Time limit"). Timings are
// measured by scripts/measure-time-limit, not here: these tests count work and clock readings
// instead. A deadline of readings (Deadline::after_readings) passes at a counted reading, so a
// search stops at the same point on any machine: a per-heading solve past its deadline does at
// most one reading's worth of work before its first big step, an expired deadline answers at
// once with the trivial bound and the flag, and a search stopped anywhere answers feasible (or
// no_solution) with a bound that the certified optimum respects, never optimal.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/hazard_index.hpp"
#include "core/solve_context.hpp"
#include "exact/exact_solver.hpp"
#include "exact/heading_solver.hpp"
#include "exact/obstacle_set.hpp"
#include "exact/sweep_solver.hpp"
#include "exact/work_meter.hpp"
#include "geometry/polygon_offset.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

ConvexPolygon regular_polygon(Vec2 centre, double radius, int sides) {
  std::vector<Vec2> pts;
  for (int i = 0; i < sides; ++i) {
    pts.push_back(centre + rotate(Vec2{radius, 0.0}, 2.0 * kPi * i / sides));
  }
  return *ConvexPolygon::from_points(pts);
}

// The paper map with a 10,000-gon hazard near its target (tests/certified/termination_test.cpp):
// one per-heading solve there builds and searches tens of thousands of edges.
Scenario paper_map_with_large_hazard() {
  Scenario s = testing::load_example("paper_map");
  s.hazards.push_back(regular_polygon({5.945, 7.852}, 0.614, 10000));
  return s;
}

bool verified(const Scenario& s, const Pose2& pose) {
  const VerifyReport r = verify(s, pose);
  return r.safe && r.in_region;
}

TEST(WorkMeter, ReadsTheClockOncePerReadingsWorthAndBeforeALongStep) {
  std::int64_t readings = 1000;
  WorkMeter meter;
  meter.start(Deadline::after_readings(readings));
  for (int i = 0; i < 3 * WorkMeter::kWorkPerClockRead; ++i) EXPECT_FALSE(meter.charge(1));
  EXPECT_EQ(readings, 1000 - 3);  // one reading per kWorkPerClockRead units
  EXPECT_FALSE(meter.charge(10 * WorkMeter::kWorkPerClockRead));
  EXPECT_EQ(readings, 1000 - 4);  // a long step reads the clock before it starts
  std::int64_t none = 0;
  meter.start(Deadline::after_readings(none));
  EXPECT_FALSE(meter.charge(WorkMeter::kWorkPerClockRead - 1));
  EXPECT_TRUE(meter.charge(1));  // the first reading sees the deadline
  EXPECT_TRUE(meter.charge(1));  // and stays stopped, without reading again
  EXPECT_EQ(none, -1);
}

TEST(ErosionDeadline, TheQuadraticClippingStopsWithinOnePass) {
  // A unit square rounded by a 10,000-gon of radius 0.05 (a configuration-space obstacle's
  // shape), eroded by more than the rounding: the corner arcs' short edges vanish, so the
  // erosion clips it by each shifted edge line in turn, 10,000 passes over thousands of vertices.
  const ConvexPolygon round = regular_polygon({0.0, 0.0}, 0.05, 10000);
  const std::vector<Vec2> square{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  ObstacleSet set;
  set.clear();
  const auto slot = set.reserve_vertices(round.size() + square.size());
  set.commit(minkowski_sum(round.vertices(), square, slot), 0);
  const auto v = set.vertices(0);
  ASSERT_GT(v.size(), 10000u);
  std::vector<Vec2> out(2 * v.size());
  std::vector<Vec2> scratch(2 * v.size());
  const double d = 0.1;
  const std::size_t want = erode_convex(v, set.normals(0), d, 1e-12, out, scratch);
  ASSERT_GE(want, 3u);
  const std::vector<Vec2> eroded(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(want));
  WorkMeter far;
  far.start(Deadline::after(3600.0));
  EXPECT_EQ(erode_convex(v, set.normals(0), d, 1e-12, out, scratch, &far), want);
  EXPECT_TRUE(std::equal(eroded.begin(), eroded.end(), out.begin()));
  EXPECT_GT(far.work(), 100 * WorkMeter::kWorkPerClockRead);  // the clipping ran: long
  std::int64_t readings = 0;
  WorkMeter expired;
  expired.start(Deadline::after_readings(readings));
  EXPECT_EQ(erode_convex(v, set.normals(0), d, 1e-12, out, scratch, &expired), 0u);
  EXPECT_TRUE(expired.expired());
  // Stopped at the first reading: one reading's worth of passes, and at most one pass more.
  EXPECT_LE(expired.work(), WorkMeter::kWorkPerClockRead + static_cast<std::int64_t>(v.size()));
}

TEST(HeadingSolverDeadline, NoDeadlineAndAFarOneGiveTheSameAnswerAndWork) {
  const Scenario s = paper_map_with_large_hazard();
  const HazardIndex index(s.hazards);
  HeadingSolver free_run(s, index);
  const auto want = free_run.solve(0.3, *s.target);
  ASSERT_TRUE(want.has_value());
  HeadingSolver timed(s, index);
  timed.set_deadline(Deadline::after(3600.0));
  const auto got = timed.solve(0.3, *s.target);
  ASSERT_TRUE(got.has_value());
  EXPECT_FALSE(timed.stopped());
  EXPECT_EQ(got->p, want->p);
  EXPECT_EQ(got->distance, want->distance);
  EXPECT_EQ(timed.meter().work(), free_run.meter().work());
}

TEST(HeadingSolverDeadline, PastItsDeadlineASolveStopsWithinOneReadingOfWork) {
  const Scenario s = paper_map_with_large_hazard();
  const HazardIndex index(s.hazards);
  HeadingSolver hs(s, index);
  ASSERT_TRUE(hs.solve(0.3, *s.target).has_value());
  const std::int64_t full = hs.meter().work();
  // The full solve is long: many readings' worth.
  ASSERT_GT(full, 20 * WorkMeter::kWorkPerClockRead);
  std::int64_t readings = 0;
  hs.set_deadline(Deadline::after_readings(readings));
  EXPECT_FALSE(hs.solve(0.3, *s.target).has_value());
  EXPECT_TRUE(hs.stopped());
  // At most one reading's worth, plus the one long step that the reading refused to start (its
  // units are charged before it runs): the Minkowski merge of the largest pair, 8 units a vertex.
  const std::int64_t largest_step = 8 * (10000 + 5);
  EXPECT_LE(hs.meter().work(), WorkMeter::kWorkPerClockRead + largest_step);
  EXPECT_LT(hs.meter().work(), full / 4);
  // Stopped calls answer nothing until the next deadline, then the same as before.
  EXPECT_FALSE(hs.solve(0.3, *s.target).has_value());
  hs.set_deadline(Deadline{});
  const auto again = hs.solve(0.3, *s.target);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(hs.meter().work(), full);
}

TEST(ExactDeadline, AnExpiredDeadlineAnswersAtOnceWithTheTrivialBoundAndTheFlag) {
  const Scenario s = paper_map_with_large_hazard();
  const HazardIndex index(s.hazards);
  ExactSolver solver({s, index});
  std::int64_t readings = 0;
  const SolveResult r = solver.solve(*s.target, SolveSettings{},
                                     SolveContext{Deadline::after_readings(readings), {}});
  EXPECT_TRUE(r.time_limit_reached);
  EXPECT_EQ(r.status, Status::kNoSolution);
  EXPECT_FALSE(r.pose.has_value());
  EXPECT_EQ(r.bound, 0.0);
  EXPECT_EQ(r.counter("nodes"), 0.0);
  EXPECT_EQ(solver.last_work(), 0);
  EXPECT_EQ(readings, -1);  // one reading, before the first interval
}

// Stopped after n readings for each n of `stops`: each answer is a verified pose or none, with
// a bound at most the optimum (at most `optimum_above`, an upper bound on it), flagged and never
// optimal; at least one stop lands mid-search with a pose (feasible, bound <= offset).
void expect_honest_stops(const Scenario& s, Vec2 target, const std::vector<int>& stops,
                         double optimum_above) {
  const HazardIndex index(s.hazards);
  ExactSolver solver({s, index});
  int feasible = 0;
  for (const int n : stops) {
    SCOPED_TRACE("readings " + std::to_string(n));
    std::int64_t readings = n;
    const SolveResult r =
        solver.solve(target, SolveSettings{}, SolveContext{Deadline::after_readings(readings), {}});
    EXPECT_LE(r.bound, optimum_above);
    if (!r.time_limit_reached) {
      EXPECT_EQ(r.status, Status::kOptimal);
      continue;
    }
    EXPECT_TRUE(r.status == Status::kFeasible || r.status == Status::kNoSolution)
        << to_string(r.status);
    if (r.pose) {
      ++feasible;
      EXPECT_EQ(r.status, Status::kFeasible);
      EXPECT_TRUE(verified(s, *r.pose));
      EXPECT_LE(r.bound, r.offset);
    }
  }
  EXPECT_GT(feasible, 0);
}

std::vector<int> every(int first, int last, int step) {
  std::vector<int> out;
  for (int n = first; n <= last; n += step) out.push_back(n);
  return out;
}

TEST(ExactDeadline, AStopInsideALargePolygonsSolvesGivesAValidBound) {
  // Each interval here costs hundreds of readings: the stops fall inside per-heading solves.
  // The optimum is at most the offset of any verified pose, such as an 8-heading sweep's.
  const Scenario s = paper_map_with_large_hazard();
  Planner planner(s);
  SolveSettings sweep;
  sweep.method = Method::kSweep;
  sweep.headings = 8;
  const SolveResult swept = planner.solve(*s.target, sweep);
  ASSERT_TRUE(swept.pose.has_value());
  expect_honest_stops(s, *s.target, every(1, 2000, 61), swept.offset);
}

TEST(ExactDeadline, AStopBetweenIntervalsGivesAValidBoundUpToTheCertifiedAnswer) {
  // Small intervals: the stops fall between them, up to past the end of the search (then the
  // answer is the certified one). The optimum lies within the tolerance above the bound.
  const Scenario s = testing::random_map(9, 40);
  const HazardIndex index(s.hazards);
  ExactSolver solver({s, index});
  const SolveResult certified = solver.solve(*s.target, SolveSettings{});
  ASSERT_EQ(certified.status, Status::kOptimal);
  const std::vector<int> stops = every(1, 400, 3);
  expect_honest_stops(s, *s.target, stops, certified.bound + 1e-6 * s.d_sr());
  std::int64_t readings = stops.back();
  const SolveResult last = solver.solve(*s.target, SolveSettings{},
                                        SolveContext{Deadline::after_readings(readings), {}});
  ASSERT_FALSE(last.time_limit_reached) << "the last stop should come after the whole search";
  EXPECT_EQ(last.offset, certified.offset);
  EXPECT_EQ(last.bound, certified.bound);
}

TEST(ExactDeadline, KeepOutsAreHonouredByAStoppedSearch) {
  const Scenario s = testing::random_map(9, 40);
  const HazardIndex index(s.hazards);
  ExactSolver solver({s, index});
  const SolveResult first = solver.solve(*s.target, SolveSettings{});
  ASSERT_TRUE(first.pose.has_value());
  const double radius = 2.0 * s.lander_radius();
  const std::vector<KeepOut> keep_outs{KeepOut{
      first.pose->t, radius, circumscribed_polygon(first.pose->t, radius, KeepOut::kKeepOutSides)}};
  for (int n = 1; n <= 60; n += 3) {
    std::int64_t readings = n;
    const SolveResult r = solver.solve(*s.target, SolveSettings{},
                                       SolveContext{Deadline::after_readings(readings), keep_outs});
    if (!r.pose) continue;
    EXPECT_TRUE(verified(s, *r.pose));
    EXPECT_GE(norm(r.pose->t - first.pose->t), radius - s.tolerance());
  }
}

TEST(SweepDeadline, AnExpiredDeadlineSolvesNoHeading) {
  const Scenario s = paper_map_with_large_hazard();
  const HazardIndex index(s.hazards);
  SweepSolver sweep({s, index});
  SolveSettings settings;
  settings.method = Method::kSweep;
  std::int64_t readings = 0;
  const SolveResult r =
      sweep.solve(*s.target, settings, SolveContext{Deadline::after_readings(readings), {}});
  EXPECT_TRUE(r.time_limit_reached);
  EXPECT_EQ(r.status, Status::kNoSolution);
  EXPECT_EQ(r.counter("headings"), 0.0);
}

TEST(SweepDeadline, AStopMidSweepGivesAVerifiedPoseOfTheHeadingsDone) {
  const Scenario s = testing::random_map(9, 40);
  const HazardIndex index(s.hazards);
  SweepSolver sweep({s, index});
  SolveSettings settings;
  settings.method = Method::kSweep;
  settings.headings = 36;
  const SolveResult full = sweep.solve(*s.target, settings);
  ASSERT_EQ(full.counter("headings"), 36.0);
  int partial = 0;
  for (int n = 1; n <= 200; n += 3) {
    std::int64_t readings = n;
    const SolveResult r =
        sweep.solve(*s.target, settings, SolveContext{Deadline::after_readings(readings), {}});
    if (!r.time_limit_reached) continue;
    EXPECT_LT(r.counter("headings").value_or(0.0), 36.0);
    EXPECT_TRUE(r.status == Status::kFeasible || r.status == Status::kNoSolution);
    if (r.pose) {
      ++partial;
      EXPECT_TRUE(verified(s, *r.pose));
      EXPECT_GE(r.offset, full.offset);  // the headings done are the sweep's first ones
    }
  }
  EXPECT_GT(partial, 0);
}

TEST(PlannerDeadline, AZeroLimitWithAlternativesAndAMarginAnswersFlagged) {
  const Scenario s = testing::random_map(9, 40);
  Planner planner(s);
  for (const Method method : {Method::kExact, Method::kSweep}) {
    for (const double margin : {0.0, 0.05}) {
      SolveSettings settings;
      settings.method = method;
      settings.time_limit_s = 0.0;
      settings.alternatives = 2;
      settings.margin = margin;
      const SolveResult r = planner.solve(*s.target, settings);
      SCOPED_TRACE(std::string(to_string(method)) + " margin " + std::to_string(margin));
      EXPECT_TRUE(r.time_limit_reached);
      EXPECT_EQ(r.status, Status::kNoSolution);
      EXPECT_TRUE(r.alternatives.empty());
      if (method == Method::kExact) {
        EXPECT_EQ(r.bound, 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace landsite
