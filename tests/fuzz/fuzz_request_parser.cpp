// libFuzzer harness: the server's request bodies (src/server/request.cpp) on arbitrary bytes,
// both as a solve request (parse_solve_request) and as a verify request (Service::verify on a
// small map). Invariants: no crash, throw or sanitizer report; a refusal names a reason in a
// bounded message, and its 400 reply is a JSON object {"error": text} (FORMATS.md "Server
// API"); an accepted solve request holds settings the option layer accepts (check_settings)
// and a finite target; an accepted verify request is answered 200 with a JSON record.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzz_check.hpp"
#include "landsite/options.hpp"
#include "server/request.hpp"
#include "server/service.hpp"

namespace landsite::fuzz {
namespace {

// Region [0, 10]^2, a square lander of side 1, two hazards: verify has something to check.
Scenario small_map() {
  Scenario s;
  s.name = "fuzz";
  s.region = {{0.0, 0.0}, {10.0, 10.0}};
  const auto square = [](Vec2 c, double h) {
    const std::vector<Vec2> corners{
        {c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
    return *ConvexPolygon::from_points(corners);
  };
  s.lander = {square({0.0, 0.0}, 0.5)};
  s.hazards = {square({3.0, 3.0}, 1.0), square({7.0, 6.0}, 1.5)};
  s.target = Vec2{5.0, 5.0};
  return s;
}

server::Service& service() {
  static server::Service instance(small_map(), server::ServiceOptions{});
  return instance;
}

// A refusal as the server sends it: short, and a JSON object whose "error" is a string.
void check_refusal(const Error& e) {
  check_error(e);
  const server::Reply reply = server::error_reply(400, e.message());
  const nlohmann::json j = nlohmann::json::parse(reply.body, nullptr, false);
  FUZZ_CHECK(!j.is_discarded() && j.is_object() && j.contains("error") && j["error"].is_string());
}

void check_solve_request(std::string_view body) {
  const SolveSettings defaults;
  const Expected<server::SolveRequest> request = server::parse_solve_request(body, defaults);
  if (!request) {
    check_refusal(request.error());
    return;
  }
  FUZZ_CHECK(check_settings(request->settings).has_value());
  if (request->target) {
    FUZZ_CHECK(std::isfinite(request->target->x) && std::isfinite(request->target->y));
  }
}

void check_verify_request(std::string_view body) {
  const server::Reply reply = service().verify(body);
  FUZZ_CHECK(reply.status == 200 || reply.status == 400);
  const nlohmann::json j = nlohmann::json::parse(reply.body, nullptr, false);
  FUZZ_CHECK(!j.is_discarded() && j.is_object());
  if (reply.status == 400) {
    FUZZ_CHECK(j.contains("error") && j["error"].is_string());
    FUZZ_CHECK(reply.body.size() <= 2000);
  }
}

}  // namespace
}  // namespace landsite::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  landsite::fuzz::check_solve_request(body);
  landsite::fuzz::check_verify_request(body);
  return 0;
}
