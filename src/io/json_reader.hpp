#pragma once
// A JSON reader for every JSON input of the contract (scenario files, GeoJSON, plans, requests):
// parsing into a nlohmann DOM whose errors say where they happened, and the small readers that
// turn DOM values into numbers and points with messages naming the item (`hazards[3][1][0]`).
// The schema of each format lives with that format (scenario_json.cpp for scenario files).

#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"

namespace landsite::json {

using Json = nlohmann::json;

/// Pieces of the input quoted in messages (paths, keys, tokens) and whole reasons are cut at
/// these lengths: deeply nested or huge garbage must not produce a megabyte of stderr.
inline constexpr std::size_t kMaxShown = 80;
inline constexpr std::size_t kMaxReason = 240;

/// Printable ASCII as is, every other byte as \xNN (messages quote input, which may be binary).
std::string printable(std::string_view s, std::size_t max_length = kMaxShown);

/// "got a string", "got null", ...: what was found instead of the expected type.
std::string got(const Json& j);

/// `parent.key` (just `key` at the top level) and `parent[index]`: paths of DOM values.
std::string member_path(std::string_view parent, std::string_view key);
std::string element_path(std::string_view parent, std::size_t index);

/// A kInvalid error naming `item`.
Unexpected invalid(std::string item, std::string detail);

/// Parses JSON text. Errors (never exceptions): kParse with the line and column for malformed
/// text (and the path of the value being read, when inside one), kParse naming the path for a
/// key repeated in one object (which a plain parser would silently resolve to the last one),
/// kInvalid naming the path for a number that overflows a double. `expected` completes the
/// message for empty text ("is empty (expected a JSON object)").
Expected<Json> parse(std::string_view text, std::string_view expected = "a JSON object");

/// A finite number of magnitude at most `max_magnitude`.
Expected<double> read_number(const Json& j, const std::string& item, double max_magnitude);
/// The checks of read_number on a number that is already a double (finite, magnitude).
Expected<double> check_number(double v, const std::string& item, double max_magnitude);

/// `[x, y]`: exactly two finite numbers of magnitude at most `max_magnitude`.
Expected<Vec2> read_pair(const Json& j, const std::string& item, double max_magnitude);

/// A string.
Expected<std::string> read_string(const Json& j, const std::string& item);

/// A solve option's value (a request's or a plan's field) as the text the command line would
/// take: a string as is, a boolean as true/false, a finite number in its shortest round-trip
/// form, and, for a list option (`takes_list`: dispersion, sigma), a non-empty array of finite
/// numbers as comma-separated numbers. Anything else is kInvalid naming `item`.
Expected<std::string> read_option_text(const Json& j, const std::string& item, bool takes_list);
/// Appends a warning "path.key: unknown key, ignored" for every key of `object` not in `known`;
/// `path` is the object's own path ("" at the top level).
void warn_unknown(const Json& object, std::initializer_list<std::string_view> known,
                  std::string_view path, std::vector<std::string>& warnings);

}  // namespace landsite::json
