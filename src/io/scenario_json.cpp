// Scenario files (FORMATS.md, "Scenario file"): JSON text -> validated Scenario.
//
// The text is parsed with nlohmann-json's SAX interface into a DOM of our own building, so that
// a parse error can name where it happened: the builder knows the path of the value being read
// (`hazards[3][1][0]`), which is how a number that overflows a double (`1e400`, which nlohmann
// reports as out_of_range.406 instead of producing infinity) is pinned to its vertex. The
// builder also rejects duplicate keys, which the plain parser would silently resolve to the
// last one. After parsing, every key is checked for presence and type, every polygon goes
// through ConvexPolygon::from_points, and the whole scenario through validate().

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "landsite/io.hpp"

namespace landsite {
namespace {

using Json = nlohmann::json;

// Largest accepted magnitude of a coordinate. The contract asks only for finite numbers, but the
// kernels form products of up to four coordinates (cross products of edge vectors, squared
// lengths of squared-distance terms); below 1e75 those stay far from double overflow (1.8e308),
// so a map in any unit a user could mean (millimetres of a planet: 1e10) is far inside it.
constexpr double kMaxCoordinate = 1e75;

// Largest accepted vertex count of one polygon. Deliberate limit beyond FORMATS.md:
// ConvexPolygon::from_points checks repeated vertices and self-intersections over all pairs,
// O(n^2) (10^4 vertices take ~0.5 s on the reference machine, 10^6 would take hours), and a
// convex hazard or lander piece with more than 10^4 vertices is not a real input.
constexpr std::size_t kMaxVertices = 10000;

// Pieces of the input quoted in messages (paths, keys, tokens) and whole reasons are cut at
// these lengths: deeply nested or huge garbage must not produce a megabyte of stderr.
constexpr std::size_t kMaxShown = 80;
constexpr std::size_t kMaxReason = 240;

// Printable ASCII is shown as is, every other byte as \xNN: error messages quote pieces of the
// input, which may be binary junk.
std::string printable(std::string_view s, std::size_t max_length = kMaxShown) {
  std::string out;
  for (const char ch : s) {
    if (out.size() >= max_length) {
      out += "...";
      break;
    }
    const auto byte = static_cast<unsigned char>(ch);
    if (byte >= 0x20 && byte < 0x7f) {
      out += ch;
    } else {
      out += fmt::format("\\x{:02x}", byte);
    }
  }
  return out;
}

// "got a string", "got null", ...: what was found instead of the expected type.
std::string got(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "got null";
    case Json::value_t::object:
      return "got an object";
    case Json::value_t::array:
      return "got a list";
    case Json::value_t::string:
      return "got a string";
    case Json::value_t::boolean:
      return "got a boolean";
    case Json::value_t::binary:
      return "got binary data";
    case Json::value_t::discarded:
      return "got nothing";
    default:
      return "got a number";
  }
}

Unexpected invalid(std::string item, std::string detail) {
  return make_error(ErrorCode::kInvalid, std::move(item), std::move(detail));
}

// 1-based line and column of a byte offset, as an editor counts them.
std::string line_and_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return fmt::format("line {}, column {}", line, offset - line_start);
}

// The reason part of a nlohmann exception text, without its "[json.exception.parse_error.101]
// parse error at line 1, column 5: " prefix.
std::string reason_of(const std::string& what) {
  std::size_t start = 0;
  const std::size_t at = what.find("parse error at line ");
  if (at != std::string::npos) {
    const std::size_t colon = what.find(": ", at);
    if (colon != std::string::npos) start = colon + 2;
  } else if (!what.empty() && what.front() == '[') {
    const std::size_t close = what.find("] ");
    if (close != std::string::npos) start = close + 2;
  }
  return printable(std::string_view(what).substr(start), kMaxReason);
}

