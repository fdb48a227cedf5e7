// `landsite campaign --resume` on a folder whose chunk files were damaged (docs/campaigns.md
// "Resuming"): a chunk with a trial's row duplicated over another's, rows of another chunk,
// garbage rows, a field that does not parse or a missing row is run again with a warning naming
// the file, and the campaign ends with the table of a clean run; temporary files a killed run
// left in chunks/ are removed.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "campaign/tables.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using landsite::testing::fields_of;
using landsite::testing::lines_of;
using landsite::testing::ProcessResult;
using landsite::testing::run_landsite;
using landsite::testing::slurp;
using landsite::testing::without_timing;

// One generated map, 12 targets in chunks of 3: 4 chunks of 3 trials x 2 methods = 6 rows each.
const char* kPlan = R"({
  "name": "resume",
  "maps": [{"name": "field", "generate": {"region": [0, 0, 20, 20], "count": 30, "r_max": 1.2},
            "seeds": [4, 4]}],
  "landers": [{"name": "paper", "from": "paper"}],
  "methods": ["exact", "circle"],
  "option_sets": [{"name": "bare"}],
  "targets": {"per_map": 12, "seed": 5},
  "chunk": 3
})";

constexpr std::size_t kRowsPerChunk = 6;

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

std::string join(const std::vector<std::string>& rows) {
  std::string out;
  for (const std::string& r : rows) out += r + "\n";
  return out;
}

class CampaignResume : public ::testing::Test {
 protected:
  void SetUp() override {
    plan_ = tmp_.write("plan.json", kPlan);
    const ProcessResult r = run_landsite({"campaign", plan_.string(), "--out", clean_.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    clean_table_ = slurp(clean_ / "trials.csv");
    ASSERT_EQ(lines_of(clean_table_).size(), 1 + 4 * kRowsPerChunk);
    fs::copy(clean_, out_, fs::copy_options::recursive);
  }

  fs::path chunk(std::size_t id) const {
    return out_ / "chunks" / ("000000" + std::to_string(id) + ".csv");
  }
  std::vector<std::string> rows_of(std::size_t id) const { return lines_of(slurp(chunk(id))); }

  // Resumes the damaged copy: it must warn about `id`'s file, run it again and end with the
  // clean run's table (timings aside).
  void expect_redone(std::size_t id) {
    const ProcessResult r =
        run_landsite({"campaign", plan_.string(), "--out", out_.string(), "--resume"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(chunk(id).filename().string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("run again"), std::string::npos) << r.err;
    EXPECT_EQ(without_timing(slurp(out_ / "trials.csv")), without_timing(clean_table_));
    EXPECT_EQ(lines_of(slurp(chunk(id))).size(), kRowsPerChunk);
  }

  landsite::testing::TempDir tmp_;
  const fs::path root_ = tmp_.path();
  const fs::path clean_ = root_ / "clean";
  const fs::path out_ = root_ / "damaged";
  fs::path plan_;
  std::string clean_table_;
};

TEST_F(CampaignResume, ATrialDuplicatedOverAnotherIsRunAgain) {
  std::vector<std::string> rows = rows_of(2);
  ASSERT_EQ(rows.size(), kRowsPerChunk);
  // The second trial's rows become copies of the first's: the count stays, a trial is missing.
  rows[2] = rows[0];
  rows[3] = rows[1];
  write_text(chunk(2), join(rows));
  expect_redone(2);
}

TEST_F(CampaignResume, RowsOfAnotherChunkAreRunAgain) {
  write_text(chunk(1), slurp(chunk(3)));
  expect_redone(1);
}

TEST_F(CampaignResume, GarbageRowsAreRunAgain) {
  write_text(chunk(0), join(std::vector<std::string>(kRowsPerChunk, "not,a,row")));
  expect_redone(0);
}

TEST_F(CampaignResume, AFieldThatDoesNotParseIsRunAgain) {
  std::vector<std::string> rows = rows_of(3);
  std::vector<std::string> fields = fields_of(rows[4]);
  ASSERT_GT(fields.size(), 17u);
  fields[17] = "fast";  // time_ms
  std::string row;
  for (std::size_t i = 0; i < fields.size(); ++i) row += (i ? "," : "") + fields[i];
  rows[4] = row;
  write_text(chunk(3), join(rows));
  expect_redone(3);
}

TEST_F(CampaignResume, AMissingRowIsRunAgain) {
  std::vector<std::string> rows = rows_of(1);
  rows.pop_back();
  write_text(chunk(1), join(rows));
  expect_redone(1);
}

TEST_F(CampaignResume, AnIntactFolderRunsNothingAndWarnsOfNothing) {
  const ProcessResult r =
      run_landsite({"campaign", plan_.string(), "--out", out_.string(), "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out_ / "trials.csv"), clean_table_);
}

TEST_F(CampaignResume, TemporaryFilesOfAKilledRunAreRemoved) {
  // The names io's atomic write gives its temporary files, left when a run dies before rename.
  const fs::path left = out_ / "chunks" / ".0000002.csv.tmp-4242-123456-0";
  const fs::path progress = out_ / ".progress.json.tmp-4242-123457-0";
  write_text(left, "half a chunk");
  write_text(progress, "{");
  const fs::path kept = out_ / "chunks" / "notes.txt";  // not a temporary file: stays
  write_text(kept, "mine");
  const ProcessResult r =
      run_landsite({"campaign", plan_.string(), "--out", out_.string(), "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(left));
  EXPECT_FALSE(fs::exists(progress));
  EXPECT_TRUE(fs::exists(kept));
  EXPECT_EQ(slurp(out_ / "trials.csv"), clean_table_);
}

}  // namespace
