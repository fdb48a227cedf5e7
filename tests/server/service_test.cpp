// The server's answers without sockets (server/service.hpp): every status of FORMATS.md
// "Server API", the records against the library's own, and a scenario replaced while solves
// run on other threads.

#include "server/service.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "landsite/io.hpp"
#include "landsite/verify.hpp"
#include "server/web_assets.hpp"
#include "support/maps.hpp"

namespace landsite::server {
namespace {

using Json = nlohmann::json;

using testing::load_example;

// A record without its wall time, the one field that differs between two runs.
Json without_time(const std::string& record) {
  Json j = Json::parse(record);
  j.erase("time_ms");
  return j;
}

std::string error_of(const Reply& r) { return Json::parse(r.body).at("error").get<std::string>(); }

class ServiceTest : public ::testing::Test {
 protected:
  Scenario scenario = load_example("paper_map");
  Service service{scenario, ServiceOptions{5.0}};

  Reply post(std::string_view path, std::string_view body) {
    return service.handle("POST", path, body);
  }
};

TEST_F(ServiceTest, ScenarioIsServedAsAScenarioDocument) {
  const Reply r = service.handle("GET", "/api/scenario", "");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "application/json; charset=utf-8");
  auto back = parse_scenario(r.body);
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->scenario.hazards.size(), scenario.hazards.size());
  EXPECT_EQ(back->scenario.lander.size(), scenario.lander.size());
  EXPECT_EQ(back->scenario.region.max.x, scenario.region.max.x);
}

TEST_F(ServiceTest, SolveAnswersTheCommandLinesRecord) {
  const Reply r = post("/api/solve", R"({"target": [4, 12.5], "method": "exact", "margin": 0.1,
                                        "alternatives": 2})");
  ASSERT_EQ(r.status, 200) << r.body;
  SolveSettings settings;
  settings.time_limit_s = 5.0;
  settings.margin = 0.1;
  settings.alternatives = 2;
  Planner planner(scenario);
  const std::string expected = result_to_json(planner.solve({4, 12.5}, settings), scenario);
  EXPECT_EQ(without_time(r.body), without_time(expected));
  EXPECT_EQ(Json::parse(r.body).at("alternatives").size(), 2u);
}

// Landing errors are rows of the option table: a request names them as the command line does,
// lists as JSON arrays.
TEST_F(ServiceTest, RobustSolveAnswersTheCommandLinesRecord) {
  const Reply r = post("/api/solve", R"({"target": [4, 12.5], "method": "exact",
                                        "dispersion": [0.1, 0.05, 30], "heading-error": 2})");
  ASSERT_EQ(r.status, 200) << r.body;
  SolveSettings settings;
  settings.time_limit_s = 5.0;
  settings.error_bounds = ErrorBounds{{0.1, 0.05, kPi / 6.0}, 2.0 * kPi / 180.0};
  Planner planner(scenario);
  const std::string expected = result_to_json(planner.solve({4, 12.5}, settings), scenario);
  EXPECT_EQ(without_time(r.body), without_time(expected));
  EXPECT_TRUE(Json::parse(r.body).contains("dispersion")) << r.body;
}

TEST_F(ServiceTest, SolveWithoutTargetUsesTheScenarios) {
  ASSERT_TRUE(scenario.target);
  const Reply r = post("/api/solve", "{}");
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  EXPECT_EQ(j.at("target")[0].get<double>(), scenario.target->x);
  EXPECT_EQ(j.at("method"), "exact");
}

TEST_F(ServiceTest, EveryOptionIsReadByItsCommandLineName) {
  // Every option of the option table, each with a method that honours it.
  const Reply fine = post("/api/solve", R"({"target": [4, 12.5], "method": "fine",
      "reference-angles": 4, "reference-angle": 20, "iteration-factor": 10, "zeta": 0.5,
      "tau": 1e-12, "big-m": 40, "axes": "complete", "prune": true, "constraint-form": "vertex",
      "time-limit": 2, "margin": 0.01, "alternatives": 1, "separation": 1})");
  EXPECT_EQ(fine.status, 200) << fine.body;
  const Reply exact = post("/api/solve", R"({"target": [4, 12.5], "tolerance": 1e-5})");
  EXPECT_EQ(exact.status, 200) << exact.body;
  const Reply sweep = post("/api/solve", R"({"target": [4, 12.5], "method": "sweep",
      "headings": 36})");
  EXPECT_EQ(sweep.status, 200) << sweep.body;
  const Reply circle = post("/api/solve", R"({"target": [4, 12.5], "method": "circle",
      "footprint-radius": 1.2})");
  EXPECT_EQ(circle.status, 200) << circle.body;
}