// Builds a nlohmann DOM from SAX events while tracking the path of the value being read.
// Containers are held by pointer while open; a parent never grows while a child is open, so the
// pointers stay valid (the same scheme as nlohmann's own DOM builder).
class PathTrackingBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  PathTrackingBuilder(Json& root, std::string_view text) : root_(root), text_(text) {}

  bool null() { return scalar(Json(nullptr)); }
  bool boolean(bool v) { return scalar(Json(v)); }
  bool number_integer(number_integer_t v) { return scalar(Json(v)); }
  bool number_unsigned(number_unsigned_t v) { return scalar(Json(v)); }
  bool number_float(number_float_t v, const string_t& /*text*/) { return scalar(Json(v)); }
  bool string(string_t& v) { return scalar(Json(std::move(v))); }
  bool binary(binary_t& v) { return scalar(Json(v)); }
  bool start_object(std::size_t /*size*/) { return open(Json::object(), false); }
  bool start_array(std::size_t /*size*/) { return open(Json::array(), true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    if (containers_.back()->contains(k)) {
      frames_.back().key = k;
      error_ = Error{ErrorCode::kParse, path(), "this key appears twice in the same object"};
      return false;
    }
    frames_.back().key = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::json::exception& ex) {
    if (ex.id == 406) {
      // out_of_range.406: a number too large for a double; name the value that held it.
      error_ = Error{ErrorCode::kInvalid, path(),
                     fmt::format("must be a finite number; '{}' overflows a double ({})",
                                 printable(last_token, 40), line_and_column(text_, position))};
    } else if (complete_) {
      error_ = Error{ErrorCode::kParse, line_and_column(text_, position),
                     "malformed JSON: unexpected characters after the end of the JSON value"};
    } else {
      const std::string where = path();
      error_ = Error{ErrorCode::kParse, line_and_column(text_, position),
                     "malformed JSON: " + reason_of(ex.what()) +
                         (where.empty() ? std::string() : " (in " + where + ")")};
    }
    return false;
  }

  [[nodiscard]] const std::optional<Error>& error() const noexcept { return error_; }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  // arrays: index of the next element
    std::string key;        // objects: key of the value being read, empty between values
  };

  // `hazards[3][1]`: the path of the value being read.
  [[nodiscard]] std::string path() const {
    std::string out;
    for (const Frame& f : frames_) {
      if (out.size() > kMaxShown) return out + "...";
      if (f.array) {
        out += fmt::format("[{}]", f.index);
      } else if (!f.key.empty()) {
        if (!out.empty()) out += '.';
        out += printable(f.key);
      } else {
        break;
      }
    }
    return out;
  }

  Json* put(Json v) {
    if (containers_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json* parent = containers_.back();
    if (frames_.back().array) {
      parent->push_back(std::move(v));
      return &parent->back();
    }
    Json& slot = (*parent)[frames_.back().key];
    slot = std::move(v);
    return &slot;
  }

  // One value finished: step past it in the enclosing container.
  void advance() {
    if (frames_.empty()) {
      complete_ = true;
      return;
    }
    if (frames_.back().array) {
      ++frames_.back().index;
    } else {
      frames_.back().key.clear();
    }
  }

  bool scalar(Json v) {
    put(std::move(v));
    advance();
    return true;
  }

  bool open(Json v, bool array) {
    containers_.push_back(put(std::move(v)));
    frames_.push_back(Frame{array, 0, {}});
    return true;
  }

  bool close() {
    containers_.pop_back();
    frames_.pop_back();
    advance();
    return true;
  }

  Json& root_;
  std::string_view text_;
  std::vector<Json*> containers_;
  std::vector<Frame> frames_;
  bool complete_ = false;
  std::optional<Error> error_;
};

Expected<double> read_number(const Json& j, const std::string& item) {
  if (!j.is_number()) return invalid(item, "must be a number, " + got(j));
  const double v = j.get<double>();
  // JSON has no NaN or infinity, and the parser rejects overflow; this catches the rest.
  if (!std::isfinite(v)) return invalid(item, "must be a finite number");
  if (std::abs(v) > kMaxCoordinate) {
    return invalid(item, fmt::format("{} is too large (magnitudes above {} are not accepted)", v,
                                     kMaxCoordinate));
  }
  return v;
}

