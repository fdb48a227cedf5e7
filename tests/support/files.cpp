#include "support/files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace landsite::testing {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path source_dir() {
  const char* dir = std::getenv("LANDSITE_SOURCE_DIR");
  return dir != nullptr ? fs::path(dir) : fs::path(LANDSITE_SOURCE_ROOT);
}

std::string example_path(const std::string& name) {
  return (source_dir() / "examples" / name).string();
}

namespace {

// The running test's suite and name, with the characters a file name cannot hold replaced.
std::string folder_label(const std::string& label) {
  std::string name = label;
  if (name.empty()) {
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
      name = std::string(info->test_suite_name()) + "_" + info->name();
    }
  }
  for (char& c : name) {
    if (c == '/' || c == ' ') c = '_';
  }
  return name;
}

}  // namespace

TempDir::TempDir(const std::string& label) {
  std::string pattern =
      (fs::temp_directory_path() / ("landsite_" + folder_label(label) + "_XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("mkdtemp " + pattern + " failed");
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  // A test may have taken the folder's permissions away to make a write fail.
  std::error_code ec;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& name, const std::string& text) const {
  const fs::path p = path_ / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

}  // namespace landsite::testing
