#pragma once
// Shared fixture of the command-line tests: a fresh temporary folder per test, and the checks
// every rejected input must pass (FORMATS.md "Exit codes").

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "support/process.hpp"

namespace landsite::testing {

class CliTest : public ::testing::Test {
 protected:
  /// Writes `text` byte for byte into the temporary folder; returns the full path.
  std::string put(const std::string& name, const std::string& text) const {
    return tmp_.write(name, text).string();
  }
  [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) {
      names.push_back(e.path().filename());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  TempDir tmp_;
  const std::filesystem::path dir_ = tmp_.path();
};

/// The scenario in `file`, loaded by the library (a failure to load fails the test).
inline Scenario load(const std::string& file) {
  Expected<LoadedScenario> r = load_scenario(file);
  EXPECT_TRUE(r.has_value()) << file << ": " << (r ? "" : r.error().message());
  return r ? std::move(r->scenario) : Scenario{};
}

/// A record's pose as the command line takes it, to full precision (17 significant digits
/// round-trip).
template <class Json>
std::string pose_arg(const Json& pose) {
  return fmt::format("{:.17g},{:.17g},{:.17g}", pose["x"].template get<double>(),
                     pose["y"].template get<double>(), pose["theta"].template get<double>());
}

/// Exit code 2, nothing on stdout, exactly one line on stderr of the form
/// `landsite: error: <file>: <item>: <reason>` containing each of `phrases`.
inline void expect_rejected(const ProcessResult& r, const std::string& file,
                            const std::vector<std::string>& phrases) {
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, 2) << "stderr: " << r.err;
  EXPECT_EQ(r.out, "");
  const std::vector<std::string> lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << "stderr: " << r.err;
  EXPECT_EQ(r.err.back(), '\n');
  const std::string prefix = "landsite: error: " + file + ": ";
  EXPECT_EQ(lines[0].rfind(prefix, 0), 0u) << lines[0] << "\n  expected to start with " << prefix;
  for (const std::string& phrase : phrases) {
    EXPECT_NE(lines[0].find(phrase), std::string::npos)
        << lines[0] << "\n  lacks '" << phrase << "'";
  }
  for (const char ch : lines[0]) {
    EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << "unprintable byte in: " << lines[0];
  }
}

/// A usage error: exit code 2, nothing on stdout, a `landsite: error: ` message on stderr.
inline void expect_usage_error(const ProcessResult& r, const std::string& phrase = {}) {
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 2) << "stderr: " << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("landsite: error: ", 0), 0u) << r.err;
  if (!phrase.empty()) {
    EXPECT_NE(r.err.find(phrase), std::string::npos) << r.err;
  }
}

}  // namespace landsite::testing
