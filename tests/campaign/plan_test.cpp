// Plans: expansion into cells and chunks, trial targets as a function of the trial's identity,
// and the confidence intervals against values computed by hand.

#include "campaign/plan.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "campaign/chunks.hpp"
#include "campaign/results.hpp"
#include "experiments/summary.hpp"
#include "support/files.hpp"

namespace landsite::campaign {
namespace {

namespace fs = std::filesystem;

// The plans of every test in one folder, removed when the binary ends.
fs::path write_plan(const std::string& name, const std::string& text) {
  static const testing::TempDir dir("plan_test");
  return dir.write(name, text);
}

const char* kPlan = R"({
  "name": "unit",
  "maps": [
    {"name": "sparse", "generate": {"region": [0, 0, 20, 20], "count": 10}, "seeds": [3, 5]},
    {"name": "dense", "generate": {"region": [0, 0, 20, 20], "count": 40}, "seeds": [1, 1]}
  ],
  "landers": [{"name": "paper", "from": "paper"}, {"name": "box", "pieces": [[[-1,-1],[1,-1],[1,1],[-1,1]]]}],
  "methods": ["exact", "circle"],
  "option_sets": [{"name": "plain"}, {"name": "margin", "margin": 0.25, "time-limit": "5"}],
  "targets": {"per_map": 7, "seed": 11},
  "chunk": 3
})";

TEST(Plan, ExpandsToCellsMapsAndChunks) {
  const auto plan = read_plan(write_plan("unit.json", kPlan));
  ASSERT_TRUE(plan) << plan.error().message();
  const auto cells = cells_of(*plan);
  ASSERT_EQ(cells.size(), 2U * 2U * 2U);
  EXPECT_EQ(cells[5].map_source, 1U);
  EXPECT_EQ(cells[5].lander, 0U);
  EXPECT_EQ(cells[5].option_set, 1U);
  EXPECT_EQ(plan->maps[0].map_count(), 3U);
  EXPECT_EQ(plan->maps[1].map_count(), 1U);
  EXPECT_EQ(plan->option_sets[1].settings.margin, 0.25);
  EXPECT_EQ(plan->option_sets[1].settings.time_limit_s, 5.0);
  const auto chunks = chunks_of(*plan, cells);
  // Per cell: maps x ceil(7 / 3) chunks of 3, 3 and 1 targets.
  ASSERT_EQ(chunks.size(), 4U * (3U * 3U) + 4U * (1U * 3U));
  std::size_t targets = 0;
  for (const Chunk& c : chunks) {
    EXPECT_LE(c.targets, 3U);
    targets += c.targets;
  }
  EXPECT_EQ(targets, (4U * 3U + 4U * 1U) * 7U);
  EXPECT_EQ(chunks[2].first_target, 6U);
  EXPECT_EQ(chunks[2].targets, 1U);
  EXPECT_EQ(chunks[3].map, 1U);
}

// Landing errors are solve options like any other: a plan names them, lists as JSON arrays.
TEST(Plan, OptionSetsCarryLandingErrors) {
  std::string text = kPlan;
  const std::string from = R"({"name": "plain"})";
  text.replace(text.find(from), from.size(),
               R"({"name": "robust", "dispersion": [0.2, 0.1, 90], "heading-error": 3},
                  {"name": "guaranteed", "sigma": "0.1,0.1", "min-safe-probability": 0.99})");
  const auto plan = read_plan(write_plan("robust.json", text));
  ASSERT_TRUE(plan) << plan.error().message();
  ASSERT_EQ(plan->option_sets.size(), 3U);
  const SolveSettings& robust = plan->option_sets[0].settings;
  ASSERT_TRUE(robust.error_bounds.has_value());
  EXPECT_EQ(robust.error_bounds->dispersion.a, 0.2);
  EXPECT_NEAR(robust.error_bounds->dispersion.angle_rad, kPi / 2.0, 1e-15);
  EXPECT_NEAR(robust.error_bounds->heading_error_rad, 3.0 * kPi / 180.0, 1e-15);
  const SolveSettings& guaranteed = plan->option_sets[1].settings;
  ASSERT_TRUE(guaranteed.error_model.has_value());
  EXPECT_EQ(guaranteed.error_model->sx, 0.1);
  EXPECT_EQ(guaranteed.min_safe_probability, 0.99);
  // A model without its probability means nothing to a solve: refused, naming the item.
  text = kPlan;
  text.replace(text.find(from), from.size(), R"({"name": "half", "sigma": [0.1, 0.1]})");
  const auto bad = read_plan(write_plan("half.json", text));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message().find("option_sets[0]"), std::string::npos)
      << bad.error().message();
}

