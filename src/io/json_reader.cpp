// The JSON reader shared by every JSON input (json_reader.hpp).
//
// The text is parsed with nlohmann-json's SAX interface into a DOM of our own building, so that
// a parse error can name where it happened: the builder knows the path of the value being read
// (`hazards[3][1][0]`), which is how a number that overflows a double (`1e400`, which nlohmann
// reports as out_of_range.406 instead of producing infinity) is pinned to its vertex. The
// builder also rejects duplicate keys, which the plain parser would silently resolve to the
// last one.

#include "io/json_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

namespace landsite::json {
namespace {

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
      outcome_ =
          Unexpected{Error{ErrorCode::kParse, path(), "this key appears twice in the same object"}};
      return false;
    }
    frames_.back().key = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::json::exception& ex) {
    if (ex.id == 406) {
      // out_of_range.406: a number too large for a double; name the value that held it.
      outcome_ = Unexpected{
          Error{ErrorCode::kInvalid, path(),
                fmt::format("must be a finite number; '{}' overflows a double ({})",
                            printable(last_token, 40), line_and_column(text_, position))}};
    } else if (complete_) {
      outcome_ = Unexpected{
          Error{ErrorCode::kParse, line_and_column(text_, position),
                "malformed JSON: unexpected characters after the end of the JSON value"}};
    } else {
      const std::string where = path();
      outcome_ = Unexpected{Error{ErrorCode::kParse, line_and_column(text_, position),
                                  "malformed JSON: " + reason_of(ex.what()) +
                                      (where.empty() ? std::string() : " (in " + where + ")")}};
    }
    return false;
  }

  /// The first error met (a duplicate key, an overflowing number, malformed text), if any.
  [[nodiscard]] const Expected<void>& outcome() const noexcept { return outcome_; }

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
  Expected<void> outcome_;
};

}  // namespace

std::string printable(std::string_view s, std::size_t max_length) {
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

Expected<std::string> read_option_text(const Json& j, const std::string& item, bool takes_list) {
  const auto finite = [](const Json& v) {
    return v.is_number() && (!v.is_number_float() || std::isfinite(v.get<double>()));
  };
  if (j.is_boolean()) return std::string(j.get<bool>() ? "true" : "false");
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number()) {
    if (!finite(j)) return invalid(item, "not a finite number");
    return j.dump();  // integers as written, floats in their shortest round-trip form
  }
  if (takes_list && j.is_array() && !j.empty()) {
    std::string text;
    for (const Json& v : j) {
      if (!finite(v)) return invalid(item, "expected a list of finite numbers");
      if (!text.empty()) text += ',';
      text += v.dump();
    }
    return text;
  }
  return invalid(item, std::string(takes_list ? "expected a list of numbers, a string, a number "
                                                "or a boolean, got "
                                              : "expected a number, a string or a boolean, got ") +
                           j.type_name());
}

std::string member_path(std::string_view parent, std::string_view key) {
  std::string out(parent);
  if (!out.empty()) out += '.';
  out += printable(key);
  return out;
}

std::string element_path(std::string_view parent, std::size_t index) {
  return fmt::format("{}[{}]", parent, index);
}

Expected<Json> parse(std::string_view text, std::string_view expected) {
  // The library never throws across its API: anything nlohmann or the allocator throws becomes
  // an error value.
  try {
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
      return make_error(
          ErrorCode::kParse, "",
          fmt::format("{} (expected {})", text.empty() ? "is empty" : "contains only white space",
                      expected));
    }
    Json root;
    PathTrackingBuilder builder(root, text);
    const bool ok = Json::sax_parse(text, &builder, nlohmann::json::input_format_t::json,
                                    /*strict=*/true, /*ignore_comments=*/false);
    if (!builder.outcome().has_value()) return Unexpected{builder.outcome().error()};
    if (!ok) return make_error(ErrorCode::kParse, "", "malformed JSON");
    // nlohmann's lexer takes a NUL byte for the end of the input: a value parsed in full may
    // still be followed by one (and anything after it), which JSON text never contains.
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
      return make_error(ErrorCode::kParse, line_and_column(text, nul + 1),
                        "malformed JSON: unexpected NUL byte after the end of the JSON value");
    }
    return root;
  } catch (const std::exception& e) {
    return make_error(ErrorCode::kParse, "", std::string("cannot be parsed: ") + e.what());
  }
}

Expected<double> read_number(const Json& j, const std::string& item, double max_magnitude) {
  if (!j.is_number()) return invalid(item, "must be a number, " + got(j));
  // JSON has no NaN or infinity, and the parser rejects overflow; this catches the rest.
  return check_number(j.get<double>(), item, max_magnitude);
}

Expected<double> check_number(double v, const std::string& item, double max_magnitude) {
  if (!std::isfinite(v)) return invalid(item, "must be a finite number");
  if (std::abs(v) > max_magnitude) {
    return invalid(item, fmt::format("{} is too large (magnitudes above {} are not accepted)", v,
                                     max_magnitude));
  }
  return v;
}

Expected<Vec2> read_pair(const Json& j, const std::string& item, double max_magnitude) {
  if (!j.is_array()) return invalid(item, "must be [x, y], two numbers; " + got(j));
  if (j.size() != 2) {
    return invalid(item, fmt::format("must be [x, y], two numbers; got a list of {}", j.size()));
  }
  const Expected<double> x = read_number(j[0], item + "[0]", max_magnitude);
  if (!x) return Unexpected{x.error()};
  const Expected<double> y = read_number(j[1], item + "[1]", max_magnitude);
  if (!y) return Unexpected{y.error()};
  return Vec2{*x, *y};
}

Expected<std::string> read_string(const Json& j, const std::string& item) {
  if (!j.is_string()) return invalid(item, "must be a string, " + got(j));
  return j.get<std::string>();
}

void warn_unknown(const Json& object, std::initializer_list<std::string_view> known,
                  std::string_view path, std::vector<std::string>& warnings) {
  for (const auto& [key, value] : object.items()) {
    bool is_known = false;
    for (std::string_view k : known) is_known = is_known || key == k;
    if (!is_known) warnings.push_back(member_path(path, key) + ": unknown key, ignored");
  }
}

}  // namespace landsite::json
