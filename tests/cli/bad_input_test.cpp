// Every bad input of FORMATS.md through the real executable: exit code 2, one message on stderr
// naming the file, the item and the reason, and nothing written to the output path.

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "io/bad_scenarios.hpp"
#include "support/unprivileged.hpp"

namespace landsite::testing {
namespace {

// ---- bad scenario files: one test per case, through solve, verify and render --------------

class BadScenarioCli : public CliTest, public ::testing::WithParamInterface<BadScenario> {};

TEST_P(BadScenarioCli, EveryCommandRejectsItNamingFileItemAndReason) {
  const BadScenario& c = GetParam();
  const std::string file = put("bad.json", c.text);
  std::vector<std::string> phrases{c.reason};
  if (!c.item.empty()) phrases.push_back(": " + c.item);

  const std::string svg = path("landing.svg");
  expect_rejected(run_landsite({"solve", file, "--target", "5,5", "--svg", svg, "--json"}), file,
                  phrases);
  expect_rejected(run_landsite({"verify", file, "--pose", "5,5,0", "--json"}), file, phrases);
  const std::string png = path("map.png");
  expect_rejected(run_landsite({"render", file, "-o", png}), file, phrases);
  EXPECT_EQ(entries(), std::vector<std::string>{"bad.json"}) << "an output was written";
}

INSTANTIATE_TEST_SUITE_P(AllCases, BadScenarioCli, ::testing::ValuesIn(bad_scenarios()),
                         [](const ::testing::TestParamInfo<BadScenario>& param) {
                           return param.param.name;
                         });

// ---- files that cannot be read ------------------------------------------------------------

TEST_F(CliTest, MissingScenarioFile) {
  const std::string file = path("missing.json");
  expect_rejected(run_landsite({"solve", file, "--svg", path("out.svg")}), file, {"no such file"});
  expect_rejected(run_landsite({"verify", file, "--pose", "1,1,0"}), file, {"no such file"});
  expect_rejected(run_landsite({"render", file, "-o", path("out.png")}), file, {"no such file"});
  EXPECT_TRUE(entries().empty());
}

TEST_F(CliTest, ScenarioIsADirectory) {
  std::filesystem::create_directories(dir_ / "maps.json");
  const std::string file = path("maps.json");
  expect_rejected(run_landsite({"solve", file, "--svg", path("out.svg")}), file,
                  {"is a directory"});
  expect_rejected(run_landsite({"render", file, "-o", path("out.svg")}), file, {"is a directory"});
  EXPECT_EQ(entries(), std::vector<std::string>{"maps.json"});
}

TEST_F(CliTest, UnreadableScenarioWithoutPermission) {
  // Root reads files whatever their permissions: under root the command runs as nobody, in a
  // folder nobody may enter but not write in (support/unprivileged.hpp).
  open_to_others(dir_);
  const std::string file = put("secret.json", valid_scenario_text());
  std::filesystem::permissions(file, std::filesystem::perms::none);
  expect_rejected(run_landsite_unprivileged({"solve", file, "--svg", path("out.svg")}), file,
                  {"ermission denied"});
  EXPECT_EQ(entries(), std::vector<std::string>{"secret.json"});
  // The same file readable: the refusal was the permission, not the path.
  std::filesystem::permissions(
      file, std::filesystem::perms::owner_read | std::filesystem::perms::others_read);
  EXPECT_EQ(run_landsite_unprivileged({"solve", file, "--json"}).exit_code, 0);
}

TEST_F(CliTest, UnreadableScenarioWhoseReadFails) {
  // /proc/self/mem opens but fails to read (EIO), even for root: a failing disk, in effect.
  expect_rejected(run_landsite({"solve", "/proc/self/mem", "--svg", path("out.svg")}),
                  "/proc/self/mem", {"cannot be read"});
  EXPECT_TRUE(entries().empty());
}

TEST_F(CliTest, ScenarioIsAnEndlessDevice) {
  expect_rejected(run_landsite({"solve", "/dev/zero"}), "/dev/zero", {"not a regular file"});
}

// ---- bad targets files --------------------------------------------------------------------

struct BadTargetsCase {
  const char* name;
  const char* text;
  const char* phrase;
};

class BadTargetsCli : public CliTest, public ::testing::WithParamInterface<BadTargetsCase> {};

TEST_P(BadTargetsCli, SolveRejectsItNamingFileLineAndReason) {
  const std::string scenario = put("map.json", valid_scenario_text());
  const std::string targets = put("targets.csv", GetParam().text);
  const ProcessResult r = run_landsite({"solve", scenario, "--targets", targets, "--json"});
  expect_rejected(r, targets, {GetParam().phrase});
  EXPECT_EQ(entries(), (std::vector<std::string>{"map.json", "targets.csv"}));
}

INSTANTIATE_TEST_SUITE_P(
    AllCases, BadTargetsCli,
    ::testing::Values(BadTargetsCase{"one_number", "5,5\n6\n", "line 2: expected x,y"},
                      BadTargetsCase{"three_numbers", "5,5,0\n", "line 1: expected x,y"},
                      BadTargetsCase{"not_a_number", "x,y\n5,5\n", "line 1: x 'x' is not a number"},
                      BadTargetsCase{"overflow", "5,5\n\n5,1e400\n", "line 3: y '1e400'"},
                      BadTargetsCase{"not_finite", "nan,5\n", "line 1: x 'nan' is not a finite"},
                      BadTargetsCase{"binary_junk", "\x89PNG\r\n\x1a\n", "line 1"},
                      BadTargetsCase{"empty", "", "no targets"},
                      BadTargetsCase{"only_comments", "# none\n\n", "no targets"}),
    [](const ::testing::TestParamInfo<BadTargetsCase>& param) {
      return std::string(param.param.name);
    });

TEST_F(CliTest, MissingTargetsFile) {
  const std::string scenario = put("map.json", valid_scenario_text());
  const std::string targets = path("missing.csv");
  expect_rejected(run_landsite({"solve", scenario, "--targets", targets}), targets,
                  {"no such file"});
}

// ---- bad usage ----------------------------------------------------------------------------

TEST_F(CliTest, UnknownOption) {
  const std::string scenario = put("map.json", valid_scenario_text());
  expect_usage_error(run_landsite({"solve", scenario, "--frobnicate"}), "--frobnicate");
  expect_usage_error(run_landsite({"verify", scenario, "--pose", "1,1,0", "--frobnicate"}),
                     "--frobnicate");
}

TEST_F(CliTest, UnknownSubcommandAndNoSubcommand) {
  expect_usage_error(run_landsite({"land"}));
  expect_usage_error(run_landsite({}));
}

TEST_F(CliTest, MalformedTarget) {
  const std::string scenario = put("map.json", valid_scenario_text());
  const std::string svg = path("out.svg");
  for (const char* target : {"5", "5,x", "5,5,5", "nan,5", "5,1e400", ",", "5;5"}) {
    SCOPED_TRACE(target);
    expect_usage_error(run_landsite({"solve", scenario, "--target", target, "--svg", svg}),
                       "--target");
  }
  for (const char* target : {"5", "5,x"}) {
    expect_usage_error(run_landsite({"render", scenario, "--target", target, "-o", svg}),
                       "--target");
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"map.json"});
}

TEST_F(CliTest, EmptyTargetIsAUsageError) {
  // `--target ""` was given, so it must be checked, not taken for "no --target".
  const std::string scenario = put("map.json", valid_scenario_text());
  expect_usage_error(run_landsite({"solve", scenario, "--target", "", "--svg", path("out.svg")}),
                     "--target");
  EXPECT_EQ(entries(), std::vector<std::string>{"map.json"});
}

TEST_F(CliTest, EveryEmptyOptionValueIsAUsageError) {
  // An option given with an empty value was given: it is checked, never taken for "absent".
  const std::string scenario = put("map.json", valid_scenario_text());
  const std::string svg = path("out.svg");
  expect_usage_error(run_landsite({"solve", scenario, "--targets", ""}), "--targets");
  expect_usage_error(run_landsite({"solve", scenario, "--svg", ""}), "--svg");
  expect_usage_error(run_landsite({"render", scenario, "--pose", "", "-o", svg}), "--pose");
  expect_usage_error(run_landsite({"render", scenario, "--target", "", "-o", svg}), "--target");
  EXPECT_EQ(entries(), std::vector<std::string>{"map.json"});
}

TEST_F(CliTest, MalformedPose) {
  const std::string scenario = put("map.json", valid_scenario_text());
  for (const char* pose : {"1,1", "1,1,x", "1,1,0,0", "inf,1,0"}) {
    SCOPED_TRACE(pose);
    expect_usage_error(run_landsite({"verify", scenario, "--pose", pose}), "--pose");
    expect_usage_error(run_landsite({"render", scenario, "--pose", pose, "-o", path("o.svg")}),
                       "--pose");
  }
  expect_usage_error(run_landsite({"verify", scenario}), "--pose");  // required
  EXPECT_EQ(entries(), std::vector<std::string>{"map.json"});
}

TEST_F(CliTest, BadOptionValues) {
  const std::string scenario = put("map.json", valid_scenario_text());
  expect_usage_error(run_landsite({"solve", scenario, "--method", "simplex"}), "simplex");
  expect_usage_error(run_landsite({"solve", scenario, "--headings", "0"}), "--headings");
  expect_usage_error(run_landsite({"solve", scenario, "--headings", "many"}), "--headings");
  const std::string targets = put("t.csv", "5,5\n");
  expect_usage_error(run_landsite({"solve", scenario, "--target", "5,5", "--targets", targets}),
                     "--target");
}

TEST_F(CliTest, RenderWithoutOutputOrWithAnUnknownFormat) {
  const std::string scenario = put("map.json", valid_scenario_text());
  expect_usage_error(run_landsite({"render", scenario}), "--output");
  const ProcessResult r = run_landsite({"render", scenario, "-o", path("map.bmp")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(path("map.bmp")), std::string::npos) << r.err;
  EXPECT_EQ(entries(), std::vector<std::string>{"map.json"});
}

}  // namespace
}  // namespace landsite::testing
