// A campaign with two landers on one map (docs/campaigns.md "Chunks": a Planner is kept while
// consecutive chunks share their map and lander): every row of the trials table equals a fresh
// solve, by a Planner of its own, of the row's target on the map with the row's lander.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "campaign/tables.hpp"
#include "landsite/io.hpp"
#include "landsite/solve.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using landsite::testing::fields_of;
using landsite::testing::lines_of;
using landsite::testing::slurp;

// Boulders on a 20 x 20 map; the map's own lander is a unit square, the other a long bar, so
// that the two need different poses near the boulders.
const char* kHazards = R"("hazards": [
    [[3, 3], [5, 3], [5, 5], [3, 5]], [[8, 2], [10, 2], [10, 4], [8, 4]],
    [[13, 4], [15, 4], [15, 6], [13, 6]], [[4, 9], [6, 9], [6, 11], [4, 11]],
    [[9, 8], [11, 8], [11, 10], [9, 10]], [[14, 10], [16, 10], [16, 12], [14, 12]],
    [[3, 14], [5, 14], [5, 16], [3, 16]], [[9, 14], [11, 14], [11, 16], [9, 16]],
    [[14, 15], [16, 15], [16, 17], [14, 17]], [[7, 5.5], [8, 5.5], [8, 6.5], [7, 6.5]]])";
const char* kSquare = "[[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]]";
const char* kBar = "[[[-2.5, -0.3], [2.5, -0.3], [2.5, 0.3], [-2.5, 0.3]]]";

std::string scenario_text(const char* lander) {
  return fmt::format(R"({{"region": {{"min": [0, 0], "max": [20, 20]}}, "lander": {}, {}}})",
                     lander, kHazards);
}

std::string num(double v) { return fmt::format("{}", v); }

TEST(CampaignLanders, EveryRowEqualsAFreshSolveWithItsLander) {
  landsite::testing::TempDir tmp;
  const fs::path map = tmp.write("map.json", scenario_text(kSquare));
  const fs::path plan = tmp.write("plan.json", fmt::format(R"({{
    "name": "two landers",
    "maps": [{{"name": "boulders", "scenario": "map.json"}}],
    "landers": [{{"name": "square", "from": "map"}}, {{"name": "bar", "pieces": {}}}],
    "methods": ["exact", "circle"],
    "option_sets": [{{"name": "bare"}}],
    "targets": {{"per_map": 8, "seed": 11}},
    "chunk": 4
  }})",
                                                           kBar));
  const fs::path out = tmp.path() / "out";
  const landsite::testing::ProcessResult run = landsite::testing::run_landsite(
      {"campaign", plan.string(), "--out", out.string(), "--jobs", "1"});
  ASSERT_EQ(run.exit_code, 0) << run.err;

  // The reference: each lander's scenario read from a file of its own, one Planner per row.
  std::map<std::string, landsite::Scenario> scenarios;
  for (const auto& [name, lander] : {std::pair{"square", kSquare}, std::pair{"bar", kBar}}) {
    auto loaded =
        landsite::load_scenario(tmp.write(std::string(name) + ".json", scenario_text(lander)));
    ASSERT_TRUE(loaded) << loaded.error().message();
    scenarios.emplace(name, loaded->scenario);
  }
  const std::vector<std::string> rows = lines_of(slurp(out / "trials.csv"));
  ASSERT_EQ(rows.size(), 1u + 2 * 8 * 2);
  std::map<std::string, std::size_t> checked;
  std::map<std::string, std::string> pose_of;  // "target method" -> square's pose
  std::size_t differ = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string> f = fields_of(rows[i]);
    ASSERT_GE(f.size(), 14u) << rows[i];
    const std::string& lander = f[5];
    ASSERT_EQ(scenarios.count(lander), 1u) << rows[i];
    const landsite::Vec2 target{std::strtod(f[7].c_str(), nullptr),
                                std::strtod(f[8].c_str(), nullptr)};
    landsite::SolveSettings settings;
    const auto method = landsite::parse_method(f[9]);
    ASSERT_TRUE(method) << rows[i];
    settings.method = *method;
    landsite::Planner fresh(scenarios.at(lander));
    const landsite::SolveResult want = fresh.solve(target, settings);
    EXPECT_EQ(f[10], landsite::to_string(want.status)) << rows[i];
    ASSERT_TRUE(want.pose.has_value()) << rows[i];
    const std::string pose =
        num(want.pose->t.x) + "," + num(want.pose->t.y) + "," + num(want.pose->theta);
    EXPECT_EQ(f[11] + "," + f[12] + "," + f[13], pose) << rows[i];
    ++checked[lander];
    const std::string key = f[2] + " " + f[9];
    if (lander == "square") {
      pose_of[key] = pose;
    } else if (pose_of.count(key) != 0 && pose_of[key] != pose) {
      ++differ;
    }
  }
  EXPECT_EQ(checked["square"], 16u);
  EXPECT_EQ(checked["bar"], 16u);
  // The landers must need different poses somewhere, or the check above could not tell them
  // apart.
  EXPECT_GE(differ, 4u);
}

}  // namespace
