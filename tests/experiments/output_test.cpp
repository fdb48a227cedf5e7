// The output side: bins, trials.csv and summary.json, the files of a run, and folders written as a
// whole (or not at all).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/folder.hpp"
#include "experiments/montecarlo.hpp"
#include "experiments/montecarlo_report.hpp"
#include "experiments/plots.hpp"
#include "experiments/summary_json.hpp"
#include "experiments/trials_csv.hpp"
#include "landsite/io.hpp"
#include "support/maps.hpp"

namespace landsite::experiments {
namespace {

namespace fs = std::filesystem;

using testing::load_paper_map;
using testing::slurp;

// A fresh folder per test, removed afterwards.
class ExperimentsFolder : public ::testing::Test {
 protected:
  // Every name in root_ (to see that no temporary folder was left behind).
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(root_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  testing::TempDir tmp_;
  const fs::path root_ = tmp_.path();
};

TEST(ExperimentsBins, NiceWidthsFromZero) {
  const std::vector<double> v{0.2, 0.7, 1.4, 3.9};
  const BinSpec b = choose_bins(v, 4, true);
  EXPECT_DOUBLE_EQ(b.lo, 0.0);
  EXPECT_DOUBLE_EQ(b.width, 1.0);  // 3.9 / 4 rounded up to 1
  EXPECT_EQ(b.count, 4U);
  EXPECT_EQ(bin_counts(v, b), (std::vector<std::size_t>{2, 1, 0, 1}));
}

TEST(ExperimentsBins, NegativeValuesTopEdgeAndClamping) {
  const std::vector<double> v{-3.0, -0.5, 0.0, 4.0};
  const BinSpec b = choose_bins(v, 3, false);  // span 7 / 3 -> width 5
  EXPECT_DOUBLE_EQ(b.width, 5.0);
  EXPECT_DOUBLE_EQ(b.lo, -5.0);
  EXPECT_EQ(b.count, 2U);  // [-5, 0), [0, 5]
  EXPECT_EQ(bin_counts(v, b), (std::vector<std::size_t>{2, 2}));
  const BinSpec narrow{0.0, 1.0, 2};
  EXPECT_EQ(bin_counts(v, narrow), (std::vector<std::size_t>{1, 0}));  // 0 only; others outside
  EXPECT_EQ(bin_counts(v, narrow, true), (std::vector<std::size_t>{3, 1}));
}

TEST(ExperimentsBins, EmptyAndConstantSamples) {
  EXPECT_EQ(choose_bins(std::vector<double>{}, 10, true).count, 1U);
  const std::vector<double> same{2.5, 2.5};
  const BinSpec b = choose_bins(same, 10, false);
  EXPECT_EQ(bin_counts(same, b), (std::vector<std::size_t>{2}));
}

// trials.csv without its time_ms column.
std::string csv_without_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  int time_column = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (time_column < 0) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i] == "time_ms") time_column = static_cast<int>(i);
      }
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (static_cast<int>(i) != time_column) out += fields[i] + ";";
    }
    out += "\n";
  }
  return out;
}

// summary.json without every key that names a time.
nlohmann::json without_times(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key().find("time") == std::string::npos) out[it.key()] = without_times(it.value());
    }
    return out;
  }
  if (j.is_array()) {
    for (auto& e : j) e = without_times(e);
  }
  return j;
}

MonteCarloConfig small_config(unsigned jobs) {
  MonteCarloConfig c;
  c.scenario_path = "examples/paper_map.json";
  c.trials = 30;
  c.seed = 11;
  c.methods = {Method::kSweep, Method::kCircle};
  c.settings.headings = 24;
  c.jobs = jobs;
  c.drawn_trials = 3;
  return c;
}

