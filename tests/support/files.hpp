#pragma once
// Files in the tests: a whole file read into a string, a fresh temporary folder per test, the
// repository root and the bundled examples.

#include <filesystem>
#include <string>

namespace landsite::testing {

/// The bytes of the file at `p` ("" when it cannot be read).
std::string slurp(const std::filesystem::path& p);

/// The repository root: LANDSITE_SOURCE_DIR (set by CTest), else the one the tests were built
/// from, so that a test binary also runs by hand.
std::filesystem::path source_dir();

/// The path of the bundled example examples/<name> (name with its extension).
std::string example_path(const std::string& name);

/// A fresh empty folder under the system's temporary folder, unique to this process and test
/// (its name holds the running test's name, or `label` when given); removed with everything in
/// it, whatever its permissions, when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& label = {});
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const {
    return path_ / name;
  }
  /// Writes `text` byte for byte into the file `name` of the folder; returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace landsite::testing