// A map may be a scenario whose hazards come from a GIS layer; the layer is part of the plan's
// fingerprint, so --resume refuses a folder made before the layer changed.
TEST(Plan, MapsMayReadGisLayersWhichTheHashCovers) {
  const char* layer = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {},
     "geometry": {"type": "Polygon", "coordinates": [[[4, 4], [6, 4], [6, 6], [4, 6], [4, 4]]]}}]})";
  write_plan("rocks.geojson", layer);
  write_plan("gis_map.json", R"({"region": {"min": [0, 0], "max": [20, 20]},
    "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
    "hazards": [[[0, 18], [1, 18], [1, 19]], {"file": "rocks.geojson"}]})");
  const std::string text = R"({"name": "gis", "maps": [{"name": "m", "scenario": "gis_map.json"}],
    "landers": [{"name": "map", "from": "map"}], "methods": ["exact"],
    "option_sets": [{"name": "plain"}], "targets": {"per_map": 3, "seed": 1}})";
  const auto plan = read_plan(write_plan("gis_plan.json", text));
  ASSERT_TRUE(plan) << plan.error().message();
  ASSERT_TRUE(plan->maps[0].scenario.has_value());
  EXPECT_EQ(plan->maps[0].scenario->hazard_shapes.size(), 2U);
  const std::string before = plan->hash;
  write_plan("rocks.geojson",
             std::string(layer).replace(std::string(layer).find("[6, 6]"), 6, "[6, 7]"));
  const auto changed = read_plan(write_plan("gis_plan.json", text));
  ASSERT_TRUE(changed) << changed.error().message();
  EXPECT_NE(changed->hash, before);
}

TEST(Plan, TargetsDependOnTheTrialIdentityOnly) {
  const auto plan = read_plan(write_plan("unit.json", kPlan));
  ASSERT_TRUE(plan);
  const auto cells = cells_of(*plan);
  // The same map and index: the same target whatever the lander and option set.
  const Vec2 a = trial_target(*plan, cells[0], 1, 4);
  for (std::size_t c = 1; c < 4; ++c) {
    const Vec2 b = trial_target(*plan, cells[c], 1, 4);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
  }
  // Another map, index or map entry: another target; all inside the region.
  std::set<std::pair<double, double>> seen;
  for (std::size_t c : {0U, 4U}) {
    for (std::size_t m = 0; m < 3; ++m) {
      for (std::size_t t = 0; t < 7; ++t) {
        const Vec2 p = trial_target(*plan, cells[c], m, t);
        EXPECT_GE(p.x, 0.0);
        EXPECT_LT(p.x, 20.0);
        EXPECT_GE(p.y, 0.0);
        EXPECT_LT(p.y, 20.0);
        seen.insert({p.x, p.y});
      }
    }
  }
  EXPECT_EQ(seen.size(), 2U * 3U * 7U);
  // A fresh read of the same plan gives the same targets, bit for bit.
  const auto again = read_plan(write_plan("unit.json", kPlan));
  ASSERT_TRUE(again);
  const Vec2 b = trial_target(*again, cells_of(*again)[0], 1, 4);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(plan->hash, again->hash);
}

TEST(Plan, HashChangesWithThePlanAndTheTargetCount) {
  const auto plan = read_plan(write_plan("unit.json", kPlan));
  const auto fewer = read_plan(write_plan("unit.json", kPlan), 2);
  std::string other_text = kPlan;
  other_text.replace(other_text.find("\"seed\": 11"), 10, "\"seed\": 12");
  const auto other = read_plan(write_plan("other.json", other_text));
  ASSERT_TRUE(plan && fewer && other);
  EXPECT_EQ(fewer->targets_per_map, 2U);
  EXPECT_NE(plan->hash, fewer->hash);
  EXPECT_NE(plan->hash, other->hash);
}

TEST(Plan, CellScenarioHasTheCellsLander) {
  const auto plan = read_plan(write_plan("unit.json", kPlan));
  ASSERT_TRUE(plan);
  const auto cells = cells_of(*plan);
  const auto box = cell_scenario(*plan, cells[2], 0);  // sparse, box lander
  ASSERT_TRUE(box);
  ASSERT_EQ(box->lander.size(), 1U);
  EXPECT_EQ(box->hazards.size(), 10U);
  const auto paper = cell_scenario(*plan, cells[0], 0);
  ASSERT_TRUE(paper);
  EXPECT_EQ(paper->lander.size(), 5U);
  // Seeds 3 and 4 give different fields.
  const auto next = cell_scenario(*plan, cells[0], 1);
  ASSERT_TRUE(next);
  EXPECT_NE(paper->hazards[0].vertices()[0].x, next->hazards[0].vertices()[0].x);
}

