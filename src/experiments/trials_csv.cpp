#include "experiments/trials_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace landsite::experiments {
namespace {}  // namespace

std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

void append_result_fields(std::string& out, const SolveResult& r) {
  out += fmt::format("{},{}", to_string(r.method), to_string(r.status));
  if (r.pose) {
    out += fmt::format(",{},{},{},{},{},{}", csv_number(r.pose->t.x), csv_number(r.pose->t.y),
                       csv_number(r.pose->theta), csv_number(r.offset), csv_number(r.offset_pct),
                       csv_number(r.clearance));
  } else {
    out += ",,,,,,";
  }
  out += fmt::format(",{:.3f},{}", r.time_ms, csv_number(r.bound));
}

void append_robust_fields(std::string& out, const SolveResult& r) {
  if (r.error_bounds) {
    const Dispersion& d = r.error_bounds->dispersion;
    out += fmt::format("{},{},{},{}", csv_number(d.a), csv_number(d.b),
                       csv_number(degrees_of(d.angle_rad)),
                       csv_number(degrees_of(r.error_bounds->heading_error_rad)));
  } else {
    out += ",,,";
  }
  out += fmt::format(",{}", csv_number(r.safe_probability_bound));
}

namespace {

void append_touchdown_fields(std::string& out, const TouchdownRun& run, std::size_t trial,
                             std::size_t m, const TrialGrid& grid) {
  const Pose2& e = run.errors[trial];
  out += fmt::format(",{},{},{}", csv_number(e.t.x), csv_number(e.t.y), csv_number(e.theta));
  const Touchdown& t = run.touchdowns[trial * grid.methods.size() + m];
  if (t.has_pose) {
    out += fmt::format(",{},{}", t.safe ? 1 : 0, csv_number(t.clearance));
  } else {
    out += ",,";
  }
}

}  // namespace

std::vector<std::string> counter_names(std::span<const SolveResult> results) {
  std::vector<std::string> counters;
  for (const SolveResult& r : results) {
    for (std::size_t c = 0; c < r.counter_count; ++c) {
      if (std::find(counters.begin(), counters.end(), r.counters[c].name) == counters.end()) {
        counters.emplace_back(r.counters[c].name);
      }
    }
  }
  return counters;
}

std::string trials_csv(const TrialGrid& grid, const TouchdownRun* touchdowns) {
  const std::vector<std::string> counters = counter_names(grid.results);
  const bool robust = std::any_of(grid.results.begin(), grid.results.end(),
                                  [](const SolveResult& r) { return r.error_bounds.has_value(); });
  std::string out = fmt::format("trial,target_x,target_y,{}", kResultColumns);
  for (const std::string& c : counters) {
    out += ',';
    out += c;
  }
  if (robust) out += fmt::format(",{}", kRobustColumns);
  if (touchdowns != nullptr) out += fmt::format(",{}", kTouchdownColumns);
  out += "\n";
  for (std::size_t i = 0; i < grid.targets.size(); ++i) {
    for (std::size_t k = 0; k < grid.methods.size(); ++k) {
      const SolveResult& r = grid.at(i, k);
      out +=
          fmt::format("{},{},{},", i, csv_number(grid.targets[i].x), csv_number(grid.targets[i].y));
      append_result_fields(out, r);
      for (const std::string& c : counters) {
        const auto v = r.counter(c);
        out += ',';
        if (v) out += csv_number(*v);
      }
      if (robust) {
        out += ',';
        append_robust_fields(out, r);
      }
      if (touchdowns != nullptr) append_touchdown_fields(out, *touchdowns, i, k, grid);
      out += "\n";
    }
  }
  return out;
}

}  // namespace landsite::experiments
