// The scenario loader (FORMATS.md "Scenario file"): valid files load with their exact content,
// and every bad input is rejected with an error naming the item and the reason.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/bad_scenarios.hpp"
#include "landsite/io.hpp"
#include "support/files.hpp"

namespace landsite {
namespace {

using testing::source_dir;

LoadedScenario parse_ok(const std::string& text) {
  Expected<LoadedScenario> r = parse_scenario(text);
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message());
  return r ? std::move(*r) : LoadedScenario{};
}

// ---- valid input ---------------------------------------------------------------------------

TEST(ScenarioJson, ValidScenarioHasExactlyTheFilesContent) {
  const LoadedScenario loaded = parse_ok(testing::valid_scenario_text());
  const Scenario& s = loaded.scenario;
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(s.name, "small test map");
  EXPECT_EQ(s.region.min, (Vec2{0, 0}));
  EXPECT_EQ(s.region.max, (Vec2{10, 10}));
  ASSERT_EQ(s.lander.size(), 1u);
  EXPECT_EQ(s.lander[0].size(), 4u);
  EXPECT_DOUBLE_EQ(s.lander[0].area(), 1.0);
  ASSERT_EQ(s.hazards.size(), 2u);
  EXPECT_DOUBLE_EQ(s.hazards[0].area(), 2.0);  // triangle (2,2) (4,2) (3,4): base 2, height 2
  EXPECT_DOUBLE_EQ(s.hazards[1].area(), 4.0);
  ASSERT_TRUE(s.target.has_value());
  EXPECT_EQ(*s.target, (Vec2{5, 5}));
  EXPECT_EQ(s.weights, (Vec2{1, 1}));
}

TEST(ScenarioJson, OptionalKeysTakeTheirDefaults) {
  testing::ScenarioParts p;
  p.name.clear();
  p.target.clear();
  p.weights.clear();
  p.hazards = "[]";  // required, may be empty
  const Scenario s = parse_ok(testing::compose(p)).scenario;
  EXPECT_EQ(s.name, "");
  EXPECT_FALSE(s.target.has_value());
  EXPECT_EQ(s.weights, (Vec2{1, 1}));
  EXPECT_TRUE(s.hazards.empty());
}

TEST(ScenarioJson, ClockwisePolygonIsStoredCounterClockwiseWithClosingVertexDropped) {
  testing::ScenarioParts p;
  // Clockwise, with the first vertex repeated at the end and a consecutive duplicate.
  p.hazards = "[[[2, 2], [2, 4], [2, 4], [4, 4], [4, 2], [2, 2]]]";
  const Scenario s = parse_ok(testing::compose(p)).scenario;
  ASSERT_EQ(s.hazards.size(), 1u);
  EXPECT_EQ(s.hazards[0].size(), 4u);
  EXPECT_GT(signed_area2(s.hazards[0].vertices()), 0.0);
  EXPECT_DOUBLE_EQ(s.hazards[0].area(), 4.0);
}

TEST(ScenarioJson, NumbersInEveryJsonFormAreRead) {
  testing::ScenarioParts p;
  p.region = R"({"min": [-1.5e1, -0], "max": [2E1, 1.0e+1]})";
  p.weights = "[2, 0.5]";
  p.target = "[1e-3, -7]";
  const Scenario s = parse_ok(testing::compose(p)).scenario;
  EXPECT_EQ(s.region.min, (Vec2{-15, 0}));
  EXPECT_EQ(s.region.max, (Vec2{20, 10}));
  EXPECT_EQ(s.weights, (Vec2{2, 0.5}));
  EXPECT_EQ(*s.target, (Vec2{1e-3, -7}));
}

TEST(ScenarioJson, UnderflowingNumberReadsAsZero) {
  // strtod rounds 1e-400 to 0 (a finite value, and the nearest double): accepted.
  testing::ScenarioParts p;
  p.target = "[1e-400, 5]";
  EXPECT_EQ(*parse_ok(testing::compose(p)).scenario.target, (Vec2{0, 5}));
}

TEST(ScenarioJson, Utf8ByteOrderMarkIsAccepted) {
  EXPECT_EQ(parse_ok("\xEF\xBB\xBF" + testing::valid_scenario_text()).scenario.hazards.size(), 2u);
}

TEST(ScenarioJson, UnknownKeysAreIgnoredWithAWarningNamingThem) {
  testing::ScenarioParts p;
  p.extra = R"("author": "me", "version": 3)";
  p.region = R"({"min": [0, 0], "max": [10, 10], "units": "m"})";
  const LoadedScenario loaded = parse_ok(testing::compose(p));
  ASSERT_EQ(loaded.warnings.size(), 3u);
  EXPECT_EQ(loaded.warnings[0], "author: unknown key, ignored");
  EXPECT_EQ(loaded.warnings[1], "version: unknown key, ignored");
  EXPECT_EQ(loaded.warnings[2], "region.units: unknown key, ignored");
  EXPECT_EQ(loaded.scenario.hazards.size(), 2u);
}

TEST(ScenarioJson, BundledExamplesLoad) {
  for (const char* file : {"examples/paper_map.json", "examples/grid_map.json"}) {
    Expected<LoadedScenario> r = load_scenario(source_dir() / file);
    ASSERT_TRUE(r.has_value()) << file << ": " << r.error().message();
    EXPECT_TRUE(r->warnings.empty()) << file;
    EXPECT_FALSE(r->scenario.hazards.empty()) << file;
    EXPECT_FALSE(r->scenario.lander.empty()) << file;
    EXPECT_TRUE(validate(r->scenario).has_value()) << file;
  }
  // paper_map: the paper's four-legged lander (body and four feet) on a 20 x 20 map.
  const Scenario s = load_scenario(source_dir() / "examples/paper_map.json")->scenario;
  EXPECT_EQ(s.lander.size(), 5u);
  EXPECT_DOUBLE_EQ(s.d_sr(), 20.0);
}

TEST(ScenarioJson, LoadScenarioReportsFileErrorsAsIo) {
  const Expected<LoadedScenario> r = load_scenario("/nonexistent/landsite/scenario.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_NE(r.error().detail.find("no such file"), std::string::npos) << r.error().detail;
}

TEST(ScenarioJson, NonConvexPolygonIsDecomposedUnlessSwitchedOff) {
  testing::ScenarioParts p;
  p.hazards = "[[[6, 6], [8, 6], [7, 6.5], [8, 8], [6, 8]]]";
  const Expected<LoadedScenario> r = parse_scenario(testing::compose(p));
  ASSERT_TRUE(r.has_value()) << r.error().message();
  EXPECT_EQ(r->scenario.hazard_shapes.size(), 1u);
  // One reflex vertex: two or three convex pieces (at most 2r + 1).
  EXPECT_GE(r->scenario.hazards.size(), 2u);
  EXPECT_LE(r->scenario.hazards.size(), 3u);
  LoadOptions convex_only;
  convex_only.decompose_nonconvex = false;
  const Expected<LoadedScenario> off = parse_scenario(testing::compose(p), convex_only);
  ASSERT_FALSE(off.has_value());
  EXPECT_EQ(off.error().item, "hazards[0]");
  EXPECT_NE(off.error().detail.find("not convex"), std::string::npos) << off.error().detail;
}

// ---- one test per bad input ----------------------------------------------------------------

class BadScenarioTest : public ::testing::TestWithParam<testing::BadScenario> {};

TEST_P(BadScenarioTest, IsRejectedNamingItemAndReason) {
  const testing::BadScenario& c = GetParam();
  const Expected<LoadedScenario> r = parse_scenario(c.text);
  ASSERT_FALSE(r.has_value()) << "accepted: " << c.name;
  const Error& e = r.error();
  EXPECT_EQ(e.code, c.code) << e.message();
  EXPECT_TRUE(testing::item_matches(c.item, e.item))
      << "item '" << e.item << "', expected '" << c.item << "': " << e.message();
  EXPECT_NE(e.detail.find(c.reason), std::string::npos)
      << "reason '" << e.detail << "' lacks '" << c.reason << "'";
  // A message meant for a person: one short line of printable text, whatever the input was.
  const std::string m = e.message();
  EXPECT_LT(m.size(), 400u) << m;
  for (const char ch : m) {
    EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << "unprintable byte in: " << m;
  }
}

INSTANTIATE_TEST_SUITE_P(AllCases, BadScenarioTest, ::testing::ValuesIn(testing::bad_scenarios()),
                         [](const ::testing::TestParamInfo<testing::BadScenario>& param) {
                           return param.param.name;
                         });

TEST(ScenarioJson, TheBadCasesAreVariationsOfAValidText) {
  // Guards the table itself: its base text must load, so each case fails for its own reason.
  EXPECT_TRUE(parse_scenario(testing::valid_scenario_text()).has_value());
}

TEST(ScenarioJson, ParseErrorPositionIsTheLineAndColumnOfTheFault) {
  const Expected<LoadedScenario> r = parse_scenario("{\n  \"region\": {\"min\": [0, 0],\n  x");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kParse);
  EXPECT_EQ(r.error().item, "line 3, column 3");
  EXPECT_NE(r.error().detail.find("(in region)"), std::string::npos) << r.error().detail;
}

TEST(ScenarioJson, EveryTruncationOfAValidFileIsAnErrorNotACrash) {
  const std::string valid = testing::valid_scenario_text();
  // The text ends in "}\n": every proper prefix up to the closing brace is incomplete.
  for (std::size_t n = 0; n + 2 < valid.size(); ++n) {
    const Expected<LoadedScenario> r = parse_scenario(valid.substr(0, n));
    ASSERT_FALSE(r.has_value()) << "prefix of " << n << " bytes accepted";
    EXPECT_EQ(r.error().code, ErrorCode::kParse) << n << ": " << r.error().message();
  }
}

// The lander of `landsite terrain --lander` and of a campaign's terrain maps: a scenario file
// (only "lander" is read), a lander object or a bare list of polygons; errors name the item.
TEST(ScenarioJson, LanderFromAScenarioALanderFileOrABareList) {
  const std::string square = "[[-1, -1], [1, -1], [1, 1], [-1, 1]]";
  for (const std::string& text :
       {"[" + square + "]", R"({"lander": [)" + square + "]}",
        R"({"name": "x", "hazards": "not read", "lander": [)" + square + "]}"}) {
    const auto lander = parse_lander(text);
    ASSERT_TRUE(lander) << text << ": " << lander.error().message();
    ASSERT_EQ(lander->size(), 1u) << text;
    EXPECT_EQ((*lander)[0].size(), 4u) << text;
  }
  const struct {
    std::string text, item, detail;
  } bad[] = {
      {"{", "", "is not valid JSON"},
      {R"({"hazards": []})", "lander", "missing"},
      {"[]", "lander", "is not a list of polygons"},
      {R"([[[0, 0], [1, 0], [0, 1]], 3])", "lander[1]", "is not a list of [x, y] vertices"},
      {R"([[[0, 0], [1, 0], ["a", 1]]])", "lander[0]", "is not a list of [x, y] vertices"},
  };
  for (const auto& b : bad) {
    const auto lander = parse_lander(b.text);
    ASSERT_FALSE(lander) << b.text;
    EXPECT_EQ(lander.error().code, ErrorCode::kInvalid) << b.text;
    EXPECT_EQ(lander.error().item, b.item) << b.text;
    EXPECT_EQ(lander.error().detail, b.detail) << b.text;
  }
  // A non-convex or degenerate polygon: refused by the polygon's own check, naming the piece.
  const auto flat = parse_lander("[[[0, 0], [1, 0], [2, 0]]]");
  ASSERT_FALSE(flat);
  EXPECT_EQ(flat.error().item, "lander[0]");
}

}  // namespace
}  // namespace landsite
