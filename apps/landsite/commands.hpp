#pragma once
// The subcommands of `landsite`. Each registers itself on the root app; its callback does the
// work and stores the process exit code (FORMATS.md "Exit codes") in `exit_code`.

#include <CLI/CLI.hpp>

namespace landsite::cli {

void register_solve(CLI::App& root, int& exit_code);
void register_verify(CLI::App& root, int& exit_code);
void register_render(CLI::App& root, int& exit_code);
void register_generate(CLI::App& root, int& exit_code);
void register_export_miqp(CLI::App& root, int& exit_code);
void register_montecarlo(CLI::App& root, int& exit_code);
void register_experiment(CLI::App& root, int& exit_code);
void register_convert(CLI::App& root, int& exit_code);
void register_terrain(CLI::App& root, int& exit_code);
void register_serve(CLI::App& root, int& exit_code);
void register_campaign(CLI::App& root, int& exit_code);
void register_assess(CLI::App& root, int& exit_code);

}  // namespace landsite::cli
