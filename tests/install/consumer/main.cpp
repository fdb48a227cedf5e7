// A user of the installed library: load a scenario, solve its target, check the pose with
// verify, print the record and draw it. Usage: landsite_consumer SCENARIO PICTURE
#include <cstdio>
#include <landsite/io.hpp>
#include <landsite/render.hpp>
#include <landsite/solve.hpp>
#include <landsite/verify.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: landsite_consumer SCENARIO PICTURE\n");
    return 2;
  }
  auto loaded = landsite::load_scenario(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s: %s\n", argv[1], loaded.error().message().c_str());
    return 2;
  }
  const landsite::Scenario& scenario = loaded->scenario;
  landsite::Planner planner(scenario);
  const landsite::SolveResult result = planner.solve(*scenario.target, landsite::SolveSettings{});
  if (!result.pose || !landsite::verify(scenario, *result.pose).safe) return 1;
  std::printf("%s\n", landsite::result_to_json(result, scenario).c_str());

  landsite::RenderOptions options;
  options.target = scenario.target;
  options.poses.push_back({*result.pose, "consumer", true, 0x1f5fd6});
  if (const auto error = landsite::render_to_file(scenario, options, argv[2])) {
    std::fprintf(stderr, "%s: %s\n", argv[2], error->message().c_str());
    return 2;
  }
  return 0;
}
