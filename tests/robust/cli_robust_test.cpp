// Landing errors through the real executable: robust solve and verify records, assess, and
// every bad value of the new options (exit 2 with a message, FORMATS.md "Exit codes").

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace landsite::testing {
namespace {

// A record's pose as a --pose argument, every digit kept (17 significant digits round-trip).
std::string full_pose(const nlohmann::json& pose) {
  char text[96];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", pose["x"].get<double>(),
                pose["y"].get<double>(), pose["theta"].get<double>());
  return text;
}

void expect_usage_error(const std::vector<std::string>& args) {
  const ProcessResult r = run_landsite(args);
  std::string joined;
  for (const auto& a : args) joined += a + " ";
  EXPECT_EQ(r.exit_code, 2) << joined << "\n" << r.err;
  EXPECT_NE(r.err.find("landsite: error:"), std::string::npos) << joined;
  EXPECT_TRUE(r.out.empty()) << joined;
}

TEST(RobustCli, BadValuesAreUsageErrors) {
  const std::string s = example_path("paper_map.json");
  for (const std::string d : {"-1,0.5", "0.5,-0.1", "nan,1", "1,nan", "1", "1,2,3,4", "a,b"}) {
    expect_usage_error({"solve", s, "--dispersion", d});
    expect_usage_error({"verify", s, "--pose", "6,8,0", "--dispersion", d});
  }
  for (const std::string h : {"180", "200", "-1", "nan"}) {
    expect_usage_error({"solve", s, "--heading-error", h});
  }
  for (const std::string sig : {"0.1,0.1,1", "0.1,0.1,-1.2", "-0.1,0.1", "nan,0.1"}) {
    expect_usage_error({"solve", s, "--sigma", sig, "--min-safe-probability", "0.9"});
    expect_usage_error({"assess", s, "--pose", "6,8,0", "--sigma", sig});
  }
  for (const std::string p : {"0", "1", "1.5", "-0.2", "nan"}) {
    expect_usage_error({"solve", s, "--sigma", "0.1,0.1", "--min-safe-probability", p});
  }
  expect_usage_error({"solve", s, "--min-safe-probability", "0.9"});
  expect_usage_error({"solve", s, "--sigma", "0.1,0.1"});
  expect_usage_error({"solve", s, "--sigma", "0.1,0.1", "--min-safe-probability", "0.9",
                      "--dispersion", "0.1,0.1"});
  expect_usage_error({"assess", s, "--pose", "6,8,0"});
  expect_usage_error({"assess", s, "--sigma", "0.1,0.1"});
  expect_usage_error({"assess", s, "--sigma", "0.1,0.1", "--pose", "6,8,0", "--target", "6,8"});
  expect_usage_error({"assess", s, "--sigma", "0.1,0.1", "--pose", "6,8,0", "--samples", "0"});
  expect_usage_error({"assess", s, "--sigma-heading", "190", "--pose", "6,8,0"});
}

TEST(RobustCli, SolveRecordCarriesTheBoundsAndVerifyAgrees) {
  const ProcessResult r = run_landsite({"solve", example_path("paper_map.json"), "--dispersion",
                                        "0.2,0.1,45", "--heading-error", "2", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["pose"].is_object());
  EXPECT_EQ(j["dispersion"], nlohmann::json({0.2, 0.1, 45.0}));
  EXPECT_DOUBLE_EQ(j["heading_error"].get<double>(), 2.0);
  // The pose as the record holds it (every digit): verified with the bounds it was solved for.
  const ProcessResult v =
      run_landsite({"verify", example_path("paper_map.json"), "--pose", full_pose(j["pose"]),
                    "--dispersion", "0.2,0.1,45", "--heading-error", "2", "--json"});
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  EXPECT_TRUE(nlohmann::json::parse(v.out)["robust"]["safe"].get<bool>());
  // The plain optimum is not robust.
  const ProcessResult plain = run_landsite({"solve", example_path("paper_map.json"), "--json"});
  const auto p = nlohmann::json::parse(plain.out);
  const ProcessResult vp =
      run_landsite({"verify", example_path("paper_map.json"), "--pose", full_pose(p["pose"]),
                    "--dispersion", "0.2,0.1,45", "--heading-error", "2", "--json"});
  EXPECT_EQ(vp.exit_code, 1) << vp.out;
}

TEST(RobustCli, AssessReportsTheIntervalAndConfirmsTheGuarantee) {
  const ProcessResult r = run_landsite(
      {"assess", example_path("paper_map.json"), "--target", "6,8.5", "--sigma", "0.08,0.05",
       "--sigma-heading", "1", "--min-safe-probability", "0.95", "--samples", "20000", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"].get<int>(), 20000);
  EXPECT_GE(j["solve"]["safe_probability_bound"].get<double>(), 0.95);
  EXPECT_GE(j["ci_high"].get<double>(), 0.95);
  EXPECT_LE(j["ci_low"].get<double>(), j["p_safe"].get<double>());
  // Deterministic for a seed, whatever the thread count.
  const std::vector<std::string> base = {"assess",    example_path("paper_map.json"),
                                         "--pose",    "6,8.4,1.38",
                                         "--sigma",   "0.2,0.2",
                                         "--samples", "30000",
                                         "--json"};
  auto one = base;
  one.insert(one.end(), {"--threads", "1"});
  auto two = base;
  two.insert(two.end(), {"--threads", "2"});
  EXPECT_EQ(nlohmann::json::parse(run_landsite(one).out)["safe"],
            nlohmann::json::parse(run_landsite(two).out)["safe"]);
}

}  // namespace
}  // namespace landsite::testing
