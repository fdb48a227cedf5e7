// The request head checked whole before cpp-httplib reads it (request_head.hpp).

#include "server/request_head.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>

#include "io/json_reader.hpp"

namespace landsite::server {
namespace {

constexpr std::string_view kCrLf = "\r\n";

// RFC 9110 5.6.2: the characters of a header name.
bool is_token_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) ||
         std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}

bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view trimmed(std::string_view v) {
  while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
  while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
  return v;
}

// A decimal length in bytes: digits only (no sign, no spaces inside), at most 18 of them so
// that it cannot overflow.
std::optional<std::size_t> parse_length(std::string_view v) {
  if (v.empty() || v.size() > 18) return std::nullopt;
  std::size_t n = 0;
  for (char c : v) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + static_cast<std::size_t>(c - '0');
  }
  return n;
}

// Reads one header line into `facts`, or says why it is refused. `number`: the line's number
// in the head, the request line being 1.
std::optional<HeadRefusal> read_header_line(std::string_view line, std::size_t number,
                                            std::size_t max_body_bytes, HeadFacts& facts) {
  const auto refuse = [&](std::string why) {
    return HeadRefusal{400, fmt::format("line {} of the request head {}", number, why)};
  };
  if (line.find_first_of("\r\n") != std::string_view::npos) {
    return refuse("holds a CR or LF that does not end a line");
  }
  if (line.front() == ' ' || line.front() == '\t') {
    return refuse("is a folded continuation line (RFC 9112 5.2: not accepted)");
  }
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) {
    return refuse("has no colon: '" + json::printable(line) + "'");
  }
  const std::string_view name = line.substr(0, colon);
  if (name.empty() || !std::all_of(name.begin(), name.end(), is_token_char)) {
    return refuse("does not start with a header name and a colon: '" + json::printable(line) + "'");
  }
  const std::string_view value = trimmed(line.substr(colon + 1));
  if (same_name(name, "Content-Length")) {
    if (facts.content_length) return refuse("gives Content-Length a second time");
    facts.content_length = parse_length(value);
    if (!facts.content_length) {
      return refuse("gives Content-Length '" + json::printable(value) + "', not a length in bytes");
    }
    if (*facts.content_length > max_body_bytes) {
      return HeadRefusal{
          413, fmt::format("the body is larger than the limit of {} MiB", max_body_bytes >> 20)};
    }
  } else if (same_name(name, "Transfer-Encoding")) {
    if (facts.chunked || !same_name(value, "chunked")) {
      return refuse("gives Transfer-Encoding '" + json::printable(value) +
                    "': only a single 'chunked' is accepted");
    }
    facts.chunked = true;
  }
  return std::nullopt;
}

}  // namespace

HeadCheck check_request_head(std::string_view head, std::size_t max_body_bytes) {
  HeadCheck check;
  std::size_t at = head.find(kCrLf);
  for (std::size_t number = 2; at != std::string_view::npos; ++number) {
    at += kCrLf.size();
    const std::size_t end = head.find(kCrLf, at);
    if (end == std::string_view::npos || end == at) break;  // the blank line that ends the head
    check.refusal =
        read_header_line(head.substr(at, end - at), number, max_body_bytes, check.facts);
    if (check.refusal) return check;
    at = end;
  }
  if (check.facts.chunked && check.facts.content_length) {
    check.refusal = HeadRefusal{
        400, "the request head gives both Content-Length and Transfer-Encoding (RFC 9112 6.3)"};
  }
  return check;
}

}  // namespace landsite::server
