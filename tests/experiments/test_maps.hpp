#pragma once
// The bundled example maps, for the experiments tests.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "landsite/io.hpp"

namespace landsite::experiments::testing {

/// The repository root: LANDSITE_SOURCE_DIR (set by CTest), else the one this test was built
/// from, so that the binary also runs by hand.
inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("LANDSITE_SOURCE_DIR");
  return dir != nullptr ? std::filesystem::path(dir) : std::filesystem::path(LANDSITE_SOURCE_ROOT);
}

/// Loads examples/paper_map.json into `out`; false (with a test failure) when it cannot, so that
/// callers stop with ASSERT_TRUE instead of solving an empty scenario.
inline bool load_paper_map(Scenario& out) {
  auto loaded = load_scenario(source_dir() / "examples" / "paper_map.json");
  if (!loaded) {
    ADD_FAILURE() << "examples/paper_map.json: " << loaded.error().message();
    return false;
  }
  out = std::move(loaded->scenario);
  return true;
}

}  // namespace landsite::experiments::testing
