// The option table and its rules (landsite/options.hpp).

#include "landsite/options.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace landsite {

std::optional<double> parse_number(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
    return {};
  }
  return v;
}

std::optional<std::vector<double>> parse_numbers(std::string_view text) {
  std::vector<double> values;
  for (std::string_view rest = text;;) {
    const std::size_t comma = rest.find(',');
    const auto v = parse_number(rest.substr(0, comma));
    if (!v) return std::nullopt;
    values.push_back(*v);
    if (comma == std::string_view::npos) return values;
    rest.remove_prefix(comma + 1);
  }
}

namespace {

std::string flag_name(std::string_view name) { return "--" + std::string(name); }

Unexpected usage(std::string_view name, std::string detail) {
  return make_error(ErrorCode::kUsage, flag_name(name), std::move(detail));
}

enum class Range { kPositive, kNonNegative, kAny, kUnit };

// Parses a number within `range` or says why not.
Expected<void> read_number(std::string_view name, std::string_view text, Range range, double& out) {
  const auto v = parse_number(text);
  if (!v) return usage(name, "'" + std::string(text) + "' is not a finite number");
  switch (range) {
    case Range::kPositive:
      if (!(*v > 0.0)) return usage(name, "must be positive, not " + std::string(text));
      break;
    case Range::kNonNegative:
      if (!(*v >= 0.0)) return usage(name, "must not be negative, not " + std::string(text));
      break;
    case Range::kUnit:
      if (!(*v >= 0.0 && *v <= 1.0)) {
        return usage(name, "must lie in [0, 1], not " + std::string(text));
      }
      break;
    case Range::kAny:
      break;
  }
  out = *v;
  return {};
}

Expected<void> read_int(std::string_view name, std::string_view text, int lo, int hi, int& out) {
  const auto v = parse_number(text);
  if (!v || *v != std::floor(*v)) {
    return usage(name, "'" + std::string(text) + "' is not a whole number");
  }
  if (*v < lo || *v > hi) {
    return usage(name, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                           "], not " + std::string(text));
  }
  out = static_cast<int>(*v);
  return {};
}

Expected<void> read_flag(std::string_view name, std::string_view text, bool& out) {
  if (text == "true" || text == "1") {
    out = true;
  } else if (text == "false" || text == "0") {
    out = false;
  } else {
    return usage(name, "'" + std::string(text) + "' is not true or false");
  }
  return {};
}

// One of two words, stored as the second one's truth.
Expected<void> read_choice(std::string_view name, std::string_view text, std::string_view no,
                           std::string_view yes, bool& out) {
  if (text != no && text != yes) {
    return usage(
        name, "'" + std::string(text) + "' is not " + std::string(no) + " or " + std::string(yes));
  }
  out = text == yes;
  return {};
}

// Stores `value` once the parse succeeded. By reference: the parse that writes it is another
// argument of the same call, and argument evaluation order is unspecified.
template <class T>
Expected<void> into_optional(Expected<void> parsed, const T& value, std::optional<T>& out) {
  if (parsed) out = value;
  return parsed;
}

// Each setter parses one option; the table below names them.
Expected<void> set_headings(SolveSettings& s, std::string_view t) {
  int v = 0;
  return into_optional(read_int("headings", t, 1, 1000000, v), v, s.headings);
}
Expected<void> set_time_limit(SolveSettings& s, std::string_view t) {
  double v = 0.0;
  return into_optional(read_number("time-limit", t, Range::kPositive, v), v, s.time_limit_s);
}
Expected<void> set_tolerance(SolveSettings& s, std::string_view t) {
  double v = 0.0;
  return into_optional(read_number("tolerance", t, Range::kPositive, v), v, s.tolerance);
}
Expected<void> set_margin(SolveSettings& s, std::string_view t) {
  return read_number("margin", t, Range::kNonNegative, s.margin);
}
Expected<void> set_footprint_radius(SolveSettings& s, std::string_view t) {
  double v = 0.0;
  return into_optional(read_number("footprint-radius", t, Range::kPositive, v), v,
                       s.footprint_radius);
}
Expected<void> set_alternatives(SolveSettings& s, std::string_view t) {
  return read_int("alternatives", t, 0, 1000, s.alternatives);
}
Expected<void> set_separation(SolveSettings& s, std::string_view t) {
  double v = 0.0;
  return into_optional(read_number("separation", t, Range::kNonNegative, v), v, s.separation);
}
Expected<void> set_reference_angles(SolveSettings& s, std::string_view t) {
  return read_int("reference-angles", t, 1, 3600, s.miqp_settings().reference_angles);
}
Expected<void> set_reference_angle(SolveSettings& s, std::string_view t) {
  double v = 0.0;
  MiqpSettings& m = s.miqp_settings();
  return into_optional(read_number("reference-angle", t, Range::kAny, v), v, m.reference_angle_deg);
}
Expected<void> set_iteration_factor(SolveSettings& s, std::string_view t) {
  return read_number("iteration-factor", t, Range::kPositive, s.miqp_settings().iteration_factor);
}
Expected<void> set_zeta(SolveSettings& s, std::string_view t) {
  return read_number("zeta", t, Range::kUnit, s.miqp_settings().zeta);
}
Expected<void> set_tau(SolveSettings& s, std::string_view t) {
  return read_number("tau", t, Range::kPositive, s.miqp_settings().tau);
}
Expected<void> set_big_m(SolveSettings& s, std::string_view t) {
  double v = 0.0;
  MiqpSettings& m = s.miqp_settings();
  return into_optional(read_number("big-m", t, Range::kPositive, v), v, m.big_m);
}
Expected<void> set_axes(SolveSettings& s, std::string_view t) {
  return read_choice("axes", t, "paper", "complete", s.miqp_settings().complete_axes);
}
Expected<void> set_prune(SolveSettings& s, std::string_view t) {
  return read_flag("prune", t, s.miqp_settings().prune);
}
Expected<void> set_constraint_form(SolveSettings& s, std::string_view t) {
  return read_choice("constraint-form", t, "paper", "vertex", s.miqp_settings().vertex_form);
}

// A comma-separated list of between `lo` and `hi` finite numbers, or why not (`shape` names
// the expected form, "A,B[,ANGLE_DEG]").
Expected<void> read_list(std::string_view name, std::string_view text, std::size_t lo,
                         std::size_t hi, std::string_view shape, std::vector<double>& out) {
  auto values = parse_numbers(text);
  if (!values || values->size() < lo || values->size() > hi) {
    return usage(name, "'" + std::string(text) + "' is not " + std::string(shape));
  }
  out = std::move(*values);
  return {};
}

// The landing-error setters fill one part of the bounds or the model and check the whole
// (landsite/touchdown_errors.hpp) as it stands.
Expected<void> store_bounds(std::string_view name, const ErrorBounds& b, SolveSettings& s) {
  if (auto why = check_bounds(b)) return usage(name, *why);
  s.error_bounds = b;
  return {};
}
Expected<void> store_model(std::string_view name, const ErrorModel& m, SolveSettings& s) {
  if (auto why = check_model(m)) return usage(name, *why);
  s.error_model = m;
  return {};
}
Expected<void> set_dispersion(SolveSettings& s, std::string_view t) {
  std::vector<double> v;
  if (auto err = read_list("dispersion", t, 2, 3, "A,B or A,B,ANGLE_DEG", v); !err) return err;
  ErrorBounds b = s.error_bounds.value_or(ErrorBounds{});
  b.dispersion = {v[0], v[1], v.size() == 3 ? v[2] * kRadPerDeg : 0.0};
  return store_bounds("dispersion", b, s);
}
Expected<void> set_heading_error(SolveSettings& s, std::string_view t) {
  double deg = 0.0;
  if (auto err = read_number("heading-error", t, Range::kAny, deg); !err) return err;
  ErrorBounds b = s.error_bounds.value_or(ErrorBounds{});
  b.heading_error_rad = deg * kRadPerDeg;
  return store_bounds("heading-error", b, s);
}
Expected<void> set_sigma(SolveSettings& s, std::string_view t) {
  std::vector<double> v;
  if (auto err = read_list("sigma", t, 2, 3, "SX,SY or SX,SY,RHO", v); !err) return err;
  ErrorModel m = s.error_model.value_or(ErrorModel{});
  m.sx = v[0];
  m.sy = v[1];
  m.rho = v.size() == 3 ? v[2] : 0.0;
  return store_model("sigma", m, s);
}
Expected<void> set_sigma_heading(SolveSettings& s, std::string_view t) {
  double deg = 0.0;
  if (auto err = read_number("sigma-heading", t, Range::kAny, deg); !err) return err;
  ErrorModel m = s.error_model.value_or(ErrorModel{});
  m.sigma_heading_rad = deg * kRadPerDeg;
  return store_model("sigma-heading", m, s);
}
Expected<void> set_min_safe_probability(SolveSettings& s, std::string_view t) {
  double p = 0.0;
  if (auto err = read_number("min-safe-probability", t, Range::kAny, p); !err) return err;
  if (!(p > 0.0 && p < 1.0)) {
    return usage("min-safe-probability", "must lie in (0, 1), not " + std::string(t));
  }
  s.min_safe_probability = p;
  return {};
}

constexpr OptionInfo kOptions[] = {
    {"headings", SolveOption::kHeadings, "N", "sweep: number of evenly spaced headings (360)",
     set_headings},
    {"time-limit", SolveOption::kTimeLimit, "SECONDS",
     "wall-clock limit per target (default 60 s; the best pose found by then is returned)",
     set_time_limit},
    {"tolerance", SolveOption::kTolerance, "FRACTION",
     "exact: optimality tolerance, a fraction of D_sr (1e-6)", set_tolerance},
    {"margin", SolveOption::kMargin, "M", "grow every hazard by this distance", set_margin},
    {"footprint-radius", SolveOption::kFootprintRadius, "R",
     "circle: radius (default: the lander's enclosing radius)", set_footprint_radius},
    {"alternatives", SolveOption::kAlternatives, "K", "also report K ranked, separated backups",
     set_alternatives},
    {"separation", SolveOption::kSeparation, "S",
     "minimum distance between ranked poses (default: the lander's enclosing diameter)",
     set_separation},
    {"reference-angles", SolveOption::kMiqp, "N",
     "fine/coarse: number of reference angles theta_R/S (18)", set_reference_angles},
    {"reference-angle", SolveOption::kMiqp, "DEG",
     "fine/coarse: solve this reference angle (degrees) only", set_reference_angle},
    {"iteration-factor", SolveOption::kMiqp, "F", "fine/coarse: Lambda = factor x tree depth (20)",
     set_iteration_factor},
    {"zeta", SolveOption::kMiqp, "Z", "fine/coarse: iteration reduction factor (0.5)", set_zeta},
    {"tau", SolveOption::kMiqp, "T", "fine/coarse: feasibility tolerance (1.11e-13)", set_tau},
    {"big-m", SolveOption::kMiqp, "D", "fine/coarse: big-M D_i (default D_sr)", set_big_m},
    {"axes", SolveOption::kMiqp, "paper|complete",
     "fine/coarse: paper, or complete (adds the lander's normals)", set_axes},
    {"prune", SolveOption::kMiqp, "",
     "fine/coarse: drop hazard pairs that cannot touch the lander near the target", set_prune},
    {"constraint-form", SolveOption::kMiqp, "paper|vertex",
     "fine/coarse: one row per piece (paper) or per lander vertex", set_constraint_form},
    {"dispersion", SolveOption::kLandingErrors, "A,B[,ANGLE_DEG]",
     "robust: position error ellipse (semi-axes, axis A's angle from x in degrees)",
     set_dispersion},
    {"heading-error", SolveOption::kLandingErrors, "DEG",
     "robust: heading error bound in degrees, [0, 180)", set_heading_error},
    {"sigma", SolveOption::kLandingErrors, "SX,SY[,RHO]",
     "Gaussian position error (standard deviations, correlation)", set_sigma},
    {"sigma-heading", SolveOption::kLandingErrors, "DEG",
     "Gaussian heading error, standard deviation in degrees", set_sigma_heading},
    {"min-safe-probability", SolveOption::kLandingErrors, "P",
     "with --sigma/--sigma-heading: the closest pose proven safe with this probability",
     set_min_safe_probability},
};

std::string_view option_label(SolveOption o) {
  for (const OptionInfo& info : kOptions) {
    if (info.group != o) continue;
    if (o == SolveOption::kMiqp) return "the fine/coarse options";
    if (o == SolveOption::kLandingErrors) return "the landing-error options";
    return info.name;
  }
  return "an option";
}

}  // namespace

