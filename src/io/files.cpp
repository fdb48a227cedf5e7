// Whole-file reads and atomic writes for every file of the public contract (FORMATS.md:
// "Nothing is written to an output file unless the command succeeds in full").

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <system_error>

#include "landsite/io.hpp"

namespace landsite {
namespace {

// A scenario or targets file is text of at most a few hundred megabytes (a million hazards of
// six vertices is ~100 MB). The cap turns an endless source (a pipe that never closes, a file
// named by mistake) into an error instead of exhausting memory.
constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

Unexpected io_error(std::string detail) {
  return make_error(ErrorCode::kIo, "", std::move(detail));
}

// Closes a POSIX descriptor on every path out of a function.
class Fd {
 public:
  explicit Fd(int fd) noexcept : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  [[nodiscard]] int get() const noexcept { return fd_; }
  /// Closes now and reports close's own error (a write error can surface only here).
  int close_now() noexcept {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }

 private:
  int fd_;
};

}  // namespace

Expected<std::string> read_file(const std::filesystem::path& path) {
  if (path.empty()) return io_error("no file name given");
  // stat first: open() succeeds on a directory, and reading a device such as /dev/zero never
  // ends, so both are refused before anything is read.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT) return io_error("no such file");
    if (err == ENOTDIR) return io_error("no such file (a parent is not a folder)");
    return io_error("cannot be read: " + errno_text(err));
  }
  if (S_ISDIR(st.st_mode)) return io_error("is a directory, not a file");
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) {
    return io_error("is not a regular file (a device or a socket)");
  }
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) return io_error("cannot be opened: " + errno_text(errno));

  std::string text;
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) <= kMaxFileBytes) {
    text.reserve(static_cast<std::size_t>(st.st_size));
  }
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      return io_error("cannot be read: " + errno_text(errno));
    }
    if (text.size() + static_cast<std::size_t>(n) > kMaxFileBytes) {
      return io_error("is larger than 1 GiB, the largest input accepted");
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

std::optional<Error> write_file_atomically(const std::filesystem::path& path,
                                           std::string_view contents) {
  const auto fail = [](std::string detail) { return Error{ErrorCode::kIo, "", std::move(detail)}; };
  if (path.empty() || !path.has_filename()) return fail("no file name given");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return fail("is a directory, not a file");

  // The temporary file lives in the destination's own folder so that rename() stays on one
  // file system and is atomic: a reader sees the old file or the whole new one, never a part.
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  // A clock-based suffix (not a counter: the library keeps no mutable static state); O_EXCL
  // below makes a collision a retry, never a clobber.
  std::filesystem::path temp;
  int raw_fd = -1;
  for (int attempt = 0; attempt < 100 && raw_fd < 0; ++attempt) {
    // Hidden, and named after its destination.
    const std::string name =
        fmt::format(".{}.tmp-{}-{}-{}", path.filename().string(), ::getpid(),
                    std::chrono::steady_clock::now().time_since_epoch().count(), attempt);
    temp = folder / name;
    // 0666: the umask decides the permissions, as for any file the user creates.
    raw_fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (raw_fd < 0 && errno != EEXIST) {
      return fail("cannot create a file in folder '" + folder.string() + "': " + errno_text(errno));
    }
  }
  if (raw_fd < 0) return fail("cannot create a temporary file in folder '" + folder.string() + "'");
  Fd fd(raw_fd);
  const auto discard = [&temp](std::string detail) {
    ::unlink(temp.c_str());
    return Error{ErrorCode::kIo, "", std::move(detail)};
  };

  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd.get(), data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return discard("cannot be written: " + errno_text(errno));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // fsync before rename: otherwise a crash can leave the new name pointing at an empty file.
  if (::fsync(fd.get()) != 0) return discard("cannot be written: " + errno_text(errno));
  if (fd.close_now() != 0) return discard("cannot be written: " + errno_text(errno));
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    return discard("cannot be written: " + errno_text(errno));
  }
  return std::nullopt;
}

}  // namespace landsite