TEST_F(ServiceTest, BadSolveRequestsAre400WithAMessageNamingTheField) {
  const struct {
    const char* body;
    const char* message;
  } cases[] = {
      {"{", "malformed JSON"},
      {"[1, 2]", "expected a JSON object, got array"},
      {R"({"target": [1, 2], "colour": "red"})", "colour: unknown option"},
      {R"({"target": "4,12"})", "target: expected an array of 2 numbers"},
      {R"({"target": [4, 12, 1]})", "target: expected an array of 2 numbers"},
      {R"({"target": [4, "12"]})", "target[1]: expected a number, got string"},
      {R"({"target": [4, 1e999]})", "target[1]: must be a finite number; '1e999' overflows"},
      {R"({"target": [4, 12], "margin": -1e999})", "margin: must be a finite number"},
      // nlohmann alone keeps the last of a repeated key: the request must say which it means.
      {R"({"target": [4, 12], "margin": 0.1, "margin": 5})", "margin: this key appears twice"},
      {R"({"target": [4, 12], "time-limit": 1e300})", "time-limit: more than the server's limit"},
      {R"({"target": [4, 12], "margin": -1})", "margin: must not be negative, not -1"},
      {R"({"target": [4, 12], "margin": [1]})", "margin: expected a number, a string or"},
      {R"({"target": [4, 12], "alternatives": 2.5})", "alternatives: '2.5' is not a whole"},
      // The option layer: an option the method does not use is refused, naming both.
      {R"({"target": [4, 12], "method": "circle", "headings": 36})",
       "--headings: method circle does not use it"},
      {R"({"target": [4, 12], "method": "best"})", "method: unknown method 'best'"},
      {R"({"target": [4, 12], "method": 1})", "method: expected a string, got number"},
      {R"({"target": [4, 12], "time-limit": 60})", "time-limit: more than the server's limit"},
      {R"({"target": [4, 12], "dispersion": [0.1]})", "dispersion: '0.1' is not A,B"},
      {R"({"target": [4, 12], "dispersion": [0.1, "a"]})", "dispersion: expected a list"},
      {R"({"target": [4, 12], "sigma": [0.1, 0.1]})", "need --min-safe-probability"},
  };
  for (const auto& c : cases) {
    const Reply r = post("/api/solve", c.body);
    EXPECT_EQ(r.status, 400) << c.body;
    EXPECT_NE(error_of(r).find(c.message), std::string::npos) << c.body << " -> " << r.body;
  }
}

TEST_F(ServiceTest, ARepeatedKeyInAVerifyRequestIs400) {
  const Reply r = post("/api/verify", R"({"pose": [6.2, 8.4, 1.38], "pose": [0, 0, 0]})");
  EXPECT_EQ(r.status, 400) << r.body;
  EXPECT_NE(error_of(r).find("pose: this key appears twice"), std::string::npos) << r.body;
}

TEST_F(ServiceTest, AMessageQuotesAtMostAShortPieceOfTheBody) {
  // Found by tests/fuzz/fuzz_request_parser: an unknown key, an unknown method and a bad
  // option value were quoted whole, so a 3 kB body gave a 3 kB error (now cut, with "...").
  const std::string long_text(3000, 'k');
  for (const std::string& body :
       {R"({")" + long_text + R"(": 1})", R"({"method": ")" + long_text + R"("})",
        R"({"margin": ")" + long_text + R"("})",
        R"({"pose": [1, 2, 3], ")" + long_text + R"(": 1})",
        R"({"target": [1, 2], "margin": )" + long_text + "}"}) {
    for (const char* path : {"/api/solve", "/api/verify"}) {
      const Reply r = post(path, body);
      EXPECT_EQ(r.status, 400) << path << " " << body.substr(0, 40);
      const std::string message = error_of(r);
      EXPECT_LE(message.size(), 400u) << path << " " << message.substr(0, 200);
      EXPECT_FALSE(message.empty());
    }
  }
  // A key of control bytes is escaped, not copied.
  const Reply r = post("/api/solve", "{\"\\u0001x\": 1}");
  EXPECT_NE(error_of(r).find("\\x01x: unknown option"), std::string::npos) << r.body;
}

