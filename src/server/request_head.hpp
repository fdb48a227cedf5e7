#pragma once
/// \file request_head.hpp
/// What the server accepts of a request before cpp-httplib reads it (docs/serve.md "Limits"):
/// the time and size a request may take to arrive, and the head (request line and header
/// lines) checked whole, refused with 400 where httplib would read it loosely (a header line
/// without a colon skipped, Content-Length twice or not a number).

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "server/service.hpp"

namespace landsite::server {

/// How long and how much one request may take to arrive (docs/serve.md "Limits").
struct ReadLimits {
  /// The request line and every header line, from the first byte of the request.
  std::chrono::milliseconds head{5000};
  /// The body: this much time plus its length at body_bytes_per_s (a chunked body, whose
  /// length is not announced, gets the time of the largest body accepted).
  std::chrono::milliseconds body_base{5000};
  double body_bytes_per_s = 1024.0 * 1024.0;
  /// After a refusal, how long what the client still sends is read and dropped.
  std::chrono::milliseconds linger{1000};
  /// Largest head accepted; a longer one is answered 431.
  std::size_t max_head_bytes = 64 * 1024;
  /// Largest body accepted; a longer announced one is answered 413 before it is read.
  std::size_t max_body_bytes = kMaxBodyBytes;
};

/// A head refused before httplib reads it: the status and the message of the answer.
struct HeadRefusal {
  int status = 400;
  std::string message;
};

/// What the head of one request announces about its body.
struct HeadFacts {
  std::optional<std::size_t> content_length;  ///< unset: none given
  bool chunked = false;
};

/// Checks a request head: `head` is everything up to and including the blank line that ends
/// it. A refusal for a header line without a colon or with a space before it, a folded line,
/// Content-Length given twice, not a decimal number or over `max_body_bytes`, or
/// Transfer-Encoding other than chunked or beside Content-Length.
struct HeadCheck {
  std::optional<HeadRefusal> refusal;
  HeadFacts facts;
};
HeadCheck check_request_head(std::string_view head, std::size_t max_body_bytes);

}  // namespace landsite::server
