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
#include <utility>

#include "io/temp_file.hpp"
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

Expected<TempFile> TempFile::create_beside(const std::filesystem::path& destination) {
  if (destination.empty() || !destination.has_filename()) return io_error("no file name given");
  std::error_code ec;
  if (std::filesystem::is_directory(destination, ec)) return io_error("is a directory, not a file");
  const std::filesystem::path folder =
      destination.has_parent_path() ? destination.parent_path() : ".";
  // A clock-based suffix (not a counter: the library keeps no mutable static state); O_EXCL
  // makes a collision a retry, never a clobber.
  const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Hidden, and named after its destination.
    std::filesystem::path temp =
        folder / fmt::format(".{}.tmp-{}-{}-{}", destination.filename().string(), ::getpid(), ticks,
                             attempt);
    // 0666: the umask decides the permissions, as for any file the user creates.
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return TempFile(std::move(temp), destination, fd);
    if (errno != EEXIST) {
      return io_error("cannot create a file in folder '" + folder.string() +
                      "': " + errno_text(errno));
    }
  }
  return io_error("cannot create a temporary file in folder '" + folder.string() + "'");
}

TempFile::TempFile(std::filesystem::path path, std::filesystem::path destination, int fd) noexcept
    : path_(std::move(path)), destination_(std::move(destination)), fd_(fd) {}

TempFile::TempFile(TempFile&& other) noexcept
    : path_(std::move(other.path_)),
      destination_(std::move(other.destination_)),
      fd_(std::exchange(other.fd_, -1)),
      write_errno_(other.write_errno_),
      committed_(std::exchange(other.committed_, true)) {}

TempFile::~TempFile() {
  close_descriptor();
  if (!committed_) ::unlink(path_.c_str());
}

bool TempFile::write(const void* data, std::size_t size) noexcept {
  if (write_errno_ != 0) return false;
  if (fd_ < 0) {
    write_errno_ = EBADF;
    return false;
  }
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      write_errno_ = errno;
      return false;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void TempFile::close_descriptor() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Expected<void> TempFile::commit() {
  const auto fail = [](int err) {
    return make_error(ErrorCode::kIo, "", "cannot be written: " + errno_text(err));
  };
  if (committed_) return fail(EINVAL);
  if (write_errno_ != 0) return fail(write_errno_);
  // fsync before rename: otherwise a crash can leave the new name pointing at an empty file. A
  // file written by name (close_descriptor) is opened again for it.
  Fd fd(fd_ >= 0 ? std::exchange(fd_, -1) : ::open(path_.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) return fail(errno);
  if (::fsync(fd.get()) != 0) return fail(errno);
  if (fd.close_now() != 0) return fail(errno);
  if (::rename(path_.c_str(), destination_.c_str()) != 0) return fail(errno);
  committed_ = true;
  return {};
}

Expected<void> write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  Expected<TempFile> file = TempFile::create_beside(path);
  if (!file) return Unexpected{file.error()};
  file->write(contents.data(), contents.size());
  return file->commit();
}

}  // namespace landsite
