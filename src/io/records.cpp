// Result records (FORMATS.md, "Result record"): one single-line JSON object per target, the
// contract's fields first and in its order, then the method's counters, then the alternatives.

#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>

#include "landsite/io.hpp"

namespace landsite {
namespace {

// Keeps keys in insertion order, so that records read in the order FORMATS.md lists them.
using Json = nlohmann::ordered_json;

// JSON has no infinity or NaN: a number that is not finite (offset without a pose, bound that
// the method does not give, clearance with no hazards) is written as null.
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// A counter is a double; whole values (nodes, iterations) are written without a fraction.
// 2^53: beyond it not every integer is a double, and a fraction could not be shown anyway.
Json counter_value(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) <= 9007199254740992.0) {
    return Json(static_cast<std::int64_t>(v));
  }
  return number(v);
}

}  // namespace

std::string result_to_json(const SolveResult& result, const Scenario& /*scenario*/) {
  try {
    Json j;
    j["target"] = Json::array({number(result.target.x), number(result.target.y)});
    j["method"] = std::string(to_string(result.method));
    j["status"] = std::string(to_string(result.status));
    if (result.pose) {
      j["pose"] = Json{{"x", number(result.pose->t.x)},
                       {"y", number(result.pose->t.y)},
                       {"theta", number(result.pose->theta)}};
    } else {
      j["pose"] = nullptr;
    }
    j["offset"] = number(result.offset);
    j["offset_pct"] = number(result.offset_pct);
    j["bound"] = number(result.bound);
    j["clearance"] = number(result.clearance);
    j["time_ms"] = number(result.time_ms);
    if (result.error_bounds) {
      // Landing errors (FORMATS.md): the ellipse [a, b, angle in degrees], the heading bound.
      const ErrorBounds& e = *result.error_bounds;
      j["dispersion"] = Json::array({number(e.dispersion.a), number(e.dispersion.b),
                                     number(e.dispersion.angle_rad * 180.0 / kPi)});
      j["heading_error"] = number(e.heading_error_rad * 180.0 / kPi);
    }
    if (std::isfinite(result.safe_probability_bound)) {
      j["safe_probability_bound"] = number(result.safe_probability_bound);
    }
    // "Methods may add fields": the counters. A counter never replaces a contract field.
    for (std::size_t i = 0; i < result.counter_count && i < result.counters.size(); ++i) {
      const Counter& c = result.counters[i];
      if (c.name == nullptr || j.contains(c.name) || std::string_view(c.name) == "alternatives") {
        continue;
      }
      j[c.name] = counter_value(c.value);
    }
    if (!result.alternatives.empty()) {
      Json list = Json::array();
      for (const Alternative& a : result.alternatives) {
        list.push_back(Json{{"x", number(a.pose.t.x)},
                            {"y", number(a.pose.t.y)},
                            {"theta", number(a.pose.theta)},
                            {"offset", number(a.offset)},
                            {"clearance", number(a.clearance)}});
      }
      j["alternatives"] = std::move(list);
    }
    // replace: a counter name that is not UTF-8 must not make dump() throw.
    return j.dump(-1, ' ', false, Json::error_handler_t::replace);
  } catch (const std::exception&) {
    // Only an allocation failure can get here; the library never throws across its API, and an
    // empty string (which allocates nothing) is no record at all rather than a wrong one.
    return {};
  }
}

}  // namespace landsite
