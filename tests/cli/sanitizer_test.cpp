// The sanitizer build's exit codes: a report by AddressSanitizer, LeakSanitizer or UBSan ends the
// process with kSanitizerExitCode, never with 1 (landsite's "overlap") or 2 (bad input), so the
// suite tells a memory error from a verdict. Checked on sanitizer_probe's deliberate defects;
// in a build without sanitizers there is nothing to check.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/process.hpp"

namespace landsite::testing {
namespace {

void expect_sanitizer_exit(const std::string& mode) {
  const ProcessResult r = run_process(LANDSITE_SANITIZER_PROBE, {mode});
  EXPECT_EQ(r.exit_code, kSanitizerExitCode) << mode << "\n" << r.err;
  // AddressSanitizer and LeakSanitizer name themselves; UBSan (which also sees some heap
  // misuse first, through its object-size check) reports a "runtime error".
  EXPECT_TRUE(r.err.find("Sanitizer") != std::string::npos ||
              r.err.find("runtime error") != std::string::npos)
      << mode << "\n"
      << r.err;
}

TEST(SanitizerExitCode, AddressAndLeakReportsExitWithTheirOwnCode) {
  if (!LANDSITE_SANITIZE_ADDRESS) GTEST_SKIP() << "built without -fsanitize=address";
  expect_sanitizer_exit("heap");
  expect_sanitizer_exit("leak");
}

TEST(SanitizerExitCode, UndefinedBehaviourStopsWithItsOwnCode) {
  if (!LANDSITE_SANITIZE_UNDEFINED) GTEST_SKIP() << "built without -fsanitize=undefined";
  expect_sanitizer_exit("overflow");
}

}  // namespace
}  // namespace landsite::testing
