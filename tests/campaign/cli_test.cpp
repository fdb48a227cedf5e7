// `landsite campaign` through the real executable: bad plans exit 2 naming the item before any
// work; a run killed with SIGKILL partway and resumed, or stopped by SIGTERM and resumed, ends
// with the table of an uninterrupted run and no duplicate trial; --resume refuses another plan's
// folder; and mpirun -np 3 gives the table of a single process (when OpenMPI is there).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "campaign/tables.hpp"
#include "support/process.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using landsite::testing::lines_of;
using landsite::testing::ProcessResult;
using landsite::testing::run_landsite;
using landsite::testing::run_process;
using landsite::testing::slurp;
using landsite::testing::without_timing;

// Two option sets x two generated maps, 24 targets each, chunks of 3: 32 chunks, 96 trials.
const char* kSmallPlan = R"({
  "name": "small",
  "maps": [{"name": "field", "generate": {"region": [0, 0, 20, 20], "count": 30, "r_max": 1.2},
            "seeds": [1, 2]}],
  "landers": [{"name": "paper", "from": "paper"}],
  "methods": ["exact", "circle"],
  "option_sets": [{"name": "bare"}, {"name": "margin", "margin": 0.2}],
  "targets": {"per_map": 24, "seed": 3},
  "chunk": 3
})";

class CampaignCli : public ::testing::Test {
 protected:
  void SetUp() override { plan_ = tmp_.write("plan.json", kSmallPlan); }