TEST(ExperimentsRecords, CsvAndSummaryAreTheSameForOneAndTwoThreads) {
  Scenario s;
  ASSERT_TRUE(load_paper_map(s));
  const auto a = run_monte_carlo(s, small_config(1));
  const auto b = run_monte_carlo(s, small_config(2));
  ASSERT_TRUE(a && b);
  const std::string csv_a = trials_csv(a->grid);
  const std::string csv_b = trials_csv(b->grid);
  EXPECT_EQ(csv_without_times(csv_a), csv_without_times(csv_b));
  // Header, then one row per trial and method.
  const auto rows = std::count(csv_a.begin(), csv_a.end(), '\n');
  EXPECT_EQ(rows, 1 + 30 * 2);
  EXPECT_EQ(csv_a.rfind("trial,target_x,target_y,method,status,x,y,theta,offset,offset_pct,"
                        "clearance,time_ms,bound",
                        0),
            0U);
  const auto ja = nlohmann::json::parse(summary_json(s, small_config(1), *a));
  const auto jb = nlohmann::json::parse(summary_json(s, small_config(2), *b));
  EXPECT_EQ(without_times(ja).dump(), without_times(jb).dump());
  EXPECT_EQ(ja["trials"], 30);
  EXPECT_EQ(ja["per_method"]["sweep"]["trials"], 30);
  EXPECT_EQ(ja["time_measurement"]["jobs"], 1);
}

TEST(ExperimentsRecords, CsvRowsCarryTheResults) {
  Scenario s;
  ASSERT_TRUE(load_paper_map(s));
  TrialGrid g;
  g.targets = {{1.5, 2.25}};
  g.methods = {Method::kSweep};
  SolveResult r;
  r.method = Method::kSweep;
  r.status = Status::kFeasible;
  r.pose = Pose2{{1.0, 2.0}, 0.5};
  r.offset = 0.25;
  r.offset_pct = 1.25;
  r.clearance = 0.0;
  r.time_ms = 1.23456;
  r.set_counter("headings", 360);
  g.results = {r};
  EXPECT_EQ(trials_csv(g),
            "trial,target_x,target_y,method,status,x,y,theta,offset,offset_pct,clearance,time_ms,"
            "bound,headings\n0,1.5,2.25,sweep,feasible,1,2,0.5,0.25,1.25,0,1.235,,360\n");
  g.results[0] = SolveResult{};
  g.results[0].status = Status::kNoSolution;
  EXPECT_EQ(trials_csv(g),
            "trial,target_x,target_y,method,status,x,y,theta,offset,offset_pct,clearance,time_ms,"
            "bound\n0,1.5,2.25,sweep,no_solution,,,,,,,0.000,\n");
}

