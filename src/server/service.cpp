// The server's answers (FORMATS.md "Server API"). The scenario and everything built from it
// live in one immutable State behind a shared_ptr: a request copies the pointer under the mutex
// and works on that State to the end, so that POST /api/scenario swaps the whole State at once
// and no request ever sees half of one scenario and half of another.

#include "server/service.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "frontend/planner_pool.hpp"
#include "landsite/frontend.hpp"
#include "landsite/io.hpp"
#include "landsite/verify.hpp"
#include "server/request.hpp"
#include "server/web_assets.hpp"

namespace landsite::server {
namespace {

Reply json_reply(std::string body) { return Reply{200, kJsonType, std::move(body)}; }

Reply bad_request(const Error& error) { return error_reply(400, error.message()); }

}  // namespace

struct Service::State {
  explicit State(Scenario s)
      : scenario(std::move(s)), json(scenario_to_json_text(shapes_as_given(scenario))) {}

  Scenario scenario;
  // GET /api/scenario, written once: the shapes as given, which the hazard and lander indices
  // of every record name (FORMATS.md "Server API").
  std::string json;
  mutable frontend::PlannerPool planners{scenario};
};

Reply error_reply(int status, std::string_view message) {
  nlohmann::json j;
  j["error"] = std::string(message);
  return Reply{status, kJsonType, j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)};
}

Service::Service(Scenario scenario, ServiceOptions options)
    : options_(options), state_(std::make_shared<const State>(std::move(scenario))) {}

Service::~Service() = default;

std::shared_ptr<const Service::State> Service::current() const {
  std::lock_guard lock(mutex_);
  return state_;
}

Reply Service::get_scenario() const { return json_reply(current()->json); }

Reply Service::get_methods() const {
  nlohmann::json list = nlohmann::json::array();
  // The method table, in its rank order (the certified optimum first).
  std::vector<const MethodInfo*> ranked;
  for (const MethodInfo& m : kMethods) ranked.push_back(&m);
  std::sort(ranked.begin(), ranked.end(),
            [](const MethodInfo* a, const MethodInfo* b) { return a->rank < b->rank; });
  for (const MethodInfo* m : ranked) {
    nlohmann::json statuses = nlohmann::json::array();
    for (Status st : kStatuses) {
      if (m->statuses.contains(st)) statuses.push_back(std::string(to_string(st)));
    }
    list.push_back({{"name", std::string(m->name)},
                    {"summary", std::string(m->summary)},
                    {"statuses", std::move(statuses)},
                    {"colour", fmt::format("#{:06x}", m->rgb)}});
  }
  nlohmann::json j;
  j["methods"] = std::move(list);
  j["time_limit"] = options_.time_limit_s;
  return json_reply(j.dump());
}

Reply Service::solve(std::string_view body) {
  SolveSettings defaults;
  defaults.time_limit_s = options_.time_limit_s;
  auto request = parse_solve_request(body, defaults);
  if (!request) return bad_request(request.error());
  if (request->settings.time_limit_s > options_.time_limit_s) {
    return bad_request(Error{
        ErrorCode::kUsage, "time-limit",
        "more than the server's limit of " + nlohmann::json(options_.time_limit_s).dump() + " s"});
  }
  const auto state = current();
  const std::optional<Vec2> target = request->target ? request->target : state->scenario.target;
  if (!target) {
    return bad_request(Error{ErrorCode::kUsage, "target", "missing, and the scenario has none"});
  }
  std::unique_ptr<Planner> planner = state->planners.acquire();
  const SolveResult result = solve_record(*planner, *target, request->settings);
  state->planners.release(std::move(planner));
  std::string record = result_to_json(result, state->scenario);
  if (record.empty()) return error_reply(500, "out of memory writing the record");
  return json_reply(std::move(record));
}

Reply Service::verify(std::string_view body) const {
  auto pose = parse_verify_request(body);
  if (!pose) return bad_request(pose.error());
  const auto state = current();
  std::string record =
      verify_to_json(*pose, landsite::verify(state->scenario, *pose), state->scenario);
  if (record.empty()) return error_reply(500, "out of memory writing the record");
  return json_reply(std::move(record));
}

Reply Service::replace_scenario(std::string_view body) {
  auto loaded = parse_scenario(body);
  if (!loaded) return bad_request(loaded.error());
  auto next = std::make_shared<const State>(std::move(loaded->scenario));
  nlohmann::json j;
  j["name"] = next->scenario.name;
  j["hazards"] = next->scenario.hazards.size();
  j["warnings"] = loaded->warnings;
  {
    std::lock_guard lock(mutex_);
    state_ = std::move(next);
  }
  return json_reply(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

Reply Service::handle(std::string_view method, std::string_view path, std::string_view body) {
  if (body.size() > kMaxBodyBytes) {
    return error_reply(413, "the body is larger than the limit of 32 MiB");
  }
  const bool get = method == "GET";
  const bool post = method == "POST";
  const auto only = [&](bool allowed, std::string_view verb) {
    return allowed ? Reply{}
                   : error_reply(405, std::string(path) + " takes " + std::string(verb) + ", not " +
                                          std::string(method));
  };
  if (path == "/api/scenario") {
    if (get) return get_scenario();
    if (post) return replace_scenario(body);
    return error_reply(405, "/api/scenario takes GET or POST, not " + std::string(method));
  }
  if (path == "/api/methods") return get ? get_methods() : only(false, "GET");
  if (path == "/api/solve") return post ? solve(body) : only(false, "POST");
  if (path == "/api/verify") return post ? verify(body) : only(false, "POST");
  if (get && !path.starts_with("/api/")) {
    const std::string_view file = path == "/" ? std::string_view("/index.html") : path;
    for (const WebAsset& asset : web_assets()) {
      if (asset.path == file) {
        return Reply{200, std::string(asset.content_type), std::string(asset.bytes)};
      }
    }
  }
  return error_reply(404, "no such path: " + std::string(path));
}

}  // namespace landsite::server
