#include "experiments/folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <thread>

#include "landsite/io.hpp"

namespace landsite::experiments {
namespace {

namespace fs = std::filesystem;

Unexpected io_error(const fs::path& path, std::string detail) {
  return make_error(ErrorCode::kIo, path.string(), std::move(detail));
}

// The parent folder of `dir` as given ("out" -> ".").
fs::path parent_of(const fs::path& dir) {
  const fs::path clean = dir.lexically_normal();
  fs::path parent = clean.has_filename() ? clean.parent_path() : clean.parent_path().parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

fs::path name_of(const fs::path& dir) {
  const fs::path clean = dir.lexically_normal();
  return clean.has_filename() ? clean.filename() : clean.parent_path().filename();
}

// Swaps two existing paths atomically; false (errno set) where the file system cannot.
bool exchange(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  errno = ENOSYS;
  return false;
#endif
}

}  // namespace

Expected<void> check_output_folder(const fs::path& dir) {
  if (dir.empty()) return make_error(ErrorCode::kUsage, "", "no output folder given");
  const fs::path name = name_of(dir);
  if (name.empty() || name == "." || name == "..") {
    return make_error(ErrorCode::kUsage, dir.string(), "name a folder to create, not '.' or '..'");
  }
  std::error_code ec;
  const fs::path parent = parent_of(dir);
  if (!fs::is_directory(parent, ec)) {
    return make_error(ErrorCode::kIo, dir.string(),
                      "the folder '" + parent.string() + "' it would be created in does not exist");
  }
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return {};
  if (!fs::is_directory(st)) {
    return make_error(ErrorCode::kUsage, dir.string(), "exists and is not a folder");
  }
  if (fs::is_empty(dir, ec) && !ec) return {};
  if (fs::exists(dir / kMarkerFile, ec)) return {};
  return make_error(ErrorCode::kUsage, dir.string(),
                    "exists, is not empty and was not written by landsite: refusing to replace it "
                    "(choose another folder or remove it)");
}

Expected<void> write_folder_atomically(const fs::path& dir,
                                       const std::function<Expected<void>(const fs::path&)>& fill) {
  if (auto err = check_output_folder(dir); !err) return err;
  const fs::path parent = parent_of(dir);
  const fs::path target = parent / name_of(dir);

  // The new folder lives beside the destination, on the same file system, so that renaming it
  // into place is atomic.
  fs::path fresh;
  const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
  for (int attempt = 0; attempt < 100 && fresh.empty(); ++attempt) {
    std::string hidden = ".";
    hidden += name_of(dir).string();
    hidden += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(ticks) + "-" +
              std::to_string(attempt);
    const fs::path candidate = parent / hidden;
    if (::mkdir(candidate.c_str(), 0777) == 0) {
      fresh = candidate;
    } else if (errno != EEXIST) {
      return io_error(
          dir, "cannot create a folder in '" + parent.string() + "': " + std::strerror(errno));
    }
  }
  if (fresh.empty()) return io_error(dir, "cannot create a temporary folder beside it");
  const auto discard = [&fresh](Unexpected e) {
    std::error_code ignored;
    fs::remove_all(fresh, ignored);
    return e;
  };

  if (auto filled = fill(fresh); !filled) return discard(Unexpected{filled.error()});
  if (auto err = write_file_atomically(
          fresh / kMarkerFile,
          "Written by landsite. The whole folder is replaced when the command runs again.\n");
      !err) {
    Error e = err.error();
    e.item = (dir / kMarkerFile).string();
    return discard(Unexpected{std::move(e)});
  }

  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(fresh.c_str(), target.c_str()) != 0) {
      return discard(io_error(
          dir, std::string("cannot move the results into place: ") + std::strerror(errno)));
    }
    return {};
  }
  // Re-checked here: the folder may have changed while the trials ran.
  if (auto err = check_output_folder(dir); !err) return discard(Unexpected{err.error()});
  if (exchange(fresh, target)) {
    fs::remove_all(fresh, ec);  // `fresh` now names the old contents
    return {};
  }
  // No atomic exchange on this file system: move the old folder aside first. For a moment
  // `dir` does not exist; it never holds a mixture of old and new files.
  const fs::path old = fresh.string() + "-old";
  if (::rename(target.c_str(), old.c_str()) != 0) {
    return discard(
        io_error(dir, std::string("cannot replace the folder: ") + std::strerror(errno)));
  }
  if (::rename(fresh.c_str(), target.c_str()) != 0) {
    const int err = errno;
    (void)::rename(old.c_str(), target.c_str());
    return discard(io_error(dir, std::string("cannot replace the folder: ") + std::strerror(err)));
  }
  fs::remove_all(old, ec);
  return {};
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  if (!(in >> a >> b >> c)) return "unknown";
  return a + " " + b + " " + c;
}

std::string describe_machine() {
  std::string cpu = "unknown CPU";
  {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("model name", 0) == 0) {
        const auto colon = line.find(':');
        if (colon != std::string::npos) cpu = line.substr(line.find_first_not_of(' ', colon + 1));
        break;
      }
    }
  }
  std::string os = "unknown OS";
  {
    std::ifstream in("/etc/os-release");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("PRETTY_NAME=", 0) == 0) {
        os = line.substr(12);
        if (os.size() >= 2 && os.front() == '"' && os.back() == '"')
          os = os.substr(1, os.size() - 2);
        break;
      }
    }
  }
  std::string arch = "unknown architecture";
  struct utsname u {};
  if (::uname(&u) == 0) arch = u.machine;
#if defined(__clang__)
  const std::string compiler = std::string("Clang ") + __clang_version__;
#elif defined(__GNUC__)
  const std::string compiler = "GCC " + std::to_string(__GNUC__) + "." +
                               std::to_string(__GNUC_MINOR__) + "." +
                               std::to_string(__GNUC_PATCHLEVEL__);
#else
  const std::string compiler = "unknown compiler";
#endif
  const unsigned cores = std::thread::hardware_concurrency();
  return cpu + ", " + std::to_string(cores) + " logical cores, " + arch + ", " + os + ", " +
         compiler;
}

}  // namespace landsite::experiments
