// The command line's answers to a missing or unknown subcommand and to bad numbers, and angles
// given in degrees coming back as given (FORMATS.md "Exit codes", "Solve options").

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "landsite/touchdown_errors.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace landsite {
namespace {

using testing::ProcessResult;
using testing::run_landsite;

const std::vector<std::string> kSubcommands = {
    "solve",      "verify",  "render",  "generate", "export-miqp", "montecarlo",
    "experiment", "convert", "terrain", "serve",    "campaign",    "assess"};

TEST(Usage, NoArgumentsPrintsTheUsageAndEverySubcommand) {
  const ProcessResult r = run_landsite({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("Usage"), std::string::npos) << r.err;
  for (const std::string& name : kSubcommands) {
    EXPECT_NE(r.err.find("  " + name + " "), std::string::npos) << name << " in\n" << r.err;
  }
  EXPECT_EQ(r.err.find("A subcommand is required"), std::string::npos) << r.err;
}

TEST(Usage, AnUnknownSubcommandIsNamed) {
  const ProcessResult r = run_landsite({"sovle", "map.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'sovle' is not a subcommand"), std::string::npos) << r.err;
  for (const std::string& name : kSubcommands) {
    EXPECT_NE(r.err.find(name), std::string::npos) << name << " in\n" << r.err;
  }
  // A known one, and an option before any, still reach the parser.
  EXPECT_EQ(run_landsite({"--version"}).exit_code, 0);
  EXPECT_EQ(run_landsite({"solve", "--help"}).exit_code, 0);
}

// A bad positive number gets one short line naming the option, the value and what is wanted,
// not CLI11's range up to DBL_MAX. (serve's --time-limit is read as solve reads it, with
// solve's words: "must be positive, not 0", "'nan' is not a finite number".)
void expect_short_refusal(const ProcessResult& r, const std::string& option,
                          const std::string& value) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(value), std::string::npos) << r.err;
  const bool says_why =
      r.err.find("positive") != std::string::npos || r.err.find("finite") != std::string::npos;
  EXPECT_TRUE(says_why) << r.err;
  EXPECT_LT(r.err.size(), 160u) << r.err;
}

TEST(Usage, ANonPositiveNumberIsRefusedInOneShortLine) {
  for (const std::string v : {"0", "-1", "nan", "1e400", "2s"}) {
    expect_short_refusal(run_landsite({"serve", "--time-limit", v}), "--time-limit", v);
    expect_short_refusal(run_landsite({"export-miqp", "--big-m", v, "-o", "x.lp"}), "--big-m", v);
  }
}

TEST(Degrees, AnAngleGivenInDegreesComesBackAsGiven) {
  // The options read degrees as d * kRadPerDeg (src/core/options.cpp).
  std::vector<double> given;
  for (int d = -360; d <= 360; ++d) given.push_back(d);
  for (double d : {0.1, 12.5, 33.3, 1e-3, 179.99, 0.123456789}) given.push_back(d);
  for (double d : given) EXPECT_EQ(degrees_of(d * kRadPerDeg), d) << d;

  EXPECT_DOUBLE_EQ(degrees_of(1.0), 180.0 / kPi);
}

TEST(Degrees, TheRecordHoldsTheDispersionAngleAsGiven) {
  testing::TempDir tmp;
  const std::filesystem::path map =
      tmp.write("map.json", R"({"region": {"min": [0, 0], "max": [20, 20]},
        "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
        "hazards": [[[3, 3], [5, 3], [5, 5], [3, 5]]], "target": [4, 4]})");
  const ProcessResult r = run_landsite({"solve", map.string(), "--method", "circle", "--dispersion",
                                        "0.5,0.3,30", "--heading-error", "7", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json record = nlohmann::json::parse(r.out);
  EXPECT_EQ(record["dispersion"][2].get<double>(), 30.0) << r.out;
  EXPECT_EQ(record["heading_error"].get<double>(), 7.0) << r.out;
  EXPECT_NE(r.out.find("30"), std::string::npos);
  EXPECT_EQ(r.out.find("29.99999"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace landsite
