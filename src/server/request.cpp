// Request bodies of the server (FORMATS.md "Server API"). Solve options go through the front
// end's JSON form of the option table (frontend/json_options.hpp), so that a request and the
// command line accept the same values.

#include "server/request.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "frontend/json_options.hpp"
#include "io/json_reader.hpp"
#include "landsite/options.hpp"

namespace landsite::server {
namespace {

using Json = nlohmann::json;

Unexpected usage(std::string item, std::string detail) {
  return make_error(ErrorCode::kUsage, std::move(item), std::move(detail));
}

// A key of the body as an error's item: a body may hold any bytes, of any length, and the
// message goes back in the reply (FORMATS.md "Server API").
std::string quoted_key(const std::string& key) { return json::printable(key); }

// The body as a JSON object, read by the reader of every JSON input (io/json_reader.hpp): a
// key given twice in one object is refused by name, where nlohmann alone would keep the last.
Expected<Json> parse_object(std::string_view body) {
  auto j = json::parse(body);
  if (!j) return Unexpected{j.error()};
  if (!j->is_object()) {
    return make_error(ErrorCode::kParse, "",
                      std::string("expected a JSON object, got ") + j->type_name());
  }
  return j;
}

// A number of the body: finite (JSON has no infinity, but 1e999 reads as one).
Expected<double> finite_number(const Json& j, const std::string& item) {
  if (!j.is_number()) return usage(item, std::string("expected a number, got ") + j.type_name());
  const double v = j.get<double>();
  if (!std::isfinite(v)) return usage(item, "not a finite number");
  return v;
}

// A list of exactly n finite numbers.
Expected<std::vector<double>> finite_numbers(const Json& j, const std::string& item,
                                             std::size_t n) {
  if (!j.is_array() || j.size() != n) {
    return usage(item, "expected an array of " + std::to_string(n) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < n; ++i) {
    auto v = finite_number(j[i], item + "[" + std::to_string(i) + "]");
    if (!v) return Unexpected{v.error()};
    values.push_back(*v);
  }
  return values;
}

}  // namespace

Expected<SolveRequest> parse_solve_request(std::string_view body, const SolveSettings& defaults) {
  auto j = parse_object(body);
  if (!j) return Unexpected{j.error()};
  SolveRequest request;
  request.settings = defaults;
  for (const auto& [key, value] : j->items()) {
    if (key == "target") {
      auto xy = finite_numbers(value, key, 2);
      if (!xy) return Unexpected{xy.error()};
      request.target = Vec2{(*xy)[0], (*xy)[1]};
    } else if (key == "method") {
      if (!value.is_string()) {
        return usage(key, std::string("expected a string, got ") + value.type_name());
      }
      const auto method = parse_method(value.get<std::string>());
      if (!method) {
        return usage(key, fmt::format("unknown method '{}' ({})",
                                      json::printable(value.get<std::string>()), method_names()));
      }
      request.settings.method = *method;
    } else if (auto applied =
                   frontend::apply_json_option(request.settings, key, value, quoted_key(key));
               !applied) {
      return Unexpected{applied.error()};
    }
  }
  // The option layer: an option the method does not use is refused, as on the command line.
  if (auto checked = check_settings(request.settings); !checked) return Unexpected{checked.error()};
  return request;
}

Expected<Pose2> parse_verify_request(std::string_view body) {
  auto j = parse_object(body);
  if (!j) return Unexpected{j.error()};
  std::optional<Pose2> pose;
  for (const auto& [key, value] : j->items()) {
    if (key != "pose") return usage(quoted_key(key), "unknown field");
    auto v = finite_numbers(value, key, 3);
    if (!v) return Unexpected{v.error()};
    pose = Pose2{{(*v)[0], (*v)[1]}, (*v)[2]};
  }
  if (!pose) return usage("pose", "missing");
  return *pose;
}

}  // namespace landsite::server
