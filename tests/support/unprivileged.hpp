#pragma once
// Checks that file permissions refuse something: they bind every user but the superuser, and CI
// runs as root. Under root the checked operation runs as the user `nobody` instead (the
// executable through util-linux's `setpriv`, a library call in a forked child that drops its
// privileges); under any other user it runs as that user. Either way it runs: nothing skips.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "landsite/expected.hpp"
#include "support/process.hpp"

namespace landsite::testing {

/// True when this process runs as the superuser, whom file permissions do not bind.
bool running_as_root();

/// Lets every user search and read `dir` (mode 0755): TempDir makes folders only its owner can
/// enter, and `nobody` must reach the file whose own permissions are under test.
void open_to_others(const std::filesystem::path& dir);

/// run_landsite(args, cwd) as a user that file permissions bind: as `nobody` under root.
ProcessResult run_landsite_unprivileged(const std::vector<std::string>& args,
                                        const std::filesystem::path& cwd = {});

/// Runs `check` in a forked child, as `nobody` under root, and returns what it returned. A
/// child that cannot drop its privileges, or that ends without answering, returns a message
/// that starts with "run_unprivileged:". `check` must not use GoogleTest assertions (they would
/// be lost with the child): it says what it saw in its return value.
std::string run_unprivileged(const std::function<std::string()>& check);

/// An outcome as one line a forked child can hand back: "done" on success, else
/// "<code>: <detail>" with the code's name ("io", "parse", "invalid", "usage").
std::string outcome_line(const Expected<void>& outcome);
std::string outcome_line(const Error& err);

}  // namespace landsite::testing
