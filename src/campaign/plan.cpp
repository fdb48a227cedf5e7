#include "campaign/plan.hpp"

#include <fmt/format.h>

#include "experiments/trials.hpp"

namespace landsite::campaign {
namespace {

// splitmix64's finaliser: every input bit moves every output bit, so that neighbouring trial
// numbers give unrelated seeds (mt19937_64 seeded with 1, 2, 3 starts out correlated).
std::uint64_t mix(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::size_t MapSource::map_count() const noexcept {
  return field ? static_cast<std::size_t>(last_seed - first_seed) + 1 : 1;
}

Box2 MapSource::region() const noexcept { return field ? field->region : scenario->region; }

std::vector<Cell> cells_of(const Plan& plan) {
  std::vector<Cell> cells;
  for (std::size_t m = 0; m < plan.maps.size(); ++m) {
    for (std::size_t l = 0; l < plan.landers.size(); ++l) {
      for (std::size_t o = 0; o < plan.option_sets.size(); ++o) cells.push_back({m, l, o});
    }
  }
  return cells;
}

std::string cell_name(const Plan& plan, const Cell& cell) {
  return fmt::format("{} / {} / {}", plan.maps[cell.map_source].name,
                     plan.landers[cell.lander].name, plan.option_sets[cell.option_set].name);
}

std::uint64_t map_seed(const MapSource& source, std::size_t map) noexcept {
  return source.field ? source.first_seed + map : 0;
}

Vec2 trial_target(const Plan& plan, const Cell& cell, std::size_t map, std::size_t target) {
  std::uint64_t seed = mix(plan.target_seed);
  seed = mix(seed ^ cell.map_source);
  seed = mix(seed ^ map);
  seed = mix(seed ^ target);
  experiments::UniformRng rng(seed);
  const Box2 region = plan.maps[cell.map_source].region();
  const Vec2 size = region.size();
  // Two statements: the order of the two draws must not be left to the compiler.
  const double x = region.min.x + rng.next() * size.x;
  const double y = region.min.y + rng.next() * size.y;
  return {x, y};
}

Expected<Scenario> cell_scenario(const Plan& plan, const Cell& cell, std::size_t map) {
  const MapSource& source = plan.maps[cell.map_source];
  Scenario scenario;
  if (source.scenario) {
    scenario = *source.scenario;
  } else {
    BoulderFieldSettings settings = *source.field;
    settings.seed = map_seed(source, map);
    auto field = generate_boulder_field(settings);
    if (!field) return Unexpected{field.error()};
    scenario = std::move(field->scenario);
  }
  const LanderSpec& lander = plan.landers[cell.lander];
  if (!lander.pieces.empty()) {
    // The cell's pieces replace the map's lander, and with it the map's record of which shape
    // each piece came from (a scenario file's lander shapes): the pieces are their own shapes.
    scenario.lander = lander.pieces;
    scenario.lander_shapes.clear();
    scenario.lander_shape_of.clear();
  }
  if (auto valid = validate(scenario); !valid) return Unexpected{valid.error()};
  return scenario;
}

}  // namespace landsite::campaign
