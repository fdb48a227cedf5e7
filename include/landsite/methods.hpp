#pragma once
/// \file methods.hpp
/// The method table: the one place that says which methods exist, what each is called, what
/// it can prove and which options it honours. Dispatch (the Planner), names and parsing, the
/// command line's help and errors, the Python enum, the experiments' method lists and the
/// pictures' colours all read it (docs/design.md "Adding a method").

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "landsite/result.hpp"

namespace landsite {

/// The options of a solve (landsite/options.hpp has their names and parsers).
enum class SolveOption : std::uint8_t {
  kHeadings,
  kTimeLimit,
  kTolerance,
  kMargin,
  kFootprintRadius,
  kAlternatives,
  kSeparation,
  kMiqp,  ///< any of the fine/coarse settings (reference angles, big-M, axes, ...)
  /// landing errors: bounds (--dispersion, --heading-error) or a model with a required
  /// probability (--sigma, --sigma-heading, --min-safe-probability); docs/certificate.md 8
  kLandingErrors,
};

/// A set of SolveOptions.
class OptionSet {
 public:
  constexpr OptionSet() = default;
  constexpr OptionSet(std::initializer_list<SolveOption> options) {
    for (SolveOption o : options) bits_ |= bit(o);
  }
  [[nodiscard]] constexpr bool contains(SolveOption o) const noexcept { return bits_ & bit(o); }
  [[nodiscard]] constexpr OptionSet operator|(OptionSet other) const noexcept {
    OptionSet r;
    r.bits_ = bits_ | other.bits_;
    return r;
  }

 private:
  static constexpr std::uint32_t bit(SolveOption o) noexcept {
    return std::uint32_t{1} << static_cast<unsigned>(o);
  }
  std::uint32_t bits_ = 0;
};

/// A set of Statuses.
class StatusSet {
 public:
  constexpr StatusSet(std::initializer_list<Status> statuses) {
    for (Status s : statuses) bits_ |= 1u << static_cast<unsigned>(s);
  }
  [[nodiscard]] constexpr bool contains(Status s) const noexcept {
    return bits_ & (1u << static_cast<unsigned>(s));
  }

 private:
  std::uint32_t bits_ = 0;
};

/// Options that the Planner applies in the same way to every method (docs/design.md "The
/// option layer"): a margin grows the hazards, alternatives are more keep-out obstacles, the
/// time limit is one deadline, landing errors make the conservative scenario every method
/// solves.
inline constexpr OptionSet kCommonOptions{SolveOption::kTimeLimit, SolveOption::kMargin,
                                          SolveOption::kAlternatives, SolveOption::kSeparation,
                                          SolveOption::kLandingErrors};

/// One row of the method table.
struct MethodInfo {
  Method id;
  std::string_view name;     ///< as on the command line and in records
  std::string_view summary;  ///< one line for help texts
  StatusSet statuses;        ///< every status it can return
  OptionSet options;         ///< every option it honours (kCommonOptions included)
  unsigned rgb;              ///< colour in figures and pictures
  int rank;                  ///< order in tables: the certified optimum first, baselines last
};

/// Every method, in the order of the Method enumerators; its size is deduced from the rows, so
/// that a missing row fails the count check below instead of leaving an empty one.
inline constexpr auto kMethods = std::to_array<MethodInfo>({
    {Method::kSweep,
     "sweep",
     "the exact nearest safe point at each of --headings evenly spaced headings",
     {Status::kFeasible, Status::kNoSolution},
     kCommonOptions | OptionSet{SolveOption::kHeadings},
     0x17becf,
     4},
    {Method::kExact,
     "exact",
     "certified branch and bound over heading intervals: the optimum over every heading",
     {Status::kOptimal, Status::kFeasible, Status::kInfeasible, Status::kNoSolution},
     kCommonOptions | OptionSet{SolveOption::kTolerance},
     0x2ca02c,
     0},
    {Method::kFine,
     "fine",
     "the paper's SAT big-M MIQP with the hazards' face normals as search directions",
     {Status::kFeasible, Status::kNoSolution},
     kCommonOptions | OptionSet{SolveOption::kMiqp},
     0x1f5fd6,
     1},
    {Method::kCoarse,
     "coarse",
     "the paper's SAT big-M MIQP with the +/- surface axes as search directions",
     {Status::kFeasible, Status::kNoSolution},
     kCommonOptions | OptionSet{SolveOption::kMiqp},
     0xff7f0e,
     2},
    {Method::kCircle,
     "circle",
     "non-conforming baseline: the exact nearest safe centre of the enclosing circle",
     {Status::kOptimal, Status::kInfeasible, Status::kNoSolution},
     kCommonOptions | OptionSet{SolveOption::kFootprintRadius},
     0x9467bd,
     3},
});
static_assert(kMethods.size() == kMethodCount, "every Method needs its row in kMethods");

namespace detail {
constexpr bool rows_follow_enum() {
  for (std::size_t i = 0; i < kMethods.size(); ++i) {
    if (static_cast<std::size_t>(kMethods[i].id) != i) return false;
  }
  return true;
}
}  // namespace detail
static_assert(detail::rows_follow_enum(), "kMethods rows must follow the Method enumerators");

/// The row of `m`.
constexpr const MethodInfo& method_info(Method m) noexcept {
  return kMethods[static_cast<std::size_t>(m)];
}
/// "sweep", "exact", "fine", "coarse", "circle".
constexpr std::string_view to_string(Method m) noexcept { return method_info(m).name; }
/// The method of that name; nullopt otherwise.
std::optional<Method> parse_method(std::string_view name) noexcept;
/// Every method's name, joined by `separator` (help texts and error messages).
std::string method_names(std::string_view separator = ", ");

}  // namespace landsite
