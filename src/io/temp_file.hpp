#pragma once
// The one way files of the public contract are written (FORMATS.md: "Nothing is written to an
// output file unless the command succeeds in full"): into a new hidden file beside the
// destination, renamed over it only once everything is written. Internal to io.

#include <cstddef>
#include <filesystem>
#include <optional>

#include "landsite/expected.hpp"

namespace landsite {

/// A new file beside its destination, open for writing, removed by the destructor unless
/// committed. Its folder is the destination's, so that rename() stays on one file system and is
/// atomic: a reader sees the old file or the whole new one, never a part.
class TempFile {
 public:
  /// Refuses an empty name or a directory; the name is hidden and made of the destination's
  /// (O_EXCL makes it ours alone: a clash tries the next name).
  static Expected<TempFile> create_beside(const std::filesystem::path& destination);

  TempFile(TempFile&& other) noexcept;
  TempFile& operator=(TempFile&&) = delete;
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile();

  /// The temporary file's own path (for a library that writes the file by name).
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

  /// Appends everything; false, remembering why, when the write fails.
  bool write(const void* data, std::size_t size) noexcept;
  /// The errno of the first failed write, 0 if none.
  [[nodiscard]] int write_errno() const noexcept { return write_errno_; }

  /// Closes the descriptor now, so that another writer (GDAL) can write the file by path().
  void close_descriptor() noexcept;

  /// Flushes the file to disk and renames it over the destination; the error of a failed write,
  /// flush or rename otherwise (the file is then removed).
  Expected<void> commit();

 private:
  TempFile(std::filesystem::path path, std::filesystem::path destination, int fd) noexcept;
  std::filesystem::path path_;
  std::filesystem::path destination_;
  int fd_ = -1;
  int write_errno_ = 0;
  bool committed_ = false;
};

}  // namespace landsite
