// `landsite montecarlo` and `landsite experiment` through the real executable: bad arguments exit
// with 2 and write nothing; a good run writes its folder, the same for one and two threads.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/maps.hpp"
#include "support/process.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

using landsite::testing::example_path;
using landsite::testing::slurp;

class ExperimentsCli : public ::testing::Test {
 protected:
  // Runs landsite with `args`; stdout and stderr go to files (not a terminal, so no progress
  // bar), stdin is /dev/null.
  Outcome landsite(std::vector<std::string> args) {
    const fs::path out = root_ / ".stdout";
    const fs::path err = root_ / ".stderr";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const std::string exe = landsite::testing::landsite_exe();
    args.insert(args.begin(), exe);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    Outcome r;
    if (::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ) == 0) {
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    }
    posix_spawn_file_actions_destroy(&actions);
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  // Names in root_, to check that a failed command wrote nothing.
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : fs::directory_iterator(root_)) n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
  }

  std::string map() const { return example_path("paper_map.json"); }
  landsite::testing::TempDir tmp_;
  const fs::path root_ = tmp_.path();
};

TEST_F(ExperimentsCli, BadMontecarloArgumentsExitTwoAndWriteNothing) {
  const std::string out = (root_ / "out").string();
  const std::vector<std::vector<std::string>> bad = {
      {"montecarlo", map(), "--trials", "0", "--out", out},
      {"montecarlo", map(), "--trials", "-5", "--out", out},
      {"montecarlo", map(), "--trials", "ten", "--out", out},
      {"montecarlo", map(), "--methods", "exact,miqp", "--out", out},
      {"montecarlo", map(), "--methods", "sweep,sweep", "--out", out},
      {"montecarlo", map(), "--methods", "", "--out", out},
      {"montecarlo", map(), "--jobs", "0", "--out", out},
      {"montecarlo", map(), "--seed", "-1", "--out", out},
      {"montecarlo", map(), "--axes", "diagonal", "--out", out},
      {"montecarlo", map(), "--trials", "3"},  // no --out
      {"montecarlo", map(), "--trials", "3", "--out", (root_ / "no" / "such" / "dir").string()},
      {"montecarlo", (root_ / "missing.json").string(), "--trials", "3", "--out", out},
      {"montecarlo", map(), "--trials", "3", "--out", out, "--no-such-option"},
      {"experiment"},
      {"experiment", "grid"},  // no --out
      {"experiment", "grid", "--target", "1,x", "--out", out},
      {"experiment", "table1", "--dense", "1", "--out", out},
      {"experiment", "table1", "--methods", "fine,best", "--out", out},
      {"experiment", "paper", "--trials", "0", "--out", out},
      {"experiment", "paper", "--out", out, "--doc", (root_ / "no" / "doc.md").string()},
  };
  for (const auto& args : bad) {
    std::string shown;
    for (const auto& a : args) shown += a + " ";
    const Outcome r = landsite(args);
    EXPECT_EQ(r.exit_code, 2) << shown << "\n" << r.err;
    EXPECT_NE(r.err.find("landsite: error:"), std::string::npos) << shown << "\n" << r.err;
    EXPECT_TRUE(names().empty()) << shown;
  }
}

TEST_F(ExperimentsCli, AForeignOutputFolderIsRefusedAndKept) {
  fs::create_directories(root_ / "notes");
  std::ofstream(root_ / "notes" / "keep.txt") << "keep";
  const Outcome r = landsite({"montecarlo", map(), "--trials", "2", "--methods", "sweep", "--out",
                              (root_ / "notes").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("refusing"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(root_ / "notes" / "keep.txt"), "keep");
  EXPECT_EQ(names(), std::vector<std::string>{"notes"});
}

// trials.csv without its time_ms column.
std::string without_time_column(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::size_t time_column = std::string::npos;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (time_column == std::string::npos) {
      time_column = static_cast<std::size_t>(std::find(fields.begin(), fields.end(), "time_ms") -
                                             fields.begin());
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i != time_column) out += fields[i] + ",";
    }
    out += "\n";
  }
  return out;
}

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

TEST_F(ExperimentsCli, SameSeedSameOutputForOneAndTwoJobs) {
  const auto run = [&](const char* jobs, const std::string& out) {
    return landsite({"montecarlo", map(), "--trials", "40", "--seed", "5", "--methods",
                     "sweep,circle", "--headings", "36", "--jobs", jobs, "--out", out});
  };
  const Outcome one = run("1", (root_ / "one").string());
  const Outcome two = run("2", (root_ / "two").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  // stderr is not a terminal here: no progress bar, nothing at all.
  EXPECT_EQ(one.err, "");
  EXPECT_EQ(two.err, "");
  const fs::path a = root_ / "one";
  const fs::path b = root_ / "two";
  EXPECT_EQ(without_time_column(slurp(a / "trials.csv")),
            without_time_column(slurp(b / "trials.csv")));
  EXPECT_EQ(without_times(nlohmann::json::parse(slurp(a / "summary.json"))).dump(),
            without_times(nlohmann::json::parse(slurp(b / "summary.json"))).dump());
  // Offsets do not depend on timing, so neither does their figure, byte for byte.
  EXPECT_EQ(slurp(a / "offsets.png"), slurp(b / "offsets.png"));
  for (const char* f : {"report.md", "paired_sweep_circle.png", ".landsite-output"}) {
    EXPECT_TRUE(fs::is_regular_file(a / f)) << f;
  }
  // Running again over its own folder replaces it.
  const Outcome again = run("2", (root_ / "one").string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(names(), (std::vector<std::string>{"one", "two"}));
}

TEST_F(ExperimentsCli, GridExperimentWritesThePictureAndTheOffsets) {
  const Outcome r = landsite(
      {"experiment", "grid", "--methods", "sweep,circle", "--out", (root_ / "grid").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sweep"), std::string::npos);
  EXPECT_NE(r.out.find("circle"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(root_ / "grid" / "grid.png"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "grid" / "report.md"));
  const std::string records = slurp(root_ / "grid" / "results.jsonl");
  EXPECT_EQ(std::count(records.begin(), records.end(), '\n'), 2);
}

}  // namespace
