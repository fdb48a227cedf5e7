#pragma once
// Runs the real `landsite` executable as a child process and captures what it did: stdout,
// stderr and the exit code. A child that outlives its deadline is killed, so that a hang fails
// one test instead of stalling the whole suite.

#include <filesystem>
#include <string>
#include <vector>

#include "support/files.hpp"

namespace landsite::testing {

struct ProcessResult {
  int exit_code = -1;      ///< the child's exit status; -1 when it did not exit normally
  int signal = 0;          ///< the signal that ended it, 0 when it exited
  bool timed_out = false;  ///< killed after the deadline
  std::string out;         ///< everything written to stdout
  std::string err;         ///< everything written to stderr
};

/// Runs `program` with `args` (stdin from /dev/null) in folder `cwd` (the current one when
/// empty), waiting at most `deadline_s` seconds.
ProcessResult run_process(const std::string& program, const std::vector<std::string>& args,
                          const std::filesystem::path& cwd = {}, double deadline_s = 120.0);

/// The `landsite` executable under test ($<TARGET_FILE:landsite>).
std::string landsite_exe();

/// The exit code of a sanitizer report in the tests' environment (ASAN_OPTIONS, UBSAN_OPTIONS
/// set by cmake/LandsiteOptions.cmake); landsite itself exits 0, 1 or 2 (FORMATS.md).
inline constexpr int kSanitizerExitCode = LANDSITE_SANITIZER_EXIT_CODE;

/// run_process(landsite_exe(), args, cwd); a sanitizer report (kSanitizerExitCode) is also a
/// test failure that shows the report.
ProcessResult run_landsite(const std::vector<std::string>& args,
                           const std::filesystem::path& cwd = {});

/// Lines of `text` (without their newlines); a last line without a newline counts.
std::vector<std::string> lines_of(const std::string& text);

}  // namespace landsite::testing
