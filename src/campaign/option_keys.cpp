#include "campaign/option_keys.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <functional>

namespace landsite::campaign {
namespace {

std::optional<double> to_double(std::string_view text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::optional<int> to_int(std::string_view text) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

Unexpected bad(std::string_view text, std::string_view what) {
  return make_error(ErrorCode::kUsage, "",
                    "'" + std::string(text) + "' is not " + std::string(what));
}

using Setter = std::function<std::optional<Error>(SolveSettings&, std::string_view)>;

// A number > 0 (or >= 0 when `zero_ok`) stored into the member that `field` selects.
template <class Field>
Setter positive(Field field, bool zero_ok = false) {
  return [field, zero_ok](SolveSettings& s, std::string_view text) -> std::optional<Error> {
    const auto v = to_double(text);
    if (!v || *v < 0.0 || (*v == 0.0 && !zero_ok))
      return bad(text, zero_ok ? "a number >= 0" : "a number > 0").error;
    field(s) = *v;
    return std::nullopt;
  };
}

template <class Field>
Setter whole(Field field, int lo, int hi) {
  return [field, lo, hi](SolveSettings& s, std::string_view text) -> std::optional<Error> {
    const auto v = to_int(text);
    if (!v || *v < lo || *v > hi)
      return bad(text, "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi))
          .error;
    field(s) = *v;
    return std::nullopt;
  };
}

struct Key {
  const char* name;
  Setter set;
};

const std::vector<Key>& keys() {
  static const std::vector<Key> table{
      {"time-limit", positive([](SolveSettings& s) -> double& { return s.time_limit_s; })},
      {"tolerance", positive([](SolveSettings& s) -> double& { return s.tolerance; })},
      {"margin", positive([](SolveSettings& s) -> double& { return s.margin; }, true)},
      {"footprint-radius",
       positive([](SolveSettings& s) -> double& { return s.footprint_radius; })},
      {"headings", whole([](SolveSettings& s) -> int& { return s.headings; }, 1, 1000000)},
      {"alternatives", whole([](SolveSettings& s) -> int& { return s.alternatives; }, 0, 1000)},
      {"separation", positive([](SolveSettings& s) -> double& { return s.separation; }, true)},
      {"reference-angles",
       whole([](SolveSettings& s) -> int& { return s.miqp.reference_angles; }, 1, 3600)},
      {"iteration-factor",
       positive([](SolveSettings& s) -> double& { return s.miqp.iteration_factor; })},
      {"zeta", positive([](SolveSettings& s) -> double& { return s.miqp.zeta; })},
      {"tau", positive([](SolveSettings& s) -> double& { return s.miqp.tau; })},
      {"big-m", positive([](SolveSettings& s) -> double& { return s.miqp.big_m; })},
  };
  return table;
}

}  // namespace

std::optional<Error> set_solve_option(SolveSettings& settings, std::string_view key,
                                      std::string_view text) {
  std::string known;
  for (const Key& k : keys()) {
    if (key == k.name) return k.set(settings, text);
    known += known.empty() ? "" : ", ";
    known += k.name;
  }
  return Error{ErrorCode::kUsage, "", "unknown option (known: " + known + ")"};
}

}  // namespace landsite::campaign
