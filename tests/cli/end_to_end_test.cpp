// The main jobs through the real executable on the bundled examples: solve (text, JSON, JSON
// Lines), verify, render; each answer checked independently (records parsed back, poses
// re-verified by the library and by `landsite verify`, pictures decoded).

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "landsite/io.hpp"
#include "landsite/verify.hpp"

namespace landsite::testing {
namespace {

using Json = nlohmann::ordered_json;

std::vector<std::string> keys_of(const Json& j) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  return keys;
}

// The FORMATS.md fields, in order, head every record.
void expect_record_shape(const Json& j) {
  const std::vector<std::string> contract{"target",     "method", "status",    "pose",   "offset",
                                          "offset_pct", "bound",  "clearance", "time_ms"};
  const std::vector<std::string> keys = keys_of(j);
  ASSERT_GE(keys.size(), contract.size()) << j.dump();
  EXPECT_EQ(std::vector<std::string>(keys.begin(), keys.begin() + contract.size()), contract);
  EXPECT_TRUE(j["target"].is_array());
  EXPECT_EQ(j["target"].size(), 2u);
  const std::vector<std::string> methods{"sweep", "exact", "fine", "coarse", "circle"};
  EXPECT_NE(std::find(methods.begin(), methods.end(), j["method"].get<std::string>()),
            methods.end())
      << j.dump();
  const std::vector<std::string> statuses{"optimal", "feasible", "infeasible", "no_solution"};
  EXPECT_NE(std::find(statuses.begin(), statuses.end(), j["status"].get<std::string>()),
            statuses.end())
      << j.dump();
  EXPECT_TRUE(j["pose"].is_null() || j["pose"].is_object());
  EXPECT_TRUE(j["time_ms"].is_number());
}

// The record's pose is safe: by the library's verify and by `landsite verify` (exit 0).
void expect_pose_verifies(const Json& record, const std::string& scenario_file) {
  ASSERT_TRUE(record["pose"].is_object()) << record.dump();
  const Json& p = record["pose"];
  const Scenario s = load(scenario_file);
  const Pose2 pose{{p["x"].get<double>(), p["y"].get<double>()}, p["theta"].get<double>()};
  const VerifyReport report = verify(s, pose);
  EXPECT_TRUE(report.safe);
  EXPECT_TRUE(report.in_region);
  EXPECT_GE(record["clearance"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(record["clearance"].get<double>(), report.clearance);
  const Vec2 target{record["target"][0].get<double>(), record["target"][1].get<double>()};
  EXPECT_DOUBLE_EQ(record["offset"].get<double>(), weighted_offset(s.weights, pose.t, target));
  EXPECT_DOUBLE_EQ(record["offset_pct"].get<double>(),
                   100.0 * record["offset"].get<double>() / s.d_sr());

  const ProcessResult r = run_landsite({"verify", scenario_file, "--pose", pose_arg(p), "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const Json v = Json::parse(r.out);
  EXPECT_EQ(v["safe"], true);
  EXPECT_TRUE(v["overlaps"].empty());
}

// A blocked map: one hazard covers the whole region, so no target has a safe pose.
std::string blocked_scenario() {
  return R"({"name": "blocked", "region": {"min": [0, 0], "max": [10, 10]},
             "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
             "hazards": [[[-1, -1], [11, -1], [11, 11], [-1, 11]]], "target": [5, 5]})";
}

// ---- solve --------------------------------------------------------------------------------

TEST_F(CliTest, SolveWithNoArgumentSolvesTheBundledExample) {
  const ProcessResult r = run_landsite({"solve"}, dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("pose"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("no safe pose"), std::string::npos) << r.out;
  EXPECT_TRUE(entries().empty()) << "solve without --svg wrote a file";

  // The same answer as naming the example explicitly.
  const ProcessResult named = run_landsite({"solve", example_path("paper_map.json"), "--json"});
  const ProcessResult bundled = run_landsite({"solve", "--json"});
  ASSERT_EQ(named.exit_code, 0);
  ASSERT_EQ(bundled.exit_code, 0);
  const Json a = Json::parse(named.out);
  const Json b = Json::parse(bundled.out);
  EXPECT_EQ(a["pose"], b["pose"]);
  EXPECT_EQ(a["target"], b["target"]);
}

TEST_F(CliTest, SolveJsonPrintsOneRecordWhosePosePassesVerify) {
  const std::string file = example_path("paper_map.json");
  const ProcessResult r = run_landsite({"solve", file, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 1u) << r.out;
  const Json j = Json::parse(lines[0]);
  expect_record_shape(j);
  const Scenario s = load(file);
  ASSERT_TRUE(s.target.has_value());
  EXPECT_EQ(j["target"][0].get<double>(), s.target->x);  // the file's own target
  EXPECT_EQ(j["target"][1].get<double>(), s.target->y);
  // The default method, exact, proves its pose optimal (FORMATS.md "Result records").
  EXPECT_EQ(j["method"], "exact");
  EXPECT_EQ(j["status"], "optimal") << j.dump();
  expect_pose_verifies(j, file);
}

TEST_F(CliTest, SolveOnTheGridExampleWithATargetOverride) {
  const std::string file = example_path("grid_map.json");
  const ProcessResult r = run_landsite({"solve", file, "--target", "3.25,4.5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  expect_record_shape(j);
  EXPECT_EQ(j["target"], Json::array({3.25, 4.5}));
  expect_pose_verifies(j, file);
}

TEST_F(CliTest, SolveTargetsPrintsJsonLinesInFileOrder) {
  const std::string file = example_path("paper_map.json");
  const std::vector<Vec2> targets{{6.0, 8.5}, {3.0, 3.0}, {15.5, 10.5}, {10, 10}, {0.5, 19.5}};
  std::string csv = "# targets, in an order the solver must keep\n";
  for (std::size_t i = 0; i < targets.size(); ++i) {
    csv += fmt::format("{},{}\n", targets[i].x, targets[i].y);
    if (i == 1) csv += "\n";  // a blank line is skipped
  }
  const std::string csv_file = put("targets.csv", csv);
  const ProcessResult r = run_landsite({"solve", file, "--targets", csv_file, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), targets.size()) << r.out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    SCOPED_TRACE(lines[i]);
    const Json j = Json::parse(lines[i]);
    expect_record_shape(j);
    EXPECT_EQ(j["target"][0].get<double>(), targets[i].x);
    EXPECT_EQ(j["target"][1].get<double>(), targets[i].y);
    expect_pose_verifies(j, file);
  }
}

// Every target of a blocked map through `solve --targets`: exit 1, one record per target with
// `status` and no pose.
void expect_no_pose_records(const ProcessResult& r, const std::string& status) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Json j = Json::parse(lines[i]);
    expect_record_shape(j);
    EXPECT_EQ(j["status"], status) << j.dump();
    EXPECT_TRUE(j["pose"].is_null());
    EXPECT_TRUE(j["offset"].is_null());
  }
  EXPECT_EQ(Json::parse(lines[1])["target"], Json::array({2, 8}));
}

TEST_F(CliTest, SolveTargetsWithNoSafePoseExitsOneAndExactProvesIt) {
  // The default method, exact, searches every heading: it proves that no safe pose exists.
  const std::string file = put("blocked.json", blocked_scenario());
  const std::string csv_file = put("targets.csv", "5,5\n2,8\n");
  expect_no_pose_records(run_landsite({"solve", file, "--targets", csv_file, "--json"}),
                         "infeasible");
}

TEST_F(CliTest, SolveTargetsWithNoSafePoseExitsOneAndSweepFindsNone) {
  // The sweep tries a finite set of headings: it finds no pose and proves nothing.
  const std::string file = put("blocked.json", blocked_scenario());
  const std::string csv_file = put("targets.csv", "5,5\n2,8\n");
  expect_no_pose_records(
      run_landsite({"solve", file, "--targets", csv_file, "--method", "sweep", "--json"}),
      "no_solution");
}

TEST_F(CliTest, SolveWithNoSafePoseWritesNoPicture) {
  const std::string file = put("blocked.json", blocked_scenario());
  const ProcessResult r = run_landsite({"solve", file, "--svg", path("landing.svg")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("no safe pose"), std::string::npos) << r.out;
  EXPECT_EQ(entries(), std::vector<std::string>{"blocked.json"});
}

TEST_F(CliTest, SolveWarnsAboutUnknownKeysAndStillSolves) {
  const std::string file =
      put("map.json", R"({"region": {"min": [0, 0], "max": [10, 10]}, "colour": "red",
                          "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
                          "hazards": [], "target": [5, 5]})");
  const ProcessResult r = run_landsite({"solve", file, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "landsite: warning: " + file + ": colour: unknown key, ignored\n");
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["pose"]["x"].get<double>(), 5.0);  // no hazards: L itself
  EXPECT_EQ(j["offset"].get<double>(), 0.0);
}

// ---- verify -------------------------------------------------------------------------------

TEST_F(CliTest, VerifySafeAndOverlappingPoses) {
  const std::string file = example_path("paper_map.json");
  // (3, 3) is deep inside hazards[0] of paper_map.
  const ProcessResult bad = run_landsite({"verify", file, "--pose", "3,3,0", "--json"});
  EXPECT_EQ(bad.exit_code, 1) << bad.err;
  const Json j = Json::parse(bad.out);
  EXPECT_EQ(j["safe"], false);
  ASSERT_FALSE(j["overlaps"].empty());
  EXPECT_EQ(j["overlaps"][0]["hazard"], 0);
  EXPECT_GT(j["overlaps"][0]["depth"].get<double>(), 0.0);

  const ProcessResult text = run_landsite({"verify", file, "--pose", "3,3,0"});
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_NE(text.out.find("OVERLAPS"), std::string::npos) << text.out;

  // The solver's own answer verifies (exit 0).
  const ProcessResult solved = run_landsite({"solve", file, "--json"});
  ASSERT_EQ(solved.exit_code, 0);
  const Json record = Json::parse(solved.out);
  const ProcessResult good = run_landsite({"verify", file, "--pose", pose_arg(record["pose"])});
  EXPECT_EQ(good.exit_code, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("safe"), std::string::npos);
}

TEST_F(CliTest, VerifyTouchingIsSafe) {
  // Lander square of half-width 0.5 at x = 1.5 touches the hazard's edge x = 2 exactly.
  const std::string file = put("touch.json", R"({"region": {"min": [0, 0], "max": [10, 10]},
                            "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
                            "hazards": [[[2, 0], [3, 0], [3, 10], [2, 10]]]})");
  const ProcessResult touch = run_landsite({"verify", file, "--pose", "1.5,5,0", "--json"});
  EXPECT_EQ(touch.exit_code, 0) << touch.out << touch.err;
  const Json j = Json::parse(touch.out);
  EXPECT_EQ(j["safe"], true);
  EXPECT_NEAR(j["clearance"].get<double>(), 0.0, 1e-12);
  // Rotated by 45 degrees the corner reaches 1.5 + 0.707 > 2: an overlap.
  const ProcessResult rotated =
      run_landsite({"verify", file, "--pose", "1.5,5,0.7853981633974483"});
  EXPECT_EQ(rotated.exit_code, 1) << rotated.out;
  // Moved 0.25 away: clearance 0.25.
  const ProcessResult apart = run_landsite({"verify", file, "--pose", "1.25,5,0", "--json"});
  EXPECT_EQ(apart.exit_code, 0);
  EXPECT_NEAR(Json::parse(apart.out)["clearance"].get<double>(), 0.25, 1e-12);
}

// ---- render -------------------------------------------------------------------------------

TEST_F(CliTest, RenderSvgIsWellFormedXml) {
  const std::string file = example_path("paper_map.json");
  const ProcessResult r = run_landsite(
      {"render", file, "--pose", "6.2,8.46,1.3875", "--target", "6,8.5", "-o", "x.svg"}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(), std::vector<std::string>{"x.svg"});
  std::ifstream in(path("x.svg"));
  boost::property_tree::ptree tree;
  ASSERT_NO_THROW(boost::property_tree::read_xml(in, tree));
  EXPECT_TRUE(tree.get_child_optional("svg").has_value());
}

TEST_F(CliTest, RenderPngDecodes) {
  const std::string file = example_path("paper_map.json");
  const ProcessResult r = run_landsite({"render", file, "-o", "x.png"}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(), std::vector<std::string>{"x.png"});
  cairo_surface_t* image = cairo_image_surface_create_from_png(path("x.png").c_str());
  EXPECT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  EXPECT_GT(cairo_image_surface_get_width(image), 0);
  EXPECT_GT(cairo_image_surface_get_height(image), 0);
  cairo_surface_destroy(image);
}

TEST_F(CliTest, SolveSvgDrawsTheLanding) {
  const ProcessResult r =
      run_landsite({"solve", example_path("paper_map.json"), "--svg", path("landing.svg")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(path("landing.svg"));
  boost::property_tree::ptree tree;
  ASSERT_NO_THROW(boost::property_tree::read_xml(in, tree));
  EXPECT_TRUE(tree.get_child_optional("svg").has_value());
  EXPECT_EQ(entries(), std::vector<std::string>{"landing.svg"});
}

}  // namespace
}  // namespace landsite::testing
