// Golden answers: the records of `landsite solve` on the bundled examples and on 1000 random
// paper-map targets, for every method, plain and with a margin and alternatives, error bounds
// or a guaranteed probability, compared byte for byte (time_ms aside) with the table stored in
// tests/data/golden/. A refactoring must leave every answer bit-identical; a change that is
// meant to change answers rewrites the table (LANDSITE_WRITE_GOLDEN=1 ctest -R golden) and
// says why in its commit. The cases are listed in tests/data/golden/cases.txt.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace landsite::testing {
namespace {

namespace fs = std::filesystem;

const fs::path& golden_dir() {
  static const fs::path dir = source_dir() / "tests" / "data" / "golden";
  return dir;
}

struct GoldenCase {
  std::string name;
  std::vector<std::string> args;  // after `solve`, with the placeholders left in
};

std::vector<std::string> words_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::vector<GoldenCase> read_cases() {
  std::ifstream in(golden_dir() / "cases.txt");
  std::vector<GoldenCase> cases;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() == '#') continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    cases.push_back({line.substr(0, colon), words_of(line.substr(colon + 1))});
  }
  return cases;
}

// The first `n` targets of the stored list (its comment line kept), in the test's folder.
std::string first_targets(std::size_t n, const fs::path& dir) {
  const fs::path out = dir / ("targets" + std::to_string(n) + ".csv");
  std::ifstream in(source_dir() / "tests" / "data" / "paper_map_targets.csv");
  std::ofstream o(out);
  std::size_t kept = 0;
  for (std::string line; kept < n && std::getline(in, line);) {
    o << line << '\n';
    if (!line.empty() && line.front() != '#') ++kept;
  }
  return out.string();
}

// One record without its time: every other byte is a function of the inputs and the build.
std::string without_time(const std::string& line) {
  nlohmann::json j = nlohmann::json::parse(line);
  j.erase("time_ms");
  return j.dump();
}

// Runs one command and appends its records; false (with a test failure) when it did not end
// with exit code 0 or 1 (some target without a pose).
bool run_records(const std::vector<std::string>& args, std::vector<std::string>& records) {
  const ProcessResult r = run_landsite(args, source_dir());
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  if (r.exit_code != 0 && r.exit_code != 1) return false;
  for (const std::string& line : lines_of(r.out)) records.push_back(without_time(line));
  return true;
}

const std::vector<std::string> kExamples = {"examples/paper_map.json", "examples/crater_field.json",
                                            "examples/grid_map.json",
                                            "examples/terrain_small.json"};

std::vector<std::string> solve_case(const GoldenCase& c, const fs::path& dir) {
  std::vector<std::string> records;
  std::vector<std::string> args = {"solve"};
  bool every_example = false;
  for (const std::string& a : c.args) {
    if (a == "{targets}") {
      args.push_back((source_dir() / "tests/data/paper_map_targets.csv"));
    } else if (a.starts_with("{targets") && a.ends_with("}")) {
      args.push_back(first_targets(std::stoul(a.substr(8, a.size() - 9)), dir));
    } else if (a == "{examples}") {
      every_example = true;
      args.emplace_back();  // filled per example below
    } else {
      args.push_back(a);
    }
  }
  args.push_back("--json");
  if (!every_example) {
    run_records(args, records);
    return records;
  }
  for (const std::string& example : kExamples) {
    args[1] = example;
    if (!run_records(args, records)) break;
  }
  return records;
}

std::vector<std::string> stored_records(const std::string& name) {
  std::ifstream in(golden_dir() / (name + ".jsonl"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// gtest prints a case by its name, not its bytes.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

class GoldenTest : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenTest, RecordsAreTheStoredOnes) {
  const GoldenCase& c = GetParam();
  const std::vector<std::string> records = solve_case(c, TempDir("golden_" + c.name).path());
  ASSERT_FALSE(records.empty());
  if (const char* write = std::getenv("LANDSITE_WRITE_GOLDEN");
      write && std::string(write) == "1") {
    std::ofstream out(golden_dir() / (c.name + ".jsonl"));
    for (const std::string& r : records) out << r << '\n';
    std::cout << "wrote " << records.size() << " records of " << c.name << "\n";
    return;
  }
  const std::vector<std::string> stored = stored_records(c.name);
  ASSERT_EQ(records.size(), stored.size()) << c.name << ": a different number of records";
  int shown = 0;
  for (std::size_t i = 0; i < records.size() && shown < 5; ++i) {
    if (records[i] != stored[i]) {
      ++shown;
      ADD_FAILURE() << c.name << " record " << i << "\n  now:    " << records[i]
                    << "\n  stored: " << stored[i];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenTest, ::testing::ValuesIn(read_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) {
                           return param.param.name;
                         });

}  // namespace
}  // namespace landsite::testing
