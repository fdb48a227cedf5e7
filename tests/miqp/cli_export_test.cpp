// `landsite export-miqp` end to end: the file it writes, its summary line, and the exit codes of
// FORMATS.md (0 success, 2 bad input or usage, and nothing written on failure).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out;
};

// Runs the landsite binary with `args` (stderr folded into the output).
CliRun landsite(const std::string& args) {
  const std::string cmd = landsite::testing::landsite_exe() + " " + args + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

using landsite::testing::example_path;
using landsite::testing::slurp;

class ExportMiqp : public ::testing::Test {
 protected:
  landsite::testing::TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

TEST_F(ExportMiqp, CoarseOnThePaperMap) {
  const fs::path lp = dir_ / "coarse.lp";
  const CliRun r =
      landsite("export-miqp " + example_path("paper_map.json") +
               " --target 6,8.5 --method coarse --reference-angle 20 -o " + lp.string());
  ASSERT_EQ(r.code, 0) << r.out;
  // 3 + 4 H K variables, H K_q = 4 H K rows of Eq. 10c, H K of Eq. 10d (H = 5, K = 14).
  EXPECT_NE(r.out.find("283 variables (280 binary), 280 rows of Eq. 10c, 70 of Eq. 10d"),
            std::string::npos)
      << r.out;
  const std::string text = slurp(lp);
  EXPECT_NE(text.find("Minimize\n obj: "), std::string::npos);
  EXPECT_NE(text.find("\nSubject To\n"), std::string::npos);
  EXPECT_NE(text.find("\nBounds\n"), std::string::npos);
  EXPECT_NE(text.find("\nBinaries\n eps_h0_k0_0\n"), std::string::npos);
  EXPECT_NE(text.find("reference angle theta_R/S = 20 deg"), std::string::npos);
  EXPECT_NE(text.find(" sat_h0_k0_0_lo: "), std::string::npos);
  EXPECT_NE(text.find(" pick_h4_k13_hi: "), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 4), "End\n");
}

TEST_F(ExportMiqp, FineVertexFormAndTheScenarioTarget) {
  const fs::path lp = dir_ / "fine.lp";
  const CliRun r = landsite("export-miqp " + example_path("paper_map.json") +
                            " --constraint-form vertex --axes complete -o " + lp.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string text = slurp(lp);
  EXPECT_NE(text.find("fine (face normals), vertex form"), std::string::npos);
  EXPECT_NE(text.find("target (6, 8.5)"), std::string::npos);
  EXPECT_NE(text.find("_v4_lo: "), std::string::npos);  // the feet have 5 vertices
}

// A 10 x 10 region, a unit-square lander (radius 0.707), one hazard inside, one 0.5 beyond the
// right edge (within reach) and two far outside.
const char* const kReachMap = R"({
  "name": "reach\nSubject To\n bad: x >= 1\nEnd",
  "region": {"min": [0, 0], "max": [10, 10]},
  "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
  "hazards": [[[2, 2], [4, 2], [3, 4]],
              [[10.5, 5], [12, 4], [12, 6]],
              [[100, 100], [101, 100], [100, 101]],
              [[-50, 3], [-49, 3], [-50, 4]]],
  "target": [5, 5]
})";

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST_F(ExportMiqp, KeepsOnlyTheHazardsWithinReachUnlessAllHazards) {
  const fs::path map = dir_ / "reach.json";
  write(map, kReachMap);
  const fs::path lp = dir_ / "reach.lp";
  CliRun r = landsite("export-miqp " + map.string() + " --method coarse -o " + lp.string());
  ASSERT_EQ(r.code, 0) << r.out;
  // 4 binaries per (piece, hazard) in coarse: 2 hazards kept of 4.
  EXPECT_NE(r.out.find("11 variables (8 binary), 8 rows of Eq. 10c, 2 of Eq. 10d; 2 of 4 hazards"),
            std::string::npos)
      << r.out;
  std::string text = slurp(lp);
  EXPECT_NE(text.find(" pick_h0_k1_hi: "), std::string::npos);
  EXPECT_EQ(text.find("_k2_"), std::string::npos);
  EXPECT_EQ(text.find("_k3_"), std::string::npos);
  EXPECT_NE(text.find("2 of 4 hazards (those within the lander's radius of the region)"),
            std::string::npos);

  r = landsite("export-miqp " + map.string() + " --method coarse --all-hazards -o " + lp.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("19 variables (16 binary), 16 rows of Eq. 10c, 4 of Eq. 10d; 4 of 4"),
            std::string::npos)
      << r.out;
  text = slurp(lp);
  EXPECT_NE(text.find(" pick_h0_k3_hi: "), std::string::npos);
}

TEST_F(ExportMiqp, ANameWithLineBreaksStaysInItsComment) {
  const fs::path map = dir_ / "reach.json";
  write(map, kReachMap);
  const fs::path lp = dir_ / "name.lp";
  const CliRun r = landsite("export-miqp " + map.string() + " -o " + lp.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string text = slurp(lp);
  EXPECT_NE(text.find("(reach\\x0aSubject To\\x0a bad: x >= 1\\x0aEnd)"), std::string::npos)
      << text.substr(0, 600);
  EXPECT_EQ(text.find("\n bad:"), std::string::npos);
  EXPECT_EQ(text.find("\nSubject To\n"), text.rfind("\nSubject To\n"));
  EXPECT_EQ(text.find("\nEnd\n"), text.size() - 5);
}

TEST_F(ExportMiqp, BadInputExitsTwoAndWritesNothing) {
  const fs::path lp = dir_ / "never.lp";
  const std::string map = example_path("paper_map.json");
  for (const std::string& args :
       {"export-miqp " + map + " --method exact -o " + lp.string(),
        "export-miqp " + map + " --target 1,2,3 -o " + lp.string(),
        "export-miqp " + map + " --axes some -o " + lp.string(),
        "export-miqp " + map + " --constraint-form edge -o " + lp.string(),
        "export-miqp " + (dir_ / "missing.json").string() + " -o " + lp.string(),
        "export-miqp " + map}) {
    const CliRun r = landsite(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("landsite: error: "), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(lp)) << args;
  }
  // An output path in a directory that does not exist.
  const CliRun r = landsite("export-miqp " + map + " -o " + (dir_ / "no" / "such.lp").string());
  EXPECT_EQ(r.code, 2) << r.out;
}

}  // namespace
