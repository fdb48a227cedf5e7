// Result records (FORMATS.md "Result record"): one single-line JSON object, the contract's
// fields in its order, then the counters, then the alternatives; parsed back with nlohmann and
// checked field by field.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "support/files.hpp"

namespace landsite {
namespace {

using Json = nlohmann::ordered_json;

Scenario small_scenario() {
  Scenario s;
  s.region = Box2{{0, 0}, {20, 10}};
  const std::vector<Vec2> square{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  s.lander.push_back(*ConvexPolygon::from_points(square));
  return s;
}

std::vector<std::string> keys_of(const Json& j) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  return keys;
}

Json parse_record(const std::string& line) {
  EXPECT_EQ(line.find('\n'), std::string::npos) << "not a single line: " << line;
  EXPECT_FALSE(line.empty());
  return Json::parse(line);  // throws (and fails the test) on anything but valid JSON
}

TEST(Records, FeasibleResultHasEveryFieldInOrderWithExactValues) {
  SolveResult r;
  r.method = Method::kSweep;
  r.status = Status::kFeasible;
  r.target = {6.0, 8.5};
  r.pose = Pose2{{6.21, 8.46}, 1.3875};
  r.offset = 0.21377558326431947;
  r.offset_pct = 1.0688779163215973;
  r.bound = 0.2159;
  r.clearance = 0.1;
  r.time_ms = 0.41;
  r.set_counter("headings", 360);
  r.set_counter("rejected", 2.5);
  const Json j = parse_record(result_to_json(r, small_scenario()));

  EXPECT_EQ(keys_of(j),
            (std::vector<std::string>{"target", "method", "status", "pose", "offset", "offset_pct",
                                      "bound", "clearance", "time_ms", "headings", "rejected"}));
  EXPECT_EQ(j["target"], Json::array({6.0, 8.5}));
  EXPECT_EQ(j["method"], "sweep");
  EXPECT_EQ(j["status"], "feasible");
  EXPECT_EQ(keys_of(j["pose"]), (std::vector<std::string>{"x", "y", "theta"}));
  // Numbers survive the round trip exactly (shortest round-trip decimal form).
  EXPECT_EQ(j["pose"]["x"].get<double>(), 6.21);
  EXPECT_EQ(j["pose"]["y"].get<double>(), 8.46);
  EXPECT_EQ(j["pose"]["theta"].get<double>(), 1.3875);
  EXPECT_EQ(j["offset"].get<double>(), r.offset);
  EXPECT_EQ(j["offset_pct"].get<double>(), r.offset_pct);
  EXPECT_EQ(j["bound"].get<double>(), 0.2159);
  EXPECT_EQ(j["clearance"].get<double>(), 0.1);
  EXPECT_EQ(j["time_ms"].get<double>(), 0.41);
  // Whole counters are integers in the record, others keep their fraction.
  EXPECT_TRUE(j["headings"].is_number_integer());
  EXPECT_EQ(j["headings"].get<int>(), 360);
  EXPECT_EQ(j["rejected"].get<double>(), 2.5);
  EXPECT_FALSE(j.contains("alternatives"));
}

TEST(Records, NoPoseGivesNullsForEveryNumberThatDoesNotExist) {
  SolveResult r;  // defaults: no pose, offset = +inf, bound = NaN, clearance = +inf
  r.method = Method::kExact;
  r.status = Status::kNoSolution;
  r.target = {1.0, -2.0};
  r.time_ms = 3.0;
  const std::string line = result_to_json(r, small_scenario());
  const Json j = parse_record(line);
  EXPECT_EQ(keys_of(j), (std::vector<std::string>{"target", "method", "status", "pose", "offset",
                                                  "offset_pct", "bound", "clearance", "time_ms"}));
  EXPECT_EQ(j["method"], "exact");
  EXPECT_EQ(j["status"], "no_solution");
  EXPECT_TRUE(j["pose"].is_null());
  EXPECT_TRUE(j["offset"].is_null());
  EXPECT_TRUE(j["offset_pct"].is_null());
  EXPECT_TRUE(j["bound"].is_null());
  EXPECT_TRUE(j["clearance"].is_null());
  EXPECT_EQ(j["time_ms"].get<double>(), 3.0);
  // No "inf" or "nan" tokens, which JSON does not have.
  EXPECT_EQ(line.find("inf"), std::string::npos) << line;
  EXPECT_EQ(line.find("nan"), std::string::npos) << line;
}

TEST(Records, EveryStatusAndMethodIsSpelledAsInTheContract) {
  const std::vector<std::pair<Status, const char*>> statuses{{Status::kOptimal, "optimal"},
                                                             {Status::kFeasible, "feasible"},
                                                             {Status::kInfeasible, "infeasible"},
                                                             {Status::kNoSolution, "no_solution"}};
  const std::vector<std::pair<Method, const char*>> methods{{Method::kSweep, "sweep"},
                                                            {Method::kExact, "exact"},
                                                            {Method::kFine, "fine"},
                                                            {Method::kCoarse, "coarse"},
                                                            {Method::kCircle, "circle"}};
  for (const auto& [status, status_name] : statuses) {
    for (const auto& [method, method_name] : methods) {
      SolveResult r;
      r.status = status;
      r.method = method;
      const Json j = parse_record(result_to_json(r, small_scenario()));
      EXPECT_EQ(j["status"], status_name);
      EXPECT_EQ(j["method"], method_name);
    }
  }
}

TEST(Records, InfiniteClearanceWithAPoseIsNull) {
  // No hazards at all: verify reports +inf clearance, which JSON writes as null.
  SolveResult r;
  r.status = Status::kOptimal;
  r.pose = Pose2{{1, 1}, 0};
  r.offset = 0;
  r.offset_pct = 0;
  r.bound = 0;
  const Json j = parse_record(result_to_json(r, small_scenario()));
  EXPECT_TRUE(j["clearance"].is_null());
  EXPECT_EQ(j["offset"].get<double>(), 0.0);
  EXPECT_EQ(j["bound"].get<double>(), 0.0);
  EXPECT_EQ(j["pose"]["theta"].get<double>(), 0.0);
}

TEST(Records, AlternativesComeLastAsAListOfPoses) {
  SolveResult r;
  r.status = Status::kFeasible;
  r.target = {5, 5};
  r.pose = Pose2{{5, 5.5}, -kPi};
  r.offset = 0.5;
  r.offset_pct = 2.5;
  r.clearance = 0.25;
  r.set_counter("nodes", 17);
  r.alternatives.push_back({Pose2{{4, 5}, 0.5}, 1.0, 0.125});
  r.alternatives.push_back({Pose2{{7, 5}, -0.25}, 2.0, kInf});
  const Json j = parse_record(result_to_json(r, small_scenario()));
  const std::vector<std::string> keys = keys_of(j);
  ASSERT_FALSE(keys.empty());
  EXPECT_EQ(keys.back(), "alternatives");
  EXPECT_EQ(keys[keys.size() - 2], "nodes");
  EXPECT_EQ(j["pose"]["theta"].get<double>(), -kPi);
  const Json& alts = j["alternatives"];
  ASSERT_TRUE(alts.is_array());
  ASSERT_EQ(alts.size(), 2u);
  EXPECT_EQ(keys_of(alts[0]), (std::vector<std::string>{"x", "y", "theta", "offset", "clearance"}));
  EXPECT_EQ(alts[0]["x"].get<double>(), 4.0);
  EXPECT_EQ(alts[0]["y"].get<double>(), 5.0);
  EXPECT_EQ(alts[0]["theta"].get<double>(), 0.5);
  EXPECT_EQ(alts[0]["offset"].get<double>(), 1.0);
  EXPECT_EQ(alts[0]["clearance"].get<double>(), 0.125);
  EXPECT_EQ(alts[1]["x"].get<double>(), 7.0);
  EXPECT_EQ(alts[1]["theta"].get<double>(), -0.25);
  EXPECT_TRUE(alts[1]["clearance"].is_null());
}

TEST(Records, ACounterNeverReplacesAContractField) {
  SolveResult r;
  r.status = Status::kFeasible;
  r.pose = Pose2{{1, 2}, 0};
  r.offset = 0.75;
  r.set_counter("offset", 99);
  r.set_counter("status", 1);
  r.set_counter("iterations", 12);
  const Json j = parse_record(result_to_json(r, small_scenario()));
  EXPECT_EQ(j["offset"].get<double>(), 0.75);
  EXPECT_EQ(j["status"], "feasible");
  EXPECT_EQ(j["iterations"].get<int>(), 12);
}

TEST(Records, NonFiniteAndLargeCountersAreWrittenValidly) {
  SolveResult r;
  r.set_counter("gap", std::numeric_limits<double>::quiet_NaN());
  r.set_counter("huge", 1e300);
  r.set_counter("negative", -3);
  const Json j = parse_record(result_to_json(r, small_scenario()));
  EXPECT_TRUE(j["gap"].is_null());
  EXPECT_EQ(j["huge"].get<double>(), 1e300);
  EXPECT_EQ(j["negative"].get<int>(), -3);
}

TEST(Records, ARealSolveGivesARecordWhosePosePassesVerify) {
  Expected<LoadedScenario> loaded = load_scenario(testing::example_path("paper_map.json"));
  ASSERT_TRUE(loaded.has_value()) << loaded.error().message();
  Planner planner(loaded->scenario);
  const Scenario& s = planner.scenario();
  ASSERT_TRUE(s.target.has_value());
  SolveSettings settings;
  settings.method = Method::kSweep;  // the per-heading sweep: its counter is "headings"
  const SolveResult r = planner.solve(*s.target, settings);
  ASSERT_TRUE(r.pose.has_value());
  const Json j = parse_record(result_to_json(r, s));

  EXPECT_EQ(j["target"][0].get<double>(), s.target->x);
  EXPECT_EQ(j["target"][1].get<double>(), s.target->y);
  EXPECT_EQ(j["method"], "sweep");
  EXPECT_EQ(j["status"], "feasible");
  const Pose2 pose{{j["pose"]["x"].get<double>(), j["pose"]["y"].get<double>()},
                   j["pose"]["theta"].get<double>()};
  // The record carries the pose exactly: verify on the parsed numbers agrees with the result.
  EXPECT_EQ(pose.t, r.pose->t);
  EXPECT_EQ(pose.theta, r.pose->theta);
  const VerifyReport report = verify(s, pose);
  EXPECT_TRUE(report.safe);
  EXPECT_TRUE(report.in_region);
  EXPECT_GE(j["clearance"].get<double>(), 0.0);
  EXPECT_EQ(j["clearance"].get<double>(), report.clearance);
  EXPECT_DOUBLE_EQ(j["offset"].get<double>(), weighted_offset(s.weights, pose.t, *s.target));
  EXPECT_DOUBLE_EQ(j["offset_pct"].get<double>(), 100.0 * j["offset"].get<double>() / s.d_sr());
  EXPECT_GE(j["time_ms"].get<double>(), 0.0);
  EXPECT_EQ(j["headings"].get<int>(), 360);
}

}  // namespace
}  // namespace landsite
