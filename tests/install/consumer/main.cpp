// A user of the installed library: load a scenario, solve its target with a margin set through
// the front end's option table, check the pose with verify, print the record and draw it.
// Usage: landsite_consumer SCENARIO PICTURE
#include <cstdio>
#include <landsite/landsite.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: landsite_consumer SCENARIO PICTURE\n");
    return 2;
  }
  auto loaded = landsite::read_scenario(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s: %s\n", argv[1], loaded.error().message().c_str());
    return 2;
  }
  const landsite::Scenario& scenario = loaded->scenario;
  landsite::Planner planner(scenario);
  landsite::SolveSettings settings;
  if (auto applied = landsite::apply_option(settings, "margin", "0.05"); !applied) {
    std::fprintf(stderr, "%s\n", applied.error().message().c_str());
    return 2;
  }
  const landsite::SolveResult result = landsite::solve_record(planner, *scenario.target, settings);
  if (!result.pose || !landsite::verify(scenario, *result.pose).safe) return 1;
  std::printf("%s\n", landsite::result_to_json(result, scenario).c_str());

  landsite::RenderOptions options;
  options.target = scenario.target;
  options.poses.push_back({*result.pose, "consumer", true, 0x1f5fd6});
  if (const auto error = landsite::render_to_file(scenario, options, argv[2]); !error) {
    std::fprintf(stderr, "%s: %s\n", argv[2], error.error().message().c_str());
    return 2;
  }
  return 0;
}
