// The boulder-field generator: reproducible from its seed, inside its settings, power-law
// sizes (a Kolmogorov-Smirnov check against the truncated law), and a scenario file that reads
// back to exactly the same numbers.

#include "landsite/generate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "landsite/io.hpp"

namespace landsite {
namespace {

BoulderFieldSettings small(std::uint64_t seed) {
  BoulderFieldSettings s;
  s.region = {{-20.0, 10.0}, {30.0, 40.0}};
  s.count = 500;
  s.seed = seed;
  return s;
}

TEST(BoulderField, SameSeedSameFileOtherSeedOtherField) {
  const auto a = generate_boulder_field(small(7));
  const auto b = generate_boulder_field(small(7));
  const auto c = generate_boulder_field(small(8));
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(scenario_to_json_text(a->scenario), scenario_to_json_text(b->scenario));
  EXPECT_NE(scenario_to_json_text(a->scenario), scenario_to_json_text(c->scenario));
}

TEST(BoulderField, HonoursCountRegionSizesAndVertexCounts) {
  BoulderFieldSettings s = small(3);
  s.min_vertices = 4;
  s.max_vertices = 6;
  s.decimals = 6;
  const auto f = generate_boulder_field(s);
  ASSERT_TRUE(f);
  const Scenario& sc = f->scenario;
  ASSERT_EQ(sc.hazards.size(), 500u);
  ASSERT_EQ(f->centres.size(), 500u);
  ASSERT_EQ(f->radii.size(), 500u);
  EXPECT_EQ(sc.region.min, s.region.min);
  EXPECT_EQ(sc.region.max, s.region.max);
  ASSERT_TRUE(sc.target);
  EXPECT_EQ(*sc.target, (Vec2{5.0, 25.0}));  // the region's centre
  EXPECT_EQ(sc.lander.size(), paper_lander().size());
  EXPECT_TRUE(validate(sc).has_value());
  const double rounding = 0.5e-6 * std::sqrt(2.0);
  for (std::size_t k = 0; k < sc.hazards.size(); ++k) {
    const ConvexPolygon& h = sc.hazards[k];
    const double r = f->radii[k];
    EXPECT_GE(r, s.r_min);
    EXPECT_LE(r, s.r_max);
    EXPECT_TRUE(sc.region.contains(f->centres[k]));
    EXPECT_GE(h.size(), 3u);
    EXPECT_LE(h.size(), 6u);
    for (const Vec2 v : h.vertices()) {
      const double d = norm(v - f->centres[k]);
      EXPECT_LE(d, r + rounding);
      EXPECT_GE(d, 0.7 * r - rounding);
    }
  }
}

TEST(BoulderField, SizesFollowTheTruncatedPowerLaw) {
  BoulderFieldSettings s;
  s.count = 20000;
  s.alpha = 2.2;
  s.r_min = 0.2;
  s.r_max = 5.0;
  s.seed = 11;
  const auto f = generate_boulder_field(s);
  ASSERT_TRUE(f);
  std::vector<double> r = f->radii;
  std::sort(r.begin(), r.end());
  // P(R <= x) = (r_min^-a - x^-a) / (r_min^-a - r_max^-a), from N(>x) ~ x^-a truncated.
  const double lo = std::pow(s.r_min, -s.alpha);
  const double hi = std::pow(s.r_max, -s.alpha);
  double ks = 0.0;
  const double n = static_cast<double>(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double cdf = (lo - std::pow(r[i], -s.alpha)) / (lo - hi);
    ks = std::max({ks, std::abs(cdf - i / n), std::abs(cdf - (i + 1) / n)});
  }
  // The 0.1 % critical value of the one-sample KS statistic is 1.95 / sqrt(n) = 0.0138.
  EXPECT_LT(ks, 0.0138);
  // And the cumulative slope itself: N(>2 r_min) / N(>r_min) ~ 2^-alpha.
  const auto above = [&](double x) {
    return static_cast<double>(r.end() - std::upper_bound(r.begin(), r.end(), x));
  };
  const double expected = (std::pow(0.4, -s.alpha) - hi) / (lo - hi);
  EXPECT_NEAR(above(0.4) / n, expected, 0.01);
}

TEST(BoulderField, ScenarioFileReadsBackToTheSameNumbers) {
  BoulderFieldSettings s = small(5);
  s.count = 60;
  s.target = Vec2{1.25, 17.5};
  s.name = "a \"quoted\" name";
  const auto f = generate_boulder_field(s);
  ASSERT_TRUE(f);
  const Scenario& sc = f->scenario;
  const nlohmann::json j = nlohmann::json::parse(scenario_to_json_text(sc));
  EXPECT_EQ(j["name"], s.name);
  EXPECT_EQ(j["region"]["min"][0].get<double>(), sc.region.min.x);
  EXPECT_EQ(j["region"]["max"][1].get<double>(), sc.region.max.y);
  EXPECT_EQ(j["target"][0].get<double>(), 1.25);
  EXPECT_EQ(j["weights"][1].get<double>(), 1.0);
  const auto same = [](const nlohmann::json& poly, const ConvexPolygon& p) {
    if (poly.size() != p.size()) return false;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (poly[i][0].get<double>() != p.vertices()[i].x) return false;
      if (poly[i][1].get<double>() != p.vertices()[i].y) return false;
    }
    return true;
  };
  ASSERT_EQ(j["lander"].size(), sc.lander.size());
  for (std::size_t h = 0; h < sc.lander.size(); ++h)
    EXPECT_TRUE(same(j["lander"][h], sc.lander[h]));
  ASSERT_EQ(j["hazards"].size(), sc.hazards.size());
  for (std::size_t k = 0; k < sc.hazards.size(); ++k) {
    EXPECT_TRUE(same(j["hazards"][k], sc.hazards[k])) << "hazards[" << k << "]";
    // And the vertices as read are a valid convex polygon, unchanged by validation.
    std::vector<Vec2> pts;
    for (const auto& v : j["hazards"][k]) pts.push_back({v[0].get<double>(), v[1].get<double>()});
    const auto p = ConvexPolygon::from_points(pts);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->size(), pts.size());
  }
}

