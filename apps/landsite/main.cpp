// landsite: choose where a spacecraft touches down on a hazardous small body.
// Parses the command line, runs one subcommand, and maps every outcome onto the exit codes of
// FORMATS.md (0 success, 1 no safe pose, 2 bad input or usage).

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <string_view>

#include "cli_common.hpp"
#include "commands.hpp"

namespace {

std::string subcommand_names(CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (!names.empty()) names += ", ";
    names += sub->get_name();
  }
  return names;
}

// `landsite` alone prints the usage with every subcommand and `landsite foo` names the
// unknown word, both on stderr with exit code 2 (FORMATS.md "Exit codes"): CLI11 alone
// answers both with "A subcommand is required". Options (--help, --version) go to CLI11.
bool subcommand_missing(CLI::App& app, int argc, char** argv) {
  if (argc < 2) {
    landsite::cli::report_usage("no subcommand given");
    fmt::print(stderr, "{}", app.help());
    return true;
  }
  const std::string_view first = argv[1];
  if (first.empty() || first[0] != '-') {
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      if (sub->check_name(std::string(first))) return false;
    }
    landsite::cli::report_usage(
        fmt::format("'{}' is not a subcommand; the subcommands are: {} (landsite --help)",
                    first.substr(0, 60), subcommand_names(app)));
    return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "landsite: the safe landing pose closest to a desired location, with the lander's real "
      "footprint"};
  app.name("landsite");  // the usage names the program, not the path it was started by
  app.require_subcommand(1);
  // The version and the commit of the build (git describe at configure time, "unknown" outside
  // a git checkout); apps/landsite/CMakeLists.txt.
  app.set_version_flag("--version",
                       "landsite " LANDSITE_VERSION " (commit " LANDSITE_GIT_DESCRIBE ")");
  int exit_code = landsite::cli::kExitOk;
  landsite::cli::register_solve(app, exit_code);
  landsite::cli::register_verify(app, exit_code);
  landsite::cli::register_render(app, exit_code);
  landsite::cli::register_generate(app, exit_code);
  landsite::cli::register_export_miqp(app, exit_code);
  landsite::cli::register_montecarlo(app, exit_code);
  landsite::cli::register_experiment(app, exit_code);
  landsite::cli::register_convert(app, exit_code);
  landsite::cli::register_terrain(app, exit_code);
  landsite::cli::register_serve(app, exit_code);
  landsite::cli::register_campaign(app, exit_code);
  landsite::cli::register_assess(app, exit_code);
  if (subcommand_missing(app, argc, argv)) return landsite::cli::kExitBadInput;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 has its own exit codes; the contract has one for every usage error.
    landsite::cli::report_usage(e.what());
    return landsite::cli::kExitBadInput;
  } catch (const std::exception& e) {
    landsite::cli::report_usage(e.what());
    return landsite::cli::kExitBadInput;
  }
  return exit_code;
}
