// Targets files (FORMATS.md, "Targets file"): CSV, one `x,y` per line; blank lines and lines
// starting with `#` are skipped.

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <exception>
#include <string>
#include <system_error>

#include "io/json_reader.hpp"
#include "landsite/io.hpp"

namespace landsite {
namespace {

// The same bound as a scenario coordinate (scenario_json.cpp): products of up to four
// coordinates must stay far from double overflow.
constexpr double kMaxCoordinate = 1e75;
constexpr std::size_t kMaxShown = 40;

// Messages quote the input, which may be binary junk: cut at kMaxShown, bytes as \xNN.
std::string printable(std::string_view s) { return json::printable(s, kMaxShown); }

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const std::size_t last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// One coordinate: a decimal number (from_chars: no locale, exact rounding), finite, bounded.
Expected<double> parse_coordinate(std::string_view field, const std::string& item,
                                  const char* axis) {
  const std::string_view text = trim(field);
  if (text.empty()) return make_error(ErrorCode::kParse, item, fmt::format("{} is missing", axis));
  // from_chars rejects a leading '+', which people write; accept it unless a sign follows.
  std::string_view digits = text;
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    return make_error(
        ErrorCode::kParse, item,
        fmt::format("{} '{}' is out of the range of a double", axis, printable(text)));
  }
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    return make_error(ErrorCode::kParse, item,
                      fmt::format("{} '{}' is not a number", axis, printable(text)));
  }
  if (!std::isfinite(value)) {
    return make_error(ErrorCode::kParse, item,
                      fmt::format("{} '{}' is not a finite number", axis, printable(text)));
  }
  if (std::abs(value) > kMaxCoordinate) {
    return make_error(ErrorCode::kInvalid, item,
                      fmt::format("{} {} is too large (magnitudes above {} are not accepted)", axis,
                                  value, kMaxCoordinate));
  }
  return value;
}

}  // namespace

Expected<std::vector<Vec2>> parse_targets(std::string_view text) {
  try {
    std::vector<Vec2> targets;
    std::size_t line_number = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t eol = text.find('\n', pos);
      if (eol == std::string_view::npos) eol = text.size();
      const std::string_view line = trim(text.substr(pos, eol - pos));
      pos = eol + 1;
      ++line_number;
      if (line.empty() || line.front() == '#') continue;
      const std::string item = fmt::format("line {}", line_number);
      const std::size_t comma = line.find(',');
      if (comma == std::string_view::npos) {
        return make_error(ErrorCode::kParse, item,
                          fmt::format("expected x,y (two numbers), got '{}'", printable(line)));
      }
      const std::string_view second = line.substr(comma + 1);
      if (second.find(',') != std::string_view::npos) {
        return make_error(
            ErrorCode::kParse, item,
            fmt::format("expected x,y (two numbers), got more fields: '{}'", printable(line)));
      }
      const Expected<double> x = parse_coordinate(line.substr(0, comma), item, "x");
      if (!x) return Unexpected{x.error()};
      const Expected<double> y = parse_coordinate(second, item, "y");
      if (!y) return Unexpected{y.error()};
      targets.push_back(Vec2{*x, *y});
    }
    if (targets.empty()) {
      return make_error(ErrorCode::kInvalid, "",
                        text.empty() ? "is empty: no targets"
                                     : "has no targets (every line is blank or a # comment)");
    }
    return targets;
  } catch (const std::exception& e) {  // allocation failure: never throw across the API
    return make_error(ErrorCode::kParse, "", std::string("cannot be parsed: ") + e.what());
  }
}

Expected<std::vector<Vec2>> load_targets(const std::filesystem::path& path) {
  Expected<std::string> text = read_file(path);
  if (!text) return Unexpected{text.error()};
  return parse_targets(*text);
}

}  // namespace landsite
