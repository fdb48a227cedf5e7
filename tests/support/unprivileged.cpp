#include "support/unprivileged.hpp"

#include <grp.h>
#include <gtest/gtest.h>
#include <pwd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace landsite::testing {

namespace fs = std::filesystem;

namespace {

// The user and group that permissions bind (Debian: nobody / nogroup, 65534).
constexpr const char* kUser = "nobody";
constexpr const char* kGroup = "nogroup";
constexpr const char* kSetpriv = "/usr/bin/setpriv";

// In the child: leaves root for nobody, supplementary groups first (setgroups needs root).
bool drop_to_nobody() {
  const passwd* user = ::getpwnam(kUser);
  const group* grp = ::getgrnam(kGroup);
  if (user == nullptr || grp == nullptr) return false;
  return ::setgroups(0, nullptr) == 0 && ::setgid(grp->gr_gid) == 0 &&
         ::setuid(user->pw_uid) == 0 && ::geteuid() == user->pw_uid;
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

// True when others may execute `p` (search it, for a folder).
bool others_may_enter(const fs::path& p) {
  std::error_code ec;
  return (fs::status(p, ec).permissions() & fs::perms::others_exec) != fs::perms::none;
}

// True when `file` and every folder above it let others through.
bool others_can_run(const fs::path& file) {
  std::error_code ec;
  fs::path p = fs::absolute(file, ec);
  for (;;) {
    if (!others_may_enter(p)) return false;
    if (p == p.root_path() || !p.has_parent_path()) return true;
    p = p.parent_path();
  }
}

// The executable as nobody can run it: itself, or (a build under a private home folder) a copy
// in a folder of the system's temporary folder that everyone may enter, made once and removed
// when the test program ends.
class ExecutableForNobody {
 public:
  ExecutableForNobody() {
    const fs::path exe = landsite_exe();
    if (others_can_run(exe)) {
      path_ = exe.string();
      return;
    }
    std::string dir = (fs::temp_directory_path() / "landsite_nobody_XXXXXX").string();
    if (::mkdtemp(dir.data()) == nullptr) throw std::runtime_error("mkdtemp " + dir + " failed");
    copy_dir_ = dir;
    open_to_others(copy_dir_);
    const fs::path copy = copy_dir_ / "landsite";
    fs::copy_file(exe, copy);
    fs::permissions(copy, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
    path_ = copy.string();
  }
  ~ExecutableForNobody() {
    std::error_code ec;
    if (!copy_dir_.empty()) fs::remove_all(copy_dir_, ec);
  }
  ExecutableForNobody(const ExecutableForNobody&) = delete;
  ExecutableForNobody& operator=(const ExecutableForNobody&) = delete;
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  fs::path copy_dir_;
  std::string path_;
};

const std::string& executable_for_nobody() {
  static const ExecutableForNobody exe;
  return exe.path();
}

}  // namespace

bool running_as_root() { return ::geteuid() == 0; }

void open_to_others(const fs::path& dir) {
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
}

ProcessResult run_landsite_unprivileged(const std::vector<std::string>& args, const fs::path& cwd) {
  if (!running_as_root()) return run_landsite(args, cwd);
  std::vector<std::string> all{std::string("--reuid=") + kUser, std::string("--regid=") + kGroup,
                               "--clear-groups", "--", executable_for_nobody()};
  all.insert(all.end(), args.begin(), args.end());
  ProcessResult r = run_process(kSetpriv, all, cwd);
  if (r.exit_code == kSanitizerExitCode) {
    ADD_FAILURE() << "landsite as " << kUser << ": stopped by a sanitizer report:\n" << r.err;
  }
  return r;
}

std::string run_unprivileged(const std::function<std::string()>& check) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::close(fds[0]);
    if (running_as_root() && !drop_to_nobody()) {
      write_all(fds[1], "run_unprivileged: could not become nobody");
      ::_exit(1);
    }
    write_all(fds[1], check());
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string answer = read_all(fds[0]);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return answer.rfind("run_unprivileged:", 0) == 0
               ? answer
               : "run_unprivileged: the child ended without answering (status " +
                     std::to_string(status) + ")";
  }
  return answer;
}

std::string outcome_line(const Error& err) {
  const char* names[] = {"io", "parse", "invalid", "usage"};
  return std::string(names[static_cast<int>(err.code)]) + ": " + err.detail;
}

std::string outcome_line(const Expected<void>& outcome) {
  return outcome ? "done" : outcome_line(outcome.error());
}

}  // namespace landsite::testing