TEST(BoulderField, EmptyFieldIsAValidScenario) {
  BoulderFieldSettings s = small(1);
  s.count = 0;
  const auto f = generate_boulder_field(s);
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->scenario.hazards.empty());
  const nlohmann::json j = nlohmann::json::parse(scenario_to_json_text(f->scenario));
  EXPECT_TRUE(j["hazards"].is_array());
  EXPECT_TRUE(j["hazards"].empty());
}

TEST(BoulderField, RejectsSettingsOutOfRangeNamingTheSetting) {
  const auto expect_bad = [](BoulderFieldSettings s, const char* item) {
    const auto f = generate_boulder_field(s);
    ASSERT_FALSE(f);
    EXPECT_EQ(f.error().code, ErrorCode::kUsage);
    EXPECT_EQ(f.error().item, item);
  };
  BoulderFieldSettings s = small(1);
  s.region = {{1.0, 0.0}, {1.0, 5.0}};
  expect_bad(s, "region");
  s = small(1);
  s.count = -1;
  expect_bad(s, "count");
  s = small(1);
  s.alpha = 0.0;
  expect_bad(s, "alpha");
  s = small(1);
  s.r_min = -1.0;
  expect_bad(s, "r_min");
  s = small(1);
  s.r_max = 0.05;
  expect_bad(s, "r_max");
  s = small(1);
  s.min_vertices = 2;
  expect_bad(s, "min_vertices");
  s = small(1);
  s.max_vertices = 4;
  expect_bad(s, "max_vertices");
  s = small(1);
  s.decimals = 1;  // 0.07 at one decimal has no shape left
  expect_bad(s, "decimals");
}

}  // namespace
}  // namespace landsite
