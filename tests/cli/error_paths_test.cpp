// Error paths of the command line that no other test takes: the campaign store's refusals
// (docs/campaigns.md "Output folder"), and a Monte Carlo run whose touchdown statistics have no
// sample. Each refusal exits 2 with one message naming the path and the reason, and leaves
// what was there as it was.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"

namespace landsite::testing {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// One map, six targets, chunks of three: two chunks, solved in well under a second.
const char* kPlan = R"({
  "name": "small",
  "maps": [{"name": "field", "generate": {"region": [0, 0, 20, 20], "count": 30, "r_max": 1.2},
            "seeds": [1, 1]}],
  "landers": [{"name": "paper", "from": "paper"}],
  "methods": ["circle"],
  "option_sets": [{"name": "bare"}],
  "targets": {"per_map": 6, "seed": 3},
  "chunk": 3
})";

// Every file under `dir` with its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  }
  return out;
}

// The table without its wall-time column (time_ms, the 18th), which differs between runs.
std::vector<std::string> rows_without_time(const std::string& table) {
  std::vector<std::string> rows;
  for (const std::string& line : lines_of(table)) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i) {
      if (i == line.size() || line[i] == ',') {
        fields.push_back(line.substr(start, i - start));
        start = i + 1;
      }
    }
    if (fields.size() > 17) fields[17].clear();
    std::string joined;
    for (const std::string& f : fields) joined += f + ",";
    rows.push_back(joined);
  }
  return rows;
}

class CampaignStoreCli : public CliTest {
 protected:
  void SetUp() override { plan_ = put("plan.json", kPlan); }
  ProcessResult campaign(const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"campaign", plan_, "--out", out.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_landsite(args);
  }
  // A finished run in `name`.
  fs::path finished(const std::string& name) {
    const fs::path out = dir_ / name;
    const ProcessResult r = campaign(out);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
  std::string plan_;
};

TEST_F(CampaignStoreCli, RefusesAFolderThatIsNotEmpty) {
  const fs::path out = dir_ / "taken";
  fs::create_directory(out);
  put("taken/notes.txt", "mine");
  expect_rejected(campaign(out), out.string(), {"exists and is not an empty folder"});
  EXPECT_EQ(contents(out), (std::map<std::string, std::string>{{"notes.txt", "mine"}}));
}

TEST_F(CampaignStoreCli, RefusesAFolderWhoseParentIsMissing) {
  const fs::path out = dir_ / "no" / "such" / "out";
  expect_rejected(campaign(out), out.string(), {"its parent folder does not exist"});
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

TEST_F(CampaignStoreCli, ResumeRefusesADamagedCampaignJson) {
  const fs::path out = finished("run");
  put("run/campaign.json", "{\"plan_hash\": ");
  const auto before = contents(out);
  expect_rejected(campaign(out, {"--resume"}), out.string(),
                  {"--resume: campaign.json is damaged"});
  EXPECT_EQ(contents(out), before) << "the refused folder was changed";
}

TEST_F(CampaignStoreCli, ResumeDoesNotAcceptAChunkWithARowMissing) {
  const fs::path reference = finished("reference");
  const fs::path out = finished("run");
  const fs::path chunk = out / "chunks" / "0000000.csv";
  const std::vector<std::string> rows = lines_of(slurp(chunk));
  ASSERT_EQ(rows.size(), 3U);
  put("run/chunks/0000000.csv", rows[0] + "\n" + rows[2] + "\n");  // trial 1 lost
  const ProcessResult r = campaign(out, {"--resume"});
  // The chunk is redone (the table is whole again: every trial once) or the resume is refused
  // naming the chunk; never is the short chunk taken as it is.
  if (r.exit_code == 2) {
    EXPECT_NE(r.err.find("chunk"), std::string::npos) << r.err;
    return;
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines_of(slurp(chunk)).size(), 3U);
  EXPECT_EQ(rows_without_time(slurp(out / "trials.csv")),
            rows_without_time(slurp(reference / "trials.csv")));
  const Json progress = Json::parse(slurp(out / "progress.json"));
  EXPECT_EQ(progress["trials_this_session"], 3);  // that chunk's trials, no other
}

// ---- statistics of no sample ----------------------------------------------------------------

TEST_F(CliTest, MontecarloWithNoPoseHasNoTouchdownStatistics) {
  // Every target blocked: no pose, so no touchdown to count. The Wilson interval of zero
  // samples says nothing: the summary holds nulls, the report dashes, never a made-up 0 or 1.
  const std::string map = put("blocked.json", R"({"region": {"min": [0, 0], "max": [10, 10]},
    "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
    "hazards": [[[-1, -1], [11, -1], [11, 11], [-1, 11]]]})");
  const ProcessResult r =
      run_landsite({"montecarlo", map, "--trials", "3", "--jobs", "1", "--methods", "exact",
                    "--sigma", "0.1,0.1", "--out", path("mc"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json summary = Json::parse(slurp(path("mc") + "/summary.json"));
  const Json& exact = summary.at("touchdown_errors").at("per_method").at("exact");
  EXPECT_EQ(exact.at("trials"), 3);
  EXPECT_EQ(exact.at("touchdowns"), 0);
  EXPECT_EQ(exact.at("safe"), 0);
  for (const char* field : {"p_safe", "ci_low", "ci_high"}) {
    EXPECT_TRUE(exact.at(field).is_null()) << field << ": " << exact.dump();
  }
  EXPECT_NE(slurp(path("mc") + "/report.md").find("| exact | 0 | 0 | - | [-, -] |"),
            std::string::npos);
}

}  // namespace
}  // namespace landsite::testing
