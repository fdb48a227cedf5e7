// Result records (FORMATS.md, "Result record"): one single-line JSON object per target, the
// contract's fields first and in its order, then the method's counters, then the alternatives.

#include <fmt/core.h>

#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>

#include "landsite/io.hpp"
#include "landsite/methods.hpp"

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
    // Only when it happened: the time limit stopped a search (docs/FORMATS.md).
    if (result.time_limit_reached) j["time_limit_reached"] = true;
    if (result.error_bounds) {
      // Landing errors (FORMATS.md): the ellipse [a, b, angle in degrees], the heading bound.
      const ErrorBounds& e = *result.error_bounds;
      j["dispersion"] = Json::array({number(e.dispersion.a), number(e.dispersion.b),
                                     number(degrees_of(e.dispersion.angle_rad))});
      j["heading_error"] = number(degrees_of(e.heading_error_rad));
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

std::string result_to_text(const SolveResult& r, const Scenario& s) {
  std::string text = fmt::format("target ({:g}, {:g}): {} [{}]", r.target.x, r.target.y,
                                 to_string(r.status), to_string(r.method));
  if (r.pose) {
    text += fmt::format(
        "\n  pose      x = {:.6f}, y = {:.6f}, theta = {:.6f} rad ({:.3f} deg)"
        "\n  offset    {:.6f} ({:.3f} % of D_sr = {:g})"
        "\n  clearance {:.6f}",
        r.pose->t.x, r.pose->t.y, r.pose->theta, r.pose->theta * 180.0 / kPi, r.offset,
        r.offset_pct, s.d_sr(), r.clearance);
  } else {
    text += "\n  no safe pose";
  }
  if (std::isfinite(r.bound)) text += fmt::format("\n  bound     {:.6f}", r.bound);
  if (r.error_bounds) {
    const ErrorBounds& e = *r.error_bounds;
    text += fmt::format("\n  robust    ellipse {:g} x {:g} at {:g} deg, heading +/- {:g} deg",
                        e.dispersion.a, e.dispersion.b, degrees_of(e.dispersion.angle_rad),
                        degrees_of(e.heading_error_rad));
  }
  if (std::isfinite(r.safe_probability_bound)) {
    text += fmt::format("\n  P(safe) >= {:.6f} (proven)", r.safe_probability_bound);
  }
  for (std::size_t i = 0; i < r.counter_count; ++i) {
    text += fmt::format("\n  {:<9} {:g}", r.counters[i].name, r.counters[i].value);
  }
  for (std::size_t i = 0; i < r.alternatives.size(); ++i) {
    const Alternative& a = r.alternatives[i];
    text += fmt::format("\n  alternative {}: x = {:.6f}, y = {:.6f}, theta = {:.6f}, offset {:.6f}",
                        i + 1, a.pose.t.x, a.pose.t.y, a.pose.theta, a.offset);
  }
  text += fmt::format("\n  time      {:.3f} ms", r.time_ms);
  if (r.time_limit_reached) text += " (stopped by the time limit)";
  return text;
}

}  // namespace landsite

namespace landsite {

std::string verify_to_json(const Pose2& pose, const VerifyReport& report, const Scenario& s) {
  try {
    // nlohmann::json (keys in alphabetical order): the order `landsite verify --json` has always
    // printed.
    nlohmann::json j;
    j["pose"] = {{"x", pose.t.x}, {"y", pose.t.y}, {"theta", pose.theta}};
    j["safe"] = report.safe;
    j["in_region"] = report.in_region;
    if (std::isfinite(report.clearance)) {
      j["clearance"] = report.clearance;
      // Records name the hazards and lander pieces as the user gave them; a shape decomposed
      // into convex pieces (docs/shapes.md) is one user index, and the convex piece is named
      // beside it.
      j["nearest"] = {{"lander_piece", s.lander_shape_of_piece(report.nearest_piece)},
                      {"hazard", s.hazard_of_piece(report.nearest_hazard)},
                      {"lander_convex_piece", report.nearest_piece},
                      {"hazard_convex_piece", report.nearest_hazard}};
    } else {
      j["clearance"] = nullptr;  // no hazards at all
    }
    j["overlaps"] = nlohmann::json::array();
    for (const Overlap& o : report.overlaps) {
      j["overlaps"].push_back({{"lander_piece", s.lander_shape_of_piece(o.lander_piece)},
                               {"hazard", s.hazard_of_piece(o.hazard)},
                               {"lander_convex_piece", o.lander_piece},
                               {"hazard_convex_piece", o.hazard},
                               {"depth", o.depth}});
    }
    return j.dump();
  } catch (const std::exception&) {
    return {};  // as result_to_json: only an allocation failure gets here
  }
}

}  // namespace landsite
