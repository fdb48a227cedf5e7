// Error paths that no command-line input reaches, taken through the library's own entry points:
// a GEOS hull failure in simplify_outward (the raster tracer only hands it valid polygons), the
// decomposition failing after every shear (clean_shape refuses every shape that could make it
// fail), and the Wilson interval of zero samples (the command line reports no interval
// then: error_paths_test.cpp). And the server's solve request without a target on a scenario
// that has none, through the service that `landsite serve` wraps (src/server/service.hpp).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "landsite/generate.hpp"
#include "landsite/shape.hpp"
#include "landsite/terrain.hpp"
#include "robust/probability.hpp"
#include "server/service.hpp"

namespace landsite {
namespace {

TEST(SimplifyOutward, AHullGeosCannotBuildIsAnErrorNamingTheHazards) {
  // A ring of two points is no polygon to GEOS.
  const std::vector<HazardPolygon> bad{HazardPolygon{{{0, 0}, {1, 0}}, {}}};
  const auto r = simplify_outward(bad, 0.5);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalid);
  EXPECT_EQ(r.error().item, "hazards");
  EXPECT_EQ(r.error().detail.rfind("polygon hull failed", 0), 0U) << r.error().detail;
  // A good polygon beside it does not rescue the call: nothing half done is returned.
  const std::vector<HazardPolygon> mixed{HazardPolygon{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {}},
                                         bad[0]};
  EXPECT_FALSE(simplify_outward(mixed, 0.5).has_value());
  EXPECT_TRUE(simplify_outward({mixed[0]}, 0.5).has_value());
}

TEST(ConvexPieces, AShapeNoShearCanTriangulateIsAnError) {
  // An L whose inner corner is given twice: every shear maps both copies to one point, so every
  // attempt is refused (clean_shape would have removed the repeat; the caller skipped it).
  CleanShape ell;
  ell.outer = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 1}, {1, 4}, {0, 4}};
  const auto r = convex_pieces(ell);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalid);
  EXPECT_NE(r.error().detail.find("could not be triangulated"), std::string::npos)
      << r.error().detail;
  // Without the repeat the same L is two pieces.
  ell.outer.erase(ell.outer.begin() + 4);
  const auto good = convex_pieces(ell);
  ASSERT_TRUE(good.has_value()) << good.error().detail;
  EXPECT_EQ(good->size(), 2U);
}

TEST(WilsonInterval, ZeroSamplesGiveTheWholeUnitInterval) {
  // No sample, no information: [0, 1], whatever `safe` says (it cannot exceed 0 samples).
  const Assessment a = wilson_interval(0, 0);
  EXPECT_EQ(a.samples, 0U);
  EXPECT_EQ(a.safe, 0U);
  EXPECT_EQ(a.ci_low, 0.0);
  EXPECT_EQ(a.ci_high, 1.0);
  // One sample already narrows it: a direct evaluation of the Wilson formula for 1 of 1.
  const double z = 1.959963984540054;
  const Assessment one = wilson_interval(1, 1);
  EXPECT_NEAR(one.ci_low, 1.0 / (1.0 + z * z), 1e-15);
  EXPECT_EQ(one.ci_high, 1.0);
}

TEST(ServerSolve, NoTargetOnAScenarioWithoutOneIs400NamingTheTarget) {
  Scenario s;
  s.region = {{0.0, 0.0}, {10.0, 10.0}};
  s.lander = paper_lander();
  ASSERT_FALSE(s.target.has_value());
  server::Service service(s, server::ServiceOptions{5.0});
  const server::Reply r = service.handle("POST", "/api/solve", "{}");
  EXPECT_EQ(r.status, 400) << r.body;
  const auto j = nlohmann::json::parse(r.body);
  EXPECT_EQ(j.at("error"), "target: missing, and the scenario has none");
  // With a target in the request the same scenario solves.
  const server::Reply ok = service.handle("POST", "/api/solve", R"({"target": [5, 5]})");
  EXPECT_EQ(ok.status, 200) << ok.body;
  EXPECT_EQ(nlohmann::json::parse(ok.body).at("status"), "optimal") << ok.body;
}

}  // namespace
}  // namespace landsite
