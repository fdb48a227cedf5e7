// The interval bound relaxes only the obstacles that can hold its answer, and the exact solve
// builds only those (docs/certificate.md section 4, "Lazy relaxation"). Against the answers
// computed the plain way: every obstacle built (and relaxed), and one nearest-free-point query
// over all of them.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "core/hazard_index.hpp"
#include "exact/free_point.hpp"
#include "exact/heading_solver.hpp"
#include "landsite/robust.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::lopsided_lander;
using testing::paper_lander;
using testing::random_map;

// The query the solver itself makes (the region, the W-norm, a tenth of the tolerance as the
// depth that counts).
FreePointQuery solver_query(const Scenario& s, Vec2 target, double limit) {
  FreePointQuery q;
  q.target = target;
  q.weights = s.weights;
  q.region = s.region;
  q.limit = limit;
  q.inside_tol = 0.1 * s.tolerance();
  return q;
}

// The bound about F from all relaxed obstacles of the prepared heading.
std::optional<FreePoint> bound_from_every_obstacle(PreparedHeading& prepared, const Scenario& s,
                                                   Vec2 target, double half_width, double limit) {
  prepared.relax_all(half_width, {0.0, 0.0});
  FreePointWorkspace ws;
  return nearest_free_point(prepared.bound_obstacles(), solver_query(s, target, limit), ws);
}

void expect_same_bound(const Scenario& s, HeadingSolver& solver, unsigned seed, int& compared) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    const Vec2 target{10.0 * unit(rng), 10.0 * unit(rng)};
    const double theta_m = -kPi + 2.0 * kPi * unit(rng);
    const double w = std::pow(10.0, -4.0 * unit(rng));
    const double limit = 0.5 + 3.0 * unit(rng);
    PreparedHeading prepared = solver.prepare(theta_m, target, limit);
    const auto lazy = prepared.bound(w, limit);
    const auto full = bound_from_every_obstacle(prepared, s, target, w, limit);
    const std::string where = "seed " + std::to_string(seed) + " case " + std::to_string(i);
    ASSERT_EQ(lazy.has_value(), full.has_value()) << where;
    if (!lazy) continue;
    // The same point set, so the same nearest distance up to the rounding of the candidates.
    EXPECT_NEAR(lazy->distance, full->distance, 1e-12) << where;
    ++compared;
  }
}

// The exact solve at one heading, its obstacles built as its queries need them, against one
// query over every obstacle built at once.
void expect_same_exact_answer(const Scenario& s, HeadingSolver& solver, unsigned seed,
                              int& compared) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    const Vec2 target{10.0 * unit(rng), 10.0 * unit(rng)};
    const double theta = -kPi + 2.0 * kPi * unit(rng);
    const double limit = 0.5 + 3.0 * unit(rng);
    PreparedHeading prepared = solver.prepare(theta, target, limit);
    const auto lazy = prepared.solve(limit);
    const std::size_t built = prepared.obstacles().size();
    ObstacleSet all;
    solver.build_obstacles(theta, solver.reach_box(target, limit), target, limit, all);
    const FreePointQuery q = solver_query(s, target, limit);
    FreePointWorkspace ws;
    const auto full = nearest_free_point(all, q, ws);
    const std::string where = "seed " + std::to_string(seed) + " case " + std::to_string(i);
    EXPECT_LE(built, all.size()) << where;
    ASSERT_EQ(lazy.has_value(), full.has_value()) << where;
    if (!lazy) continue;
    EXPECT_NEAR(lazy->distance, full->distance, 1e-12) << where;
    EXPECT_TRUE(is_free(all, q, lazy->p)) << where;
    ++compared;
  }
}

// Runs `check` on four random maps (the paper lander and one without symmetry) and returns how
// many cases it compared.
template <class Check>
int on_random_maps(unsigned first_seed, Check check) {
  int compared = 0;
  for (unsigned seed = first_seed; seed < first_seed + 4; ++seed) {
    const Scenario s =
        random_map(seed, 30, 10.0, 0.2, 1.5, seed % 2 ? lopsided_lander() : paper_lander());
    const HazardIndex index(s.hazards);
    HeadingSolver solver(s, index);
    check(s, solver, seed, compared);
  }
  return compared;
}

TEST(LazyRelaxation, GivesTheBoundOfEveryRelaxedObstacle) {
  // Most cases have a free point within the limit.
  EXPECT_GT(on_random_maps(71, expect_same_bound), 150);
}

TEST(LazyBuild, GivesTheExactAnswerOfEveryObstacle) {
  EXPECT_GT(on_random_maps(91, expect_same_exact_answer), 150);
}

TEST(LazyRelaxation, GivesTheBoundOfEveryRelaxedObstacleWithGrownHazards) {
  int compared = 0;
  for (unsigned seed = 81; seed < 85; ++seed) {
    const Scenario original =
        random_map(seed, 30, 10.0, 0.2, 1.5, seed % 2 ? lopsided_lander() : paper_lander());
    ErrorBounds bounds;
    bounds.dispersion = {0.25, 0.1, 0.3 * seed};
    bounds.heading_error_rad = 0.03;
    const Scenario s = robust_scenario(original, bounds);
    const HazardIndex index(s.hazards);
    HeadingSolver solver(s, index);
    solver.set_hazard_growth(original.hazards, ellipse_polygon(bounds.dispersion));
    expect_same_bound(s, solver, seed, compared);
  }
  EXPECT_GT(compared, 100);
}

}  // namespace
}  // namespace landsite
