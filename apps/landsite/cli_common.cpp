#include "cli_common.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "landsite/frontend.hpp"

namespace landsite::cli {

std::string bundled_example(std::string_view name) {
  namespace fs = std::filesystem;
  // /proc/self/exe rather than argv[0]: it is the executable's real path whatever the PATH
  // lookup or symbolic links that led to it. LANDSITE_EXAMPLES_FROM_BIN is the installed
  // examples folder relative to the installed executable's folder.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed =
        (exe.parent_path() / LANDSITE_EXAMPLES_FROM_BIN / name).lexically_normal();
    if (fs::is_regular_file(installed, ec)) return installed.string();
  }
  return (fs::path(LANDSITE_SOURCE_EXAMPLES) / name).string();
}

void report_error(std::string_view file, const Error& error) {
  if (file.empty()) {
    fmt::print(stderr, "landsite: error: {}\n", error.message());
  } else {
    fmt::print(stderr, "landsite: error: {}: {}\n", file, error.message());
  }
}

void report_usage(std::string_view message) {
  fmt::print(stderr, "landsite: error: {}\n", message);
}

std::optional<Scenario> load_scenario_or_report(
    const std::string& path, std::span<const std::filesystem::path> hazard_layers) {
  // Hazards entries {"file": ...} read GIS layers (FORMATS.md "GIS layers").
  auto loaded = read_scenario(path);
  if (!loaded) {
    report_error(path, loaded.error());
    return std::nullopt;
  }
  for (const std::string& w : loaded->warnings) {
    fmt::print(stderr, "landsite: warning: {}: {}\n", path, w);
  }
  if (auto added = add_hazard_layers(loaded->scenario, hazard_layers); !added) {
    report_error("", added.error());  // the error names the layer's file
    return std::nullopt;
  }
  return std::move(loaded->scenario);
}

CLI::Validator non_empty(std::string what) {
  return CLI::Validator(
      [what](std::string& v) { return v.empty() ? "is empty, not " + what : std::string(); }, "",
      "non-empty");
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& v) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x) || !(x > 0.0)) {
          return "must be a positive finite number, not '" + v.substr(0, 40) + "'";
        }
        return std::string();
      },
      "POSITIVE", "positive");
}

namespace {

// One row of the option table as a command-line option that parses into `settings`.
void add_table_option(CLI::App* cmd, const OptionInfo& info, SolveSettings& settings) {
  const std::string flag = "--" + std::string(info.name);
  const OptionInfo* option = &info;
  if (info.is_flag()) {
    cmd->add_flag_callback(
        flag, [option, &settings] { (void)option->set(settings, "true"); }, std::string(info.help));
    return;
  }
  cmd->add_option_function<std::string>(
         flag,
         [option, &settings](const std::string& value) {
           if (auto set = option->set(settings, value); !set) {
             throw CLI::ValidationError(set.error().message());
           }
         },
         std::string(info.help))
      ->type_name(std::string(info.value_name));
}

}  // namespace

void add_solver_options(CLI::App* cmd, SolveSettings& settings,
                        std::initializer_list<std::string_view> names) {
  for (const OptionInfo& info : solve_options()) {
    if (std::find(names.begin(), names.end(), info.name) != names.end()) {
      add_table_option(cmd, info, settings);
    }
  }
}

void add_solver_options(CLI::App* cmd, SolveSettings& settings) {
  for (const OptionInfo& info : solve_options()) add_table_option(cmd, info, settings);
}

CLI::Option* add_method_option(CLI::App* cmd, std::string& method) {
  std::string help = "the method:";
  for (const MethodInfo& m : kMethods) {
    help += fmt::format("\n  {:<7} {}", m.name, m.summary);
  }
  return cmd->add_option("--method", method, help)->capture_default_str();
}

CLI::Option* add_methods_option(CLI::App* cmd, std::string& methods) {
  return cmd->add_option("--methods", methods, "comma-separated, of: " + method_names())
      ->capture_default_str();
}

bool finish_solver_options(std::string_view name, SolveSettings& settings) {
  const auto method = parse_method(name);
  if (!method) {
    report_usage(fmt::format("--method: unknown method '{}' ({})", name, method_names()));
    return false;
  }
  settings.method = *method;
  if (auto checked = check_settings(settings); !checked) {
    report_usage(checked.error().message());
    return false;
  }
  return true;
}

bool finish_solver_options(std::span<const Method> methods, const SolveSettings& settings) {
  if (auto checked = check_settings_for_any(settings, methods); !checked) {
    report_usage(checked.error().message());
    return false;
  }
  return true;
}

std::optional<Vec2> parse_point(std::string_view text) {
  const auto v = parse_numbers(text);
  if (!v || v->size() != 2) return std::nullopt;
  return Vec2{(*v)[0], (*v)[1]};
}

std::optional<Pose2> parse_pose(std::string_view text) {
  const auto v = parse_numbers(text);
  if (!v || v->size() != 3) return std::nullopt;
  return Pose2{{(*v)[0], (*v)[1]}, (*v)[2]};
}

}  // namespace landsite::cli