// A scenario file's lander comes with the shapes its pieces were cut from; a cell's own lander
// replaces both, whatever its number of pieces.
TEST(Plan, CellLanderReplacesAScenarioFilesLanderShapes) {
  write_plan("paper_map.json", testing::slurp(testing::example_path("paper_map.json")));
  const auto plan = read_plan(write_plan("box_plan.json", R"({"maps": [
      {"name": "paper", "scenario": "paper_map.json"}],
    "landers": [{"name": "own", "from": "map"},
                {"name": "box", "pieces": [[[-1,-1],[1,-1],[1,1],[-1,1]]]}],
    "methods": ["circle"], "option_sets": [{"name": "plain"}], "targets": {"per_map": 1, "seed": 1}})"));
  ASSERT_TRUE(plan) << plan.error().message();
  const auto cells = cells_of(*plan);
  const auto own = cell_scenario(*plan, cells[0], 0);
  ASSERT_TRUE(own) << own.error().message();
  EXPECT_EQ(own->lander.size(), plan->maps[0].scenario->lander.size());
  const auto box = cell_scenario(*plan, cells[1], 0);
  ASSERT_TRUE(box) << box.error().message();
  ASSERT_EQ(box->lander.size(), 1U);
  EXPECT_TRUE(box->lander_shapes.empty());
}

TEST(Plan, TrialRowsReadBack) {
  const auto plan = read_plan(write_plan("unit.json", kPlan));
  ASSERT_TRUE(plan);
  SolveResult r;
  r.method = Method::kCircle;
  r.status = Status::kFeasible;
  r.target = {1.25, 0.1 + 0.2};
  r.pose = Pose2{{1.0 / 3.0, 2.0}, -0.5};
  r.offset = 0.123456789012345;
  r.offset_pct = 0.617283945061725;
  r.clearance = 1e-3;
  r.time_ms = 1.5;
  r.set_counter("nodes", 12);
  std::string row;
  append_trial_row(row, *plan, cells_of(*plan)[3], 2, 6, r);
  EXPECT_EQ(row.rfind("3,2,6,sparse,5,box,margin,1.25,0.30000000000000004,circle,feasible,", 0), 0U)
      << row;
  const auto back = parse_trial_row(std::string_view(row).substr(0, row.size() - 1));
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->method, r.method);
  EXPECT_EQ(back->status, r.status);
  EXPECT_EQ(back->target.y, r.target.y);
  ASSERT_TRUE(back->pose);
  EXPECT_EQ(back->pose->t.x, r.pose->t.x);
  EXPECT_EQ(back->offset_pct, r.offset_pct);
  EXPECT_EQ(back->clearance, r.clearance);
  EXPECT_TRUE(std::isnan(back->bound));
  EXPECT_NE(row.find(",nodes=12\n"), std::string::npos);
}

TEST(Intervals, WilsonAgainstHandValues) {
  // k = 0: [0, z^2 / (n + z^2)].
  const auto none = experiments::proportion_interval(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 3.841459 / 13.841459, 1e-6);
  // k = 5 of 10: symmetric about 1/2, half width z sqrt(n/4 + z^2/4) / (n + z^2).
  const auto half = experiments::proportion_interval(5, 10);
  const double z = experiments::kZ95;
  const double w = z * std::sqrt(2.5 + z * z / 4.0) / (10.0 + z * z);
  EXPECT_NEAR(half.lo, 0.5 - w, 1e-12);
  EXPECT_NEAR(half.hi, 0.5 + w, 1e-12);
  EXPECT_NEAR(half.lo, 0.2366, 1e-4);  // the textbook value
  EXPECT_TRUE(std::isnan(experiments::proportion_interval(0, 0).lo));
}

TEST(Intervals, MeanAgainstHandValues) {
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0};
  const auto i = experiments::mean_interval(v);
  const double half = experiments::kZ95 * std::sqrt(5.0 / 3.0) / 2.0;
  EXPECT_NEAR(i.lo, 2.5 - half, 1e-12);
  EXPECT_NEAR(i.hi, 2.5 + half, 1e-12);
  const std::vector<double> one{1.0};
  EXPECT_TRUE(std::isnan(experiments::mean_interval(one).lo));
}

}  // namespace
}  // namespace landsite::campaign