  // The reference: the small plan run in one go.
  std::string reference_table() {
    const fs::path out = root_ / "reference";
    const ProcessResult r =
        run_landsite({"campaign", plan_.string(), "--out", out.string(), "--jobs", "2"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return slurp(out / "trials.csv");
  }

  // Starts the campaign without waiting; stdout and stderr go to files in root_.
  pid_t spawn(const std::vector<std::string>& args) {
    std::vector<std::string> all{landsite::testing::landsite_exe()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, (root_ / "child.out").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, (root_ / "child.err").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = -1;
    const int rc = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_EQ(rc, 0);
    return pid;
  }

  static std::size_t committed(const fs::path& out) {
    std::size_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out / "chunks", ec)) {
      if (e.path().extension() == ".csv" && e.path().filename().string()[0] != '.') ++n;
    }
    return n;
  }

  // Waits until `out` holds at least `chunks` committed chunks (or 60 s pass).
  static void wait_for_chunks(const fs::path& out, std::size_t chunks) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (committed(out) < chunks && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

  landsite::testing::TempDir tmp_;
  const fs::path root_ = tmp_.path();
  fs::path plan_;
};

TEST_F(CampaignCli, WritesEveryOutput) {
  const fs::path out = root_ / "out";
  const ProcessResult r = run_landsite({"campaign", plan_.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"trials.csv", "summary.json", "report.md", "no_pose.png", "offsets.png",
                        "progress.json", "campaign.json", "plan.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const auto rows = lines_of(slurp(out / "trials.csv"));
  ASSERT_EQ(rows.size(), 1U + 96U * 2U);
  EXPECT_EQ(rows[0].rfind("cell,map,target,", 0), 0U);
  // Every (cell, map, target, method) exactly once.
  std::set<std::string> keys;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::stringstream s(rows[i]);
    std::string cell, map, target, name, seed, lander, set, x, y, method;
    for (std::string* f : {&cell, &map, &target, &name, &seed, &lander, &set, &x, &y, &method}) {
      std::getline(s, *f, ',');
    }
    EXPECT_TRUE(keys.insert(cell + "/" + map + "/" + target + "/" + method).second) << rows[i];
  }
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(summary["cells"].size(), 2U);
  EXPECT_EQ(summary["cells"][0]["trials"], 48);
  const auto& rate = summary["cells"][1]["intervals_95"]["exact"]["no_pose_rate"];
  EXPECT_LE(rate["lo"].get<double>(), rate["value"].get<double>());
  EXPECT_GE(rate["hi"].get<double>(), rate["value"].get<double>());
  const auto progress = nlohmann::json::parse(slurp(out / "progress.json"));
  EXPECT_EQ(progress["state"], "finished");
  EXPECT_EQ(progress["trials_done"], 96);
  // The same again with --resume: nothing to run, the same table.
  const std::string table = slurp(out / "trials.csv");
  const ProcessResult again =
      run_landsite({"campaign", plan_.string(), "--out", out.string(), "--resume"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp(out / "trials.csv"), table);
  // Without --resume, a campaign folder is refused.
  const ProcessResult refused = run_landsite({"campaign", plan_.string(), "--out", out.string()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;
}

TEST_F(CampaignCli, RobustOptionSetsFillTheRobustColumns) {
  const fs::path plan = tmp_.write("robust.json", R"({
    "name": "robust",
    "maps": [{"name": "field", "generate": {"region": [0, 0, 20, 20], "count": 20, "r_max": 1.0},
              "seeds": [1, 1]}],
    "landers": [{"name": "paper", "from": "paper"}],
    "methods": ["exact"],
    "option_sets": [{"name": "bare"},
                    {"name": "p90", "sigma": [0.1, 0.1], "sigma-heading": 2,
                     "min-safe-probability": 0.9}],
    "targets": {"per_map": 4, "seed": 3}
  })");
  const fs::path out = root_ / "out";
  const ProcessResult r = run_landsite({"campaign", plan.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = lines_of(slurp(out / "trials.csv"));
  ASSERT_EQ(rows.size(), 1U + 8U);
  const std::vector<std::string> header = landsite::testing::fields_of(rows[0]);
  const auto column = [&header](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t set = column("option_set"), x = column("x");
  const std::size_t bound = column("safe_probability_bound"), a = column("dispersion_a");
  const std::size_t heading = column("heading_error_deg");
  ASSERT_LT(heading, header.size());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string> f = landsite::testing::fields_of(rows[i]);
    ASSERT_EQ(f.size(), header.size()) << rows[i];
    if (f[set] == "bare") {
      EXPECT_EQ(f[bound], "") << rows[i];
      EXPECT_EQ(f[a], "") << rows[i];
    } else if (!f[x].empty()) {
      EXPECT_GE(std::stod(f[bound]), 0.9) << rows[i];
      EXPECT_GT(std::stod(f[a]), 0.0) << rows[i];
      EXPECT_GT(std::stod(f[heading]), 0.0) << rows[i];
    }
  }
  // The table reads back on --resume (its rows keep their column count).
  const ProcessResult again =
      run_landsite({"campaign", plan.string(), "--out", out.string(), "--resume"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

TEST_F(CampaignCli, KilledAndResumedGivesTheSameTable) {
  const std::string reference = reference_table();
  const fs::path out = root_ / "killed";
  const pid_t pid = spawn({"campaign", plan_.string(), "--out", out.string(), "--jobs", "1"});
  wait_for_chunks(out, 3);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const std::size_t before = committed(out);
  EXPECT_GE(before, 3U);
  EXPECT_LT(before, 32U);
  EXPECT_FALSE(fs::exists(out / "trials.csv"));
  const ProcessResult resumed =
      run_landsite({"campaign", plan_.string(), "--out", out.string(), "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto progress = nlohmann::json::parse(slurp(out / "progress.json"));
  // Only the chunks that were not committed ran again.
  EXPECT_EQ(progress["trials_this_session"].get<std::size_t>(), 96U - 3U * before);
  EXPECT_EQ(without_timing(slurp(out / "trials.csv")), without_timing(reference));
}

TEST_F(CampaignCli, SigtermStopsAtAChunkBoundary) {
  const std::string reference = reference_table();
  const fs::path out = root_ / "stopped";
  const pid_t pid = spawn({"campaign", plan_.string(), "--out", out.string(), "--jobs", "1"});
  wait_for_chunks(out, 2);
  // The signal at a known point: the run is frozen while chunks remain beyond the one in
  // flight (one worker: at most one), SIGTERM is queued, and the handler runs as it continues.
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, WUNTRACED), pid);
  ASSERT_TRUE(WIFSTOPPED(status)) << "the run ended before it could be stopped";
  const std::size_t frozen_at = committed(out);
  ASSERT_GE(frozen_at, 2U);
  ASSERT_LE(frozen_at, 30U) << "no chunk left beyond the one in flight";
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  ASSERT_EQ(::kill(pid, SIGCONT), 0);
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  // It stopped at the next boundary: the chunk in flight, if any, is the only one added.
  EXPECT_GE(committed(out), frozen_at);
  EXPECT_LE(committed(out), frozen_at + 1U);
  EXPECT_NE(slurp(root_ / "child.err").find("stopped by signal 15 at a chunk boundary"),
            std::string::npos)
      << slurp(root_ / "child.err");
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "progress.json"))["state"], "stopped");
  const ProcessResult resumed =
      run_landsite({"campaign", plan_.string(), "--out", out.string(), "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(without_timing(slurp(out / "trials.csv")), without_timing(reference));
}

TEST_F(CampaignCli, ResumeRefusesAnotherPlansFolder) {
  const fs::path out = root_ / "out";
  ASSERT_EQ(run_landsite({"campaign", plan_.string(), "--out", out.string(), "--quiet"}).exit_code,
            0);
  std::string other = kSmallPlan;
  other.replace(other.find("\"seed\": 3"), 9, "\"seed\": 4");
  const fs::path other_plan = tmp_.write("other.json", other);
  const ProcessResult r =
      run_landsite({"campaign", other_plan.string(), "--out", out.string(), "--resume"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("another plan"), std::string::npos) << r.err;
  // --targets-per-map makes another campaign too.
  const ProcessResult fewer = run_landsite(
      {"campaign", plan_.string(), "--out", out.string(), "--resume", "--targets-per-map", "2"});
  EXPECT_EQ(fewer.exit_code, 2);
  // --resume on a folder that is no campaign.
  fs::create_directories(root_ / "plain");
  EXPECT_EQ(
      run_landsite({"campaign", plan_.string(), "--out", (root_ / "plain").string(), "--resume"})
          .exit_code,
      2);
}

TEST_F(CampaignCli, BadPlansExit2NamingTheItemBeforeAnyWork) {
  struct Case {
    std::string from, to, item;
  };
  const std::vector<Case> cases{
      {"\"chunk\": 3", "\"chunk\": 3, \"extra\": 1", "extra: unknown key"},
      {"\"chunk\": 3", "\"chunk\": 3, \"chunk\": 4", "chunk: key given twice"},
      {"\"seeds\": [1, 2]", "\"seeds\": [1, 2], \"colour\": 1", "maps[0].colour: unknown key"},
      {"\"count\": 30", "\"count\": 30, \"size\": 2", "maps[0].generate.size: unknown key"},
      {"\"seeds\": [1, 2]", "\"seeds\": [2, 1]", "maps[0].seeds: is empty"},
      {"\"methods\": [\"exact\", \"circle\"]", "\"methods\": []", "methods: is empty"},
      {"\"methods\": [\"exact\", \"circle\"]", "\"methods\": [\"exact\", \"miqp\"]",
       "methods[1]: unknown method"},
      {"[{\"name\": \"bare\"}, {\"name\": \"margin\", \"margin\": 0.2}]", "[]",
       "option_sets: is empty"},
      {"\"margin\": 0.2", "\"margin\": -1", "option_sets[1].margin:"},
      {"\"margin\": 0.2", "\"margn\": 0.2", "option_sets[1].margn: unknown option"},
      {"\"generate\": {\"region\": [0, 0, 20, 20], \"count\": 30, \"r_max\": 1.2},\n"
       "            \"seeds\": [1, 2]",
       "\"scenario\": \"no_such_map.json\"", "maps[0].scenario:"},
      {"{\"name\": \"paper\", \"from\": \"paper\"}", "{\"name\": \"p\", \"from\": \"nope.json\"}",
       "landers[0].from:"},
      {"\"per_map\": 24", "\"per_map\": 0", "targets.per_map:"},
      {"\"count\": 30", "\"count\": 30, \"alpha\": -2", "maps[0].generate.alpha"},
  };
  for (const Case& c : cases) {
    std::string text = kSmallPlan;
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const fs::path plan = tmp_.write("bad.json", text);
    const fs::path out = root_ / "bad_out";
    const ProcessResult r = run_landsite({"campaign", plan.string(), "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << c.item << "\n" << r.err;
    EXPECT_NE(r.err.find(c.item), std::string::npos) << c.item << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("landsite: error: " + plan.string() + ": ", 0), 0U) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.item;
  }
  // Not JSON, a missing plan, no --out.
  EXPECT_EQ(run_landsite({"campaign", tmp_.write("junk.json", "{").string(), "--out",
                          (root_ / "o").string()})
                .exit_code,
            2);
  EXPECT_EQ(
      run_landsite({"campaign", (root_ / "none.json").string(), "--out", (root_ / "o").string()})
          .exit_code,
      2);
  EXPECT_EQ(run_landsite({"campaign", plan_.string()}).exit_code, 2);
  EXPECT_FALSE(fs::exists(root_ / "o"));
}

#ifdef LANDSITE_MPIEXEC
TEST_F(CampaignCli, ThreeMpiRanksGiveTheTableOfOneProcess) {
  const std::string reference = reference_table();
  // CI runs as root; OpenMPI refuses root unless told.
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  // In a sanitizer build, OpenMPI's leaks at MPI_Finalize are suppressed by library name
  // (cmake/lsan.supp). That needs every frame named: components stay loaded and the leak
  // stacks are unwound in full (fast unwinding stops at OpenMPI's frames, which have no frame
  // pointers). Harmless in other builds.
  ::setenv("OMPI_MCA_mca_base_component_disable_dlclose", "1", 1);
  const char* lsan = std::getenv("LSAN_OPTIONS");
  ::setenv("LSAN_OPTIONS",
           ((lsan != nullptr ? std::string(lsan) + ":" : std::string()) + "fast_unwind_on_malloc=0")
               .c_str(),
           1);
  const fs::path out = root_ / "mpi";
  const ProcessResult r =
      run_process(LANDSITE_MPIEXEC,
                  {"-np", "3", "--oversubscribe", landsite::testing::landsite_exe(), "campaign",
                   plan_.string(), "--out", out.string(), "--jobs", "1"},
                  {}, 300.0);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(without_timing(slurp(out / "trials.csv")), without_timing(reference));
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["time_measurement"]["ranks"], 3);
  EXPECT_GT(summary["time_measurement"]["handout_chunks"].get<int>(), 0);
}
#endif

}  // namespace
