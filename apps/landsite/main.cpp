// landsite: choose where a spacecraft touches down on a hazardous small body.
// Parses the command line, runs one subcommand, and maps every outcome onto the exit codes of
// FORMATS.md (0 success, 1 no safe pose, 2 bad input or usage).

#include <CLI/CLI.hpp>
#include <exception>

#include "cli_common.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "landsite: the safe landing pose closest to a desired location, with the lander's real "
      "footprint"};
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