// `[x, y]`: exactly two finite numbers.
Expected<Vec2> read_pair(const Json& j, const std::string& item) {
  if (!j.is_array()) return invalid(item, "must be [x, y], two numbers; " + got(j));
  if (j.size() != 2) {
    return invalid(item, fmt::format("must be [x, y], two numbers; got a list of {}", j.size()));
  }
  const Expected<double> x = read_number(j[0], item + "[0]");
  if (!x) return Unexpected{x.error()};
  const Expected<double> y = read_number(j[1], item + "[1]");
  if (!y) return Unexpected{y.error()};
  return Vec2{*x, *y};
}

Expected<ConvexPolygon> read_polygon(const Json& j, const std::string& item,
                                     const LoadOptions& options) {
  if (!j.is_array()) return invalid(item, "must be a list of [x, y] vertices, " + got(j));
  if (j.size() > kMaxVertices) {
    return invalid(item,
                   fmt::format("has {} vertices; at most {} are accepted", j.size(), kMaxVertices));
  }
  std::vector<Vec2> points;
  points.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Expected<Vec2> p = read_pair(j[i], fmt::format("{}[{}]", item, i));
    if (!p) return Unexpected{p.error()};
    points.push_back(*p);
  }
  Expected<ConvexPolygon> poly = ConvexPolygon::from_points(points);
  if (!poly) {
    std::string detail = poly.error().detail;
    if (options.decompose_nonconvex && detail.rfind("is not convex", 0) == 0) {
      detail += "; decomposition of non-convex polygons is not available in this version";
    }
    return invalid(item, std::move(detail));
  }
  return poly;
}

Expected<std::vector<ConvexPolygon>> read_polygon_list(const Json& j, const std::string& item,
                                                       const LoadOptions& options) {
  if (!j.is_array()) return invalid(item, "must be a list of polygons, " + got(j));
  std::vector<ConvexPolygon> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    Expected<ConvexPolygon> poly = read_polygon(j[i], fmt::format("{}[{}]", item, i), options);
    if (!poly) return Unexpected{poly.error()};
    out.push_back(std::move(*poly));
  }
  return out;
}

// Warns about every key of `object` not in `known`; `prefix` is the object's path.
void warn_unknown(const Json& object, std::initializer_list<std::string_view> known,
                  const std::string& prefix, std::vector<std::string>& warnings) {
  for (const auto& [key, value] : object.items()) {
    bool is_known = false;
    for (std::string_view k : known) is_known = is_known || key == k;
    if (!is_known) {
      warnings.push_back(fmt::format("{}{}: unknown key, ignored",
                                     prefix.empty() ? "" : prefix + ".", printable(key)));
    }
  }
}

