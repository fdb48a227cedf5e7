// Whole-file reads and atomic writes: every failure is a kIo error that says why, and a failed
// write leaves nothing behind.

#include "support/files.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "support/unprivileged.hpp"

namespace landsite {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class FilesTest : public ::testing::Test {
 protected:
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    return names;
  }
  static void put(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  }
  testing::TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

TEST_F(FilesTest, ReadsTheWholeFileByteForByte) {
  std::string text = "line 1\nline 2\r\n";
  text += std::string(1, '\0') + "\xff binary tail";
  for (int i = 0; i < 20000; ++i) text += "0123456789";  // larger than one read buffer
  put(dir_ / "a.txt", text);
  const Expected<std::string> r = read_file(dir_ / "a.txt");
  ASSERT_TRUE(r.has_value()) << r.error().message();
  EXPECT_EQ(*r, text);
}

TEST_F(FilesTest, EmptyFileReadsAsEmptyText) {
  put(dir_ / "empty.json", "");
  const Expected<std::string> r = read_file(dir_ / "empty.json");
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->empty());
}

TEST_F(FilesTest, MissingFile) {
  const Expected<std::string> r = read_file(dir_ / "missing.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_EQ(r.error().item, "");
  EXPECT_EQ(r.error().detail, "no such file");
}

TEST_F(FilesTest, MissingParentFolder) {
  const Expected<std::string> r = read_file(dir_ / "no" / "such" / "x.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_NE(r.error().detail.find("no such file"), std::string::npos);
}

TEST_F(FilesTest, DirectoryIsNotAFile) {
  const Expected<std::string> r = read_file(dir_);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_EQ(r.error().detail, "is a directory, not a file");
}

TEST_F(FilesTest, EmptyPathIsAnError) {
  const Expected<std::string> r = read_file("");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
}

// What read_file said, as one line a forked child can hand back: "ok: <contents>" or
// "<code>: <detail>".
std::string read_outcome(const fs::path& p) {
  const Expected<std::string> r = read_file(p);
  return r.has_value() ? "ok: " + *r : testing::outcome_line(r.error());
}

TEST_F(FilesTest, UnreadableFileWithoutPermission) {
  // Root reads files whatever their permissions: under root the read runs as nobody, in a
  // folder nobody may enter (support/unprivileged.hpp).
  testing::open_to_others(dir_);
  put(dir_ / "secret.json", "{}");
  fs::permissions(dir_ / "secret.json", fs::perms::none);
  const std::string denied =
      testing::run_unprivileged([&] { return read_outcome(dir_ / "secret.json"); });
  EXPECT_EQ(denied.rfind("io: ", 0), 0U) << denied;
  EXPECT_NE(denied.find("ermission denied"), std::string::npos) << denied;
  // Readable by others, the same file reads: the refusal was the permission.
  fs::permissions(dir_ / "secret.json", fs::perms::owner_read | fs::perms::others_read);
  EXPECT_EQ(testing::run_unprivileged([&] { return read_outcome(dir_ / "secret.json"); }),
            "ok: {}");
}

TEST(Files, UnreadableFileWhoseReadFails) {
  // /proc/self/mem is a regular file that opens but fails to read at offset 0 (EIO), for root
  // too: the read error path, as a failing disk would take it.
  const Expected<std::string> r = read_file("/proc/self/mem");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_NE(r.error().detail.find("cannot be read"), std::string::npos) << r.error().detail;
}

TEST(Files, EndlessDeviceIsRefusedBeforeReading) {
  // /dev/zero never ends: reading it would exhaust memory instead of failing.
  const Expected<std::string> r = read_file("/dev/zero");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_NE(r.error().detail.find("not a regular file"), std::string::npos) << r.error().detail;
}

TEST_F(FilesTest, AtomicWriteCreatesAndReplacesLeavingNoTemporary) {
  const fs::path out = dir_ / "out.svg";
  ASSERT_TRUE(write_file_atomically(out, "first").has_value());
  EXPECT_EQ(*read_file(out), "first");
  ASSERT_TRUE(write_file_atomically(out, "second, longer").has_value());
  EXPECT_EQ(*read_file(out), "second, longer");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.svg"});
}

TEST_F(FilesTest, AtomicWriteOfEmptyAndBinaryContents) {
  const std::string bytes("\0\x01\xff\n", 4);
  ASSERT_TRUE(write_file_atomically(dir_ / "b.bin", bytes).has_value());
  EXPECT_EQ(*read_file(dir_ / "b.bin"), bytes);
  ASSERT_TRUE(write_file_atomically(dir_ / "e.txt", "").has_value());
  EXPECT_EQ(*read_file(dir_ / "e.txt"), "");
}

TEST_F(FilesTest, AtomicWriteRespectsTheUmask) {
  const ::mode_t old = ::umask(022);
  ASSERT_TRUE(write_file_atomically(dir_ / "m.txt", "x").has_value());
  ::umask(old);
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "m.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST_F(FilesTest, AtomicWriteIntoAMissingFolderFailsAndCreatesNothing) {
  const auto err = write_file_atomically(dir_ / "missing" / "out.svg", "x");
  ASSERT_FALSE(err.has_value());
  EXPECT_EQ(err.error().code, ErrorCode::kIo);
  EXPECT_NE(err.error().detail.find("No such file or directory"), std::string::npos)
      << err.error().detail;
  EXPECT_TRUE(entries().empty());
}

TEST_F(FilesTest, AtomicWriteOntoADirectoryFailsAndLeavesItAlone) {
  fs::create_directories(dir_ / "sub");
  const auto err = write_file_atomically(dir_ / "sub", "x");
  ASSERT_FALSE(err.has_value());
  EXPECT_EQ(err.error().code, ErrorCode::kIo);
  EXPECT_EQ(err.error().detail, "is a directory, not a file");
  EXPECT_EQ(entries(), std::vector<std::string>{"sub"});
  EXPECT_TRUE(fs::is_empty(dir_ / "sub"));
}

TEST_F(FilesTest, AtomicWriteUnderAFileFails) {
  put(dir_ / "plain", "x");
  const auto err = write_file_atomically(dir_ / "plain" / "out.svg", "x");
  ASSERT_FALSE(err.has_value());
  EXPECT_EQ(err.error().code, ErrorCode::kIo);
  EXPECT_EQ(*read_file(dir_ / "plain"), "x");
  EXPECT_EQ(entries(), std::vector<std::string>{"plain"});
}

TEST_F(FilesTest, AtomicWriteIntoAReadOnlyFolderFailsAndKeepsTheOldFile) {
  // Root writes into read-only folders: under root the write runs as nobody.
  put(dir_ / "out.svg", "old");
  const fs::perms read_only = fs::perms::owner_read | fs::perms::owner_exec |
                              fs::perms::others_read | fs::perms::others_exec;
  fs::permissions(dir_, read_only);
  const std::string answer = testing::run_unprivileged(
      [&] { return testing::outcome_line(write_file_atomically(dir_ / "out.svg", "new")); });
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_EQ(answer.rfind("io: ", 0), 0U) << answer;
  EXPECT_NE(answer.find("ermission denied"), std::string::npos) << answer;
  EXPECT_EQ(*read_file(dir_ / "out.svg"), "old");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.svg"});
}

TEST_F(FilesTest, AtomicWriteToAFullDeviceFailsAndLeavesNothing) {
  // A write that fails after the temporary file exists, as on a full disk: a file-size limit on
  // this process (it binds root too). Exceeding it raises SIGXFSZ; ignored, write() fails EFBIG.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  struct sigaction old_action {};
  ASSERT_EQ(::sigaction(SIGXFSZ, &ignore, &old_action), 0);
  struct rlimit old_limit {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  struct rlimit small = old_limit;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const auto err = write_file_atomically(dir_ / "big.svg", std::string(5000, 'x'));
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  ::sigaction(SIGXFSZ, &old_action, nullptr);
  ASSERT_FALSE(err.has_value());
  EXPECT_EQ(err.error().code, ErrorCode::kIo);
  EXPECT_NE(err.error().detail.find("cannot be written"), std::string::npos) << err.error().detail;
  EXPECT_TRUE(entries().empty()) << "left behind: " << entries().front();
}

}  // namespace
}  // namespace landsite
