#pragma once
// Output folders written as a whole (FORMATS.md: "Nothing is written to an output file unless
// the command succeeds in full"): every file goes into a new folder beside the destination, which
// takes the destination's place only once all of them were written. A half-finished run leaves
// the destination as it was.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "landsite/expected.hpp"

namespace landsite::experiments {

/// The name of the marker file in every output folder: a folder that holds it (or an empty one)
/// may be replaced by a later run; any other existing folder is refused, so that a mistyped
/// --out never deletes someone's files.
inline constexpr const char* kMarkerFile = ".landsite-output";

/// Checks, before any work is done, that `dir` can be written as a whole: its parent is an
/// existing folder, and `dir` does not exist, or is an empty folder, or holds kMarkerFile.
/// Fails (kUsage or kIo, item = the path) otherwise.
Expected<void> check_output_folder(const std::filesystem::path& dir);

/// Writes a folder as a whole: creates a new folder beside `dir`, calls `fill` with its path
/// (`fill` writes the files and returns an error or nothing), adds kMarkerFile, and only then
/// puts the new folder in place of `dir` (an atomic exchange where the file system offers one,
/// renameat2 RENAME_EXCHANGE; otherwise two renames) and deletes the old contents. On any
/// failure the new folder is removed and `dir` is left untouched.
Expected<void> write_folder_atomically(
    const std::filesystem::path& dir,
    const std::function<Expected<void>(const std::filesystem::path&)>& fill);

/// One line naming the machine, for reports: CPU model, logical cores, architecture, operating
/// system and compiler (from /proc/cpuinfo, /etc/os-release, uname and the compiler itself).
std::string describe_machine();

/// The 1, 5 and 15 minute load averages ("0.52 0.61 0.70" from /proc/loadavg), or "unknown":
/// timings measured on a shared machine mean little without it.
std::string load_average();

}  // namespace landsite::experiments