TEST_F(ServiceTest, DeeplyNestedBodyIsAnErrorNotACrash) {
  const std::string body = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(post("/api/solve", body).status, 400);
  EXPECT_EQ(post("/api/scenario", body).status, 400);
}

TEST_F(ServiceTest, VerifyAnswersTheCommandLinesRecord) {
  const Pose2 pose{{6.2, 8.4}, 1.38};
  const Reply r = post("/api/verify", R"({"pose": [6.2, 8.4, 1.38]})");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.body, verify_to_json(pose, verify(scenario, pose), scenario));
  for (const char* body : {R"({"pose": [1, 2]})", R"({"pose": [1, 2, 3], "x": 1})", "{}",
                           R"({"pose": [1, 2, 1e400]})", "nope"}) {
    EXPECT_EQ(post("/api/verify", body).status, 400) << body;
  }
}

TEST_F(ServiceTest, ABadScenarioIs400AndTheOldOneStays) {
  const std::string bad = R"({"region": {"min": [0, 0], "max": [10, 10]},
      "lander": [[[0, 0], [1, 0], [1, 1]]], "hazards": [[[0, 0], [2, 2], [2, 0], [0, 2]]]})";
  const std::string before = service.handle("GET", "/api/scenario", "").body;
  const Reply r = post("/api/scenario", bad);
  ASSERT_EQ(r.status, 400);
  auto expected = parse_scenario(bad);  // the message the command line prints after the file
  ASSERT_FALSE(expected);
  EXPECT_EQ(error_of(r), expected.error().message());
  EXPECT_EQ(service.handle("GET", "/api/scenario", "").body, before);
}

TEST_F(ServiceTest, AGoodScenarioReplacesTheOld) {
  const Reply r = post("/api/scenario", R"({"name": "open", "region": {"min": [0, 0],
      "max": [10, 10]}, "lander": [[[-1, -1], [1, -1], [0, 1]]], "hazards": [], "extra": 1})");
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  EXPECT_EQ(j.at("name"), "open");
  EXPECT_EQ(j.at("hazards"), 0);
  EXPECT_EQ(j.at("warnings").size(), 1u);  // the unknown key
  const Json solved = Json::parse(post("/api/solve", R"({"target": [5, 5]})").body);
  EXPECT_EQ(solved.at("pose").at("x"), 5.0);
  EXPECT_EQ(solved.at("status"), "optimal");
}

TEST_F(ServiceTest, UnknownPathsAre404WrongMethods405LargeBodies413) {
  EXPECT_EQ(service.handle("GET", "/api/nothing", "").status, 404);
  EXPECT_EQ(service.handle("GET", "/etc/passwd", "").status, 404);
  EXPECT_EQ(service.handle("GET", "/../CMakeLists.txt", "").status, 404);
  EXPECT_EQ(service.handle("POST", "/index.html", "").status, 404);
  EXPECT_EQ(service.handle("GET", "/api/solve", "").status, 405);
  EXPECT_EQ(service.handle("DELETE", "/api/scenario", "").status, 405);
  EXPECT_EQ(service.handle("POST", "/api/methods", "").status, 405);
  const std::string huge(kMaxBodyBytes + 1, ' ');
  EXPECT_EQ(post("/api/scenario", huge).status, 413);
}

TEST_F(ServiceTest, ThePageIsServedFromTheExecutable) {
  const Reply index = service.handle("GET", "/", "");
  ASSERT_EQ(index.status, 200);
  EXPECT_EQ(index.content_type, "text/html; charset=utf-8");
  EXPECT_NE(index.body.find("app.js"), std::string::npos);
  for (const WebAsset& asset : web_assets()) {
    const Reply r = service.handle("GET", asset.path, "");
    EXPECT_EQ(r.status, 200) << asset.path;
    EXPECT_EQ(r.body, asset.bytes) << asset.path;
  }
  EXPECT_EQ(service.handle("GET", "/app.js", "").content_type, "text/javascript; charset=utf-8");
}