Expected<LoadedScenario> from_dom(const Json& root, const LoadOptions& options) {
  if (!root.is_object()) {
    return invalid("",
                   "the top level must be a JSON object {\"region\": ..., \"lander\": ..., "
                   "\"hazards\": ...}, " +
                       got(root));
  }
  LoadedScenario out;
  Scenario& s = out.scenario;
  warn_unknown(root, {"name", "region", "lander", "hazards", "target", "weights"}, "",
               out.warnings);

  if (const auto it = root.find("name"); it != root.end()) {
    if (!it->is_string()) return invalid("name", "must be a string, " + got(*it));
    s.name = it->get<std::string>();
  }

  const auto region = root.find("region");
  if (region == root.end()) {
    return invalid("region", "missing (required: {\"min\": [x, y], \"max\": [x, y]})");
  }
  if (!region->is_object()) {
    return invalid("region",
                   "must be an object {\"min\": [x, y], \"max\": [x, y]}, " + got(*region));
  }
  warn_unknown(*region, {"min", "max"}, "region", out.warnings);
  const auto read_bound = [&region](const char* key) -> Expected<Vec2> {
    const std::string item = std::string("region.") + key;
    const auto it = region->find(key);
    if (it == region->end()) return invalid(item, "missing (required: [x, y])");
    return read_pair(*it, item);
  };
  const Expected<Vec2> region_min = read_bound("min");
  if (!region_min) return Unexpected{region_min.error()};
  const Expected<Vec2> region_max = read_bound("max");
  if (!region_max) return Unexpected{region_max.error()};
  s.region.min = *region_min;
  s.region.max = *region_max;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis == 0 ? s.region.min.x : s.region.min.y;
    const double hi = axis == 0 ? s.region.max.x : s.region.max.y;
    if (!(lo < hi)) {
      return invalid("region", fmt::format("min must be smaller than max in both axes ({}: min {} "
                                           ">= max {})",
                                           axis == 0 ? 'x' : 'y', lo, hi));
    }
  }

  const auto lander = root.find("lander");
  if (lander == root.end()) return invalid("lander", "missing (required: a list of polygons)");
  Expected<std::vector<ConvexPolygon>> pieces = read_polygon_list(*lander, "lander", options);
  if (!pieces) return Unexpected{pieces.error()};
  if (pieces->empty()) return invalid("lander", "is empty: needs at least one polygon");
  s.lander = std::move(*pieces);

  const auto hazards = root.find("hazards");
  if (hazards == root.end()) {
    return invalid("hazards", "missing (required: a list of polygons, which may be empty)");
  }
  Expected<std::vector<ConvexPolygon>> obstacles = read_polygon_list(*hazards, "hazards", options);
  if (!obstacles) return Unexpected{obstacles.error()};
  s.hazards = std::move(*obstacles);

  if (const auto it = root.find("target"); it != root.end()) {
    const Expected<Vec2> target = read_pair(*it, "target");
    if (!target) return Unexpected{target.error()};
    s.target = *target;
  }

  if (const auto it = root.find("weights"); it != root.end()) {
    const Expected<Vec2> w = read_pair(*it, "weights");
    if (!w) return Unexpected{w.error()};
    // Paper Eq. 1: Q must be positive definite on (x, y) for the offset to be a distance.
    if (!(w->x > 0.0)) return invalid("weights[0]", fmt::format("must be > 0, got {}", w->x));
    if (!(w->y > 0.0)) return invalid("weights[1]", fmt::format("must be > 0, got {}", w->y));
    s.weights = *w;
  }

  if (std::optional<Error> e = validate(s)) return Unexpected{std::move(*e)};
  return out;
}

}  // namespace

Expected<LoadedScenario> parse_scenario(std::string_view text, const LoadOptions& options) {
  // The library never throws across its API: anything nlohmann or the allocator throws becomes
  // an error value.
  try {
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
      return make_error(ErrorCode::kParse, "",
                        text.empty() ? "is empty (expected a JSON object)"
                                     : "contains only white space (expected a JSON object)");
    }
    Json root;
    PathTrackingBuilder builder(root, text);
    const bool ok = Json::sax_parse(text, &builder, nlohmann::json::input_format_t::json,
                                    /*strict=*/true, /*ignore_comments=*/false);
    if (!ok || builder.error()) {
      if (builder.error()) return Unexpected{*builder.error()};
      return make_error(ErrorCode::kParse, "", "malformed JSON");
    }
    // nlohmann's lexer takes a NUL byte for the end of the input: a value parsed in full may
    // still be followed by one (and anything after it), which JSON text never contains.
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
      return make_error(ErrorCode::kParse, line_and_column(text, nul + 1),
                        "malformed JSON: unexpected NUL byte after the end of the JSON value");
    }
    return from_dom(root, options);
  } catch (const std::exception& e) {
    return make_error(ErrorCode::kParse, "", std::string("cannot be parsed: ") + e.what());
  }
}

Expected<LoadedScenario> load_scenario(const std::filesystem::path& path,
                                       const LoadOptions& options) {
  Expected<std::string> text = read_file(path);
  if (!text) return Unexpected{text.error()};
  return parse_scenario(*text, options);
}

}  // namespace landsite