std::span<const OptionInfo> solve_options() noexcept { return kOptions; }

const OptionInfo* find_solve_option(std::string_view name) noexcept {
  for (const OptionInfo& info : kOptions) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

OptionSet options_set(const SolveSettings& s) noexcept {
  OptionSet set;
  const auto add = [&](bool given, SolveOption o) {
    if (given) set = set | OptionSet{o};
  };
  add(s.headings.has_value(), SolveOption::kHeadings);
  add(s.time_limit_s.has_value(), SolveOption::kTimeLimit);
  add(s.tolerance.has_value(), SolveOption::kTolerance);
  add(s.margin != 0.0, SolveOption::kMargin);
  add(s.footprint_radius.has_value(), SolveOption::kFootprintRadius);
  add(s.alternatives != 0, SolveOption::kAlternatives);
  add(s.separation.has_value(), SolveOption::kSeparation);
  add(s.miqp.has_value(), SolveOption::kMiqp);
  add(s.error_bounds.has_value() || s.error_model.has_value() || s.min_safe_probability.has_value(),
      SolveOption::kLandingErrors);
  return set;
}

namespace {

constexpr SolveOption kEveryOption[] = {SolveOption::kHeadings,        SolveOption::kTimeLimit,
                                        SolveOption::kTolerance,       SolveOption::kMargin,
                                        SolveOption::kFootprintRadius, SolveOption::kAlternatives,
                                        SolveOption::kSeparation,      SolveOption::kMiqp,
                                        SolveOption::kLandingErrors};

// Landing errors (docs/certificate.md section 8): bounds, or a model with the probability it
// must guarantee, which chooses the bounds itself. A model without a probability has nothing
// to do in a solve (the commands that sample touchdowns take it out of the settings first).
Expected<void> check_landing_errors(const SolveSettings& s) {
  if (s.min_safe_probability && !s.error_model) {
    return usage("min-safe-probability", "needs the error model --sigma and/or --sigma-heading");
  }
  if (s.min_safe_probability && s.error_bounds) {
    return usage("min-safe-probability",
                 "chooses the error bounds itself: drop --dispersion/--heading-error");
  }
  if (s.error_model && !s.min_safe_probability) {
    return usage("sigma", "--sigma/--sigma-heading in a solve need --min-safe-probability");
  }
  return {};
}

// The values that contradict each other or the physics, whatever the method.
Expected<void> check_values(const SolveSettings& s) {
  if (s.time_limit_s && !(*s.time_limit_s > 0.0)) {
    return usage("time-limit", "must be positive");
  }
  if (!(s.margin >= 0.0) || !std::isfinite(s.margin)) {
    return usage("margin", "must be a finite number, not negative");
  }
  if (s.alternatives < 0) return usage("alternatives", "must not be negative");
  if (s.separation && s.alternatives == 0) {
    return usage("separation", "has no effect without --alternatives");
  }
  return check_landing_errors(s);
}

}  // namespace

namespace {

// The first option that `s` sets and `honoured` does not contain.
std::optional<SolveOption> first_unhonoured(const SolveSettings& s, OptionSet honoured) {
  const OptionSet given = options_set(s);
  for (SolveOption o : kEveryOption) {
    if (given.contains(o) && !honoured.contains(o)) return o;
  }
  return {};
}

Unexpected not_used(SolveOption o, std::string detail) {
  return make_error(ErrorCode::kUsage, "--" + std::string(option_label(o)), std::move(detail));
}

}  // namespace

Expected<void> check_settings(const SolveSettings& s) {
  if (auto err = check_values(s); !err) return err;
  const MethodInfo& m = method_info(s.method);
  if (auto o = first_unhonoured(s, m.options)) {
    return not_used(*o, "method " + std::string(m.name) + " does not use it");
  }
  return {};
}

Expected<void> check_settings_for_any(const SolveSettings& s, std::span<const Method> methods) {
  if (auto err = check_values(s); !err) return err;
  OptionSet honoured;
  for (Method m : methods) honoured = honoured | method_info(m).options;
  if (auto o = first_unhonoured(s, honoured)) {
    return not_used(*o, "none of the methods asked for uses it");
  }
  return {};
}

SolveSettings settings_for(const SolveSettings& settings, Method method) {
  SolveSettings s = settings;
  s.method = method;
  const OptionSet honoured = method_info(method).options;
  if (!honoured.contains(SolveOption::kHeadings)) s.headings.reset();
  if (!honoured.contains(SolveOption::kTolerance)) s.tolerance.reset();
  if (!honoured.contains(SolveOption::kFootprintRadius)) s.footprint_radius.reset();
  if (!honoured.contains(SolveOption::kMiqp)) s.miqp.reset();
  return s;
}

}  // namespace landsite