TEST_F(ServiceTest, MethodsListsEveryMethod) {
  const Json j = Json::parse(service.handle("GET", "/api/methods", "").body);
  std::vector<std::string> names;
  for (const Json& m : j.at("methods")) names.push_back(m.at("name"));
  for (const char* name : {"exact", "sweep", "fine", "coarse", "circle"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
}

// Solves on eight threads while the scenario flips between two: every record is the record of
// one of them, never of a mixture, and none is lost.
TEST_F(ServiceTest, AReplacedScenarioIsNeverSeenHalfReplaced) {
  const std::string doc_a = service.handle("GET", "/api/scenario", "").body;
  Scenario open = scenario;
  open.hazards.resize(open.hazards.size() / 2);
  // The shapes the pieces came from go with them (a record counts shapes and pieces).
  open.hazard_shapes.resize(open.hazards.size());
  open.hazard_shape_of.resize(open.hazards.size());
  Service other(open, ServiceOptions{5.0});
  const std::string doc_b = other.handle("GET", "/api/scenario", "").body;
  const std::string request = R"({"target": [4, 12.5], "alternatives": 1})";
  const Json record_a = without_time(post("/api/solve", request).body);
  const Json record_b = without_time(other.handle("POST", "/api/solve", request).body);
  ASSERT_NE(record_a, record_b);

  std::atomic<bool> done{false};
  std::atomic<int> answered{0}, mixed{0};
  std::vector<std::thread> solvers;
  for (int t = 0; t < 8; ++t) {
    solvers.emplace_back([&] {
      for (int i = 0; i < 40; ++i) {
        const Reply r = post("/api/solve", request);
        const Json j = r.status == 200 ? without_time(r.body) : Json();
        if (j != record_a && j != record_b) ++mixed;
        ++answered;
      }
    });
  }
  std::thread replacer([&] {
    for (int i = 0; !done; ++i) {
      EXPECT_EQ(post("/api/scenario", i % 2 == 0 ? doc_b : doc_a).status, 200);
    }
  });
  for (std::thread& t : solvers) t.join();
  done = true;
  replacer.join();
  EXPECT_EQ(answered, 8 * 40);
  EXPECT_EQ(mixed, 0);
}

// A convex hazard and an L-shaped one, which the loader cuts into convex pieces
// (docs/shapes.md): three pieces in all, two shapes.
constexpr const char* kLShapedMap = R"({
  "region": {"min": [0, 0], "max": [20, 20]},
  "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
  "hazards": [
    [[2, 2], [4, 2], [3, 4]],
    [[10, 10], [14, 10], [14, 11], [11, 11], [11, 14], [10, 14]]
  ]})";

// GET /api/scenario serves the shapes as given: the indices of every record (verify's
// `hazard`) are shape indices, and the page outlines hazards[hazard].
TEST(ServiceShapesTest, TheScenarioIsServedAsGivenAndRecordsIndexIt) {
  auto loaded = parse_scenario(kLShapedMap);
  ASSERT_TRUE(loaded) << loaded.error().message();
  const std::size_t pieces = loaded->scenario.hazards.size();
  ASSERT_GT(pieces, 2U);  // the L was cut
  Service service(loaded->scenario, ServiceOptions{5.0});
  const Json served = Json::parse(service.handle("GET", "/api/scenario", "").body);
  const Json given = Json::parse(kLShapedMap);
  EXPECT_EQ(served.at("hazards"), given.at("hazards"));
  EXPECT_EQ(served.at("lander"), given.at("lander"));
  // A pose on the L's upright arm overlaps the L only: hazard 1 of the served document.
  const Json report =
      Json::parse(service.handle("POST", "/api/verify", R"({"pose": [10.5, 13, 0]})").body);
  ASSERT_FALSE(report.at("overlaps").empty()) << report;
  for (const Json& overlap : report.at("overlaps")) EXPECT_EQ(overlap.at("hazard"), 1) << report;
  // Records count both (FORMATS.md "Result record").
  const Json record =
      Json::parse(service.handle("POST", "/api/solve", R"({"target": [10.5, 13]})").body);
  EXPECT_EQ(record.at("hazard_shapes"), 2) << record;
  EXPECT_EQ(record.at("hazard_pieces"), pieces) << record;
}

}  // namespace
}  // namespace landsite::server