TEST_F(ExperimentsFolder, MonteCarloFilesAreAllWritten) {
  Scenario s;
  ASSERT_TRUE(load_paper_map(s));
  const MonteCarloConfig config = small_config(2);
  const auto run = run_monte_carlo(s, config);
  ASSERT_TRUE(run.has_value());
  const fs::path out = root_ / "mc";
  ASSERT_TRUE(write_folder_atomically(out, [&](const fs::path& dir) {
                return write_monte_carlo_files(s, config, *run, dir);
              }).has_value());
  for (const char* f : {"trials.csv", "summary.json", "report.md", "offsets.png",
                        "paired_sweep_circle.png", kMarkerFile}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  EXPECT_EQ(slurp(out / "offsets.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("| sweep |"), std::string::npos);
  EXPECT_NE(report.find("machine:"), std::string::npos);
  EXPECT_NE(report.find("![offsets.png](offsets.png)"), std::string::npos);
  EXPECT_EQ(slurp(out / "trials.csv"), trials_csv(run->grid));
  // Only the result folder is left: no temporary folder beside it.
  EXPECT_EQ(names(), std::vector<std::string>{"mc"});
}

TEST_F(ExperimentsFolder, AFailedFillLeavesNothing) {
  const fs::path out = root_ / "out";
  const auto err = write_folder_atomically(out, [](const fs::path& dir) -> Expected<void> {
    std::ofstream(dir / "half.txt") << "half";
    return make_error(ErrorCode::kIo, "x", "simulated failure");
  });
  ASSERT_FALSE(err.has_value());
  EXPECT_EQ(err.error().detail, "simulated failure");
  EXPECT_TRUE(names().empty());
}

TEST_F(ExperimentsFolder, AFailedFillKeepsThePreviousResults) {
  const fs::path out = root_ / "out";
  ASSERT_TRUE(write_folder_atomically(out, [](const fs::path& dir) -> Expected<void> {
                std::ofstream(dir / "old.txt") << "old";
                return {};
              }).has_value());
  ASSERT_FALSE(write_folder_atomically(out, [](const fs::path& dir) -> Expected<void> {
                 std::ofstream(dir / "new.txt") << "new";
                 return make_error(ErrorCode::kIo, "", "simulated failure");
               }).has_value());
  EXPECT_EQ(slurp(out / "old.txt"), "old");
  EXPECT_FALSE(fs::exists(out / "new.txt"));
  EXPECT_EQ(names(), std::vector<std::string>{"out"});
}

TEST_F(ExperimentsFolder, ARunReplacesItsOwnEarlierFolderWhole) {
  const fs::path out = root_ / "out";
  const auto write = [&](const char* name) {
    return write_folder_atomically(out, [name](const fs::path& dir) -> Expected<void> {
      std::ofstream(dir / name) << name;
      return {};
    });
  };
  ASSERT_TRUE(write("first.txt").has_value());
  ASSERT_TRUE(write("second.txt").has_value());
  EXPECT_FALSE(fs::exists(out / "first.txt"));  // replaced, not merged
  EXPECT_EQ(slurp(out / "second.txt"), "second.txt");
  EXPECT_EQ(names(), std::vector<std::string>{"out"});
}

TEST_F(ExperimentsFolder, ForeignFoldersAndFilesAreNeverReplaced) {
  const fs::path foreign = root_ / "mine";
  fs::create_directories(foreign);
  std::ofstream(foreign / "thesis.tex") << "precious";
  const auto err = check_output_folder(foreign);
  ASSERT_FALSE(err.has_value());
  EXPECT_EQ(err.error().code, ErrorCode::kUsage);
  bool called = false;
  EXPECT_FALSE(write_folder_atomically(foreign, [&](const fs::path&) -> Expected<void> {
                 called = true;
                 return {};
               }).has_value());
  EXPECT_FALSE(called);
  EXPECT_EQ(slurp(foreign / "thesis.tex"), "precious");

  std::ofstream(root_ / "file") << "x";
  EXPECT_FALSE(check_output_folder(root_ / "file").has_value());
  EXPECT_FALSE(check_output_folder(root_ / "missing" / "out").has_value());
  EXPECT_FALSE(check_output_folder("").has_value());
  EXPECT_FALSE(check_output_folder(root_ / "..").has_value());
  // An empty folder may be used.
  fs::create_directories(root_ / "empty");
  EXPECT_TRUE(check_output_folder(root_ / "empty").has_value());
  EXPECT_TRUE(write_folder_atomically(root_ / "empty", [](const fs::path& dir) {
                std::ofstream(dir / "a") << "a";
                return Expected<void>{};
              }).has_value());
  EXPECT_TRUE(fs::exists(root_ / "empty" / "a"));
}

TEST(ExperimentsMachine, NamesCpuCoresAndCompiler) {
  const std::string m = describe_machine();
  EXPECT_NE(m.find("logical cores"), std::string::npos);
  EXPECT_NE(m.find("GCC"), std::string::npos);
}

TEST(ExperimentsPlots, IntervalPlotWritesAPngAndChecksItsSeries) {
  const testing::TempDir tmp;
  const fs::path& dir = tmp.path();
  const std::vector<std::string> cells{"10 boulders", "20 boulders", "40 boulders"};
  const std::vector<IntervalSeries> series{
      {"exact", 0x2ca02c, {1.0, 2.0, kNaN}, {0.5, 1.5, kNaN}, {1.5, 2.5, kNaN}},
      {"circle", 0x9467bd, {2.0, 4.0, 8.0}, {1.0, 3.0, 6.0}, {3.0, 5.0, 10.0}}};
  ASSERT_TRUE(
      write_interval_plot_png(dir / "cells.png", "cells", "rate, %", cells, series).has_value());
  EXPECT_EQ(slurp(dir / "cells.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
  const std::vector<IntervalSeries> short_series{{"exact", 0x2ca02c, {1.0}, {0.5}, {1.5}}};
  EXPECT_FALSE(
      write_interval_plot_png(dir / "bad.png", "cells", "rate", cells, short_series).has_value());
  EXPECT_FALSE(write_interval_plot_png(dir / "bad.png", "cells", "rate", {}, series).has_value());
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace landsite::experiments
