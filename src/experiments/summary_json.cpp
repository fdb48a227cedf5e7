#include "experiments/summary_json.hpp"

#include <cmath>

#include "experiments/folder.hpp"

namespace landsite::experiments {
namespace {

using Json = OrderedJson;

std::string method_name(Method m) { return std::string(to_string(m)); }

}  // namespace

Json stats_json(const Stats& s) {
  // nlohmann writes NaN as null: an empty sample has no mean.
  return Json{{"count", s.count}, {"mean", s.mean}, {"median", s.median},
              {"p95", s.p95},     {"min", s.min},   {"max", s.max}};
}

namespace {

// An optional setting: its value, or null for "the default".
template <class T>
Json optional_json(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}

}  // namespace

Json settings_json(const SolveSettings& s) {
  const MiqpSettings m = s.miqp_or_default();
  Json miqp{{"reference_angles", m.reference_angles},
            {"reference_angle_deg", optional_json(m.reference_angle_deg)},
            {"iteration_factor", m.iteration_factor},
            {"zeta", m.zeta},
            {"tau", m.tau},
            {"big_m", optional_json(m.big_m)},
            {"upper_bound", optional_json(m.upper_bound)},
            {"attitude_half_range_rad", optional_json(m.attitude_half_range_rad)},
            {"complete_axes", m.complete_axes},
            {"prune", m.prune},
            {"vertex_form", m.vertex_form}};
  return Json{{"headings", s.headings_or_default()},
              {"time_limit_s", s.time_limit_or_default()},
              {"tolerance", s.tolerance_or_default()},
              {"margin", s.margin},
              {"footprint_radius", optional_json(s.footprint_radius)},
              {"alternatives", s.alternatives},
              {"separation", optional_json(s.separation)},
              {"miqp", miqp}};
}

Json statistics_json(const Summary& s) {
  Json per_method = Json::object();
  for (const MethodSummary& ms : s.methods) {
    per_method[method_name(ms.method)] = Json{{"trials", ms.trials},
                                              {"with_pose", ms.with_pose},
                                              {"optimal", ms.optimal},
                                              {"infeasible", ms.infeasible},
                                              {"no_solution", ms.no_solution},
                                              {"offset_pct", stats_json(ms.offset_pct)},
                                              {"time_ms", stats_json(ms.time_ms)}};
  }
  Json paired = Json::array();
  for (const PairedSummary& ps : s.paired) {
    paired.push_back(Json{{"a", method_name(ps.a)},
                          {"b", method_name(ps.b)},
                          {"both", ps.both},
                          {"only_a", ps.only_a},
                          {"only_b", ps.only_b},
                          {"a_closer", ps.a_closer},
                          {"b_closer", ps.b_closer},
                          {"ties", ps.ties},
                          {"offset_diff_pct", stats_json(ps.offset_diff_pct)},
                          {"time_increase_pct", stats_json(ps.time_increase_pct)}});
  }
  Json gaps = Json::object();
  for (const GapSummary& gs : s.gaps) {
    gaps[method_name(gs.method)] =
        Json{{"certified", gs.certified},        {"compared", gs.compared},
             {"at_optimum", gs.at_optimum},      {"missed", gs.missed},
             {"proven_none", gs.proven_none},    {"below_bound", gs.below_bound},
             {"gap_pct", stats_json(gs.gap_pct)}};
  }
  return Json{{"tie_tolerance_pct", s.tie_tolerance_pct},
              {"per_method", per_method},
              {"paired", paired},
              {"gap_to_optimum", gaps}};
}

Json touchdowns_json(const TouchdownRun& run, const std::vector<TouchdownSummary>& summary) {
  Json per_method = Json::object();
  for (const TouchdownSummary& t : summary) {
    per_method[method_name(t.method)] = Json{{"trials", t.trials},
                                             {"touchdowns", t.given_pose.samples},
                                             {"safe", t.given_pose.safe},
                                             {"p_safe", t.given_pose.p_safe},
                                             {"ci_low", t.given_pose.ci_low},
                                             {"ci_high", t.given_pose.ci_high},
                                             {"safe_of_trials", t.safe_of_trials}};
  }
  return Json{{"sigma", {run.model.sx, run.model.sy, run.model.rho}},
              {"sigma_heading", degrees_of(run.model.sigma_heading_rad)},
              {"seed", run.seed},
              {"errors", "trial i: sample_error(model, seed, i), the sampler of landsite assess"},
              {"per_method", per_method}};
}

std::string summary_json(const Scenario& scenario, const MonteCarloConfig& config,
                         const MonteCarloRun& run) {
  const Summary& s = run.summary;
  Json methods = Json::array();
  for (Method m : config.methods) methods.push_back(method_name(m));
  const Box2& r = scenario.region;
  Json doc{
      {"generator", "landsite montecarlo"},
      {"scenario", Json{{"file", config.scenario_path},
                        {"name", scenario.name},
                        {"region", Json{{"min", {r.min.x, r.min.y}}, {"max", {r.max.x, r.max.y}}}},
                        {"d_sr", scenario.d_sr()},
                        {"hazards", scenario.hazards.size()},
                        {"lander_pieces", scenario.lander.size()},
                        {"lander_radius", scenario.lander_radius()}}},
      {"trials", config.trials},
      {"seed", config.seed},
      {"targets",
       "uniform in the region: x then y, min + u (max - min), u = (mt19937_64() >> 11) "
       "2^-53"},
      {"methods", methods},
      {"settings", settings_json(config.settings)},
      {"machine", describe_machine()},
      // Only these two fields depend on how the run was executed (threads, load).
      {"time_measurement",
       Json{{"jobs", config.jobs}, {"wall_s", run.wall_s}, {"load_average", run.load_average}}}};
  const Json statistics = statistics_json(s);  // named: items() refers into it
  for (const auto& [key, value] : statistics.items()) doc[key] = value;
  if (run.touchdowns)
    doc["touchdown_errors"] = touchdowns_json(*run.touchdowns, run.touchdown_summary);
  return doc.dump(2) + "\n";
}

}  // namespace landsite::experiments
