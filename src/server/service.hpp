#pragma once
/// \file service.hpp
/// What `landsite serve` answers (FORMATS.md "Server API"), without sockets: a request (method,
/// path, body) in, a reply (status, content type, body) out, so that every answer can be
/// tested directly. Thread-safe: requests are served concurrently.

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::server {

/// Largest request body accepted (FORMATS.md "Server API"): 32 MiB, room for a scenario of
/// about 300,000 hazards; a larger body is answered 413 without being read.
inline constexpr std::size_t kMaxBodyBytes = std::size_t{32} << 20;

/// The API's content type. With the charset named, cpp-httplib leaves the body uncompressed:
/// it would otherwise brotli-compress every JSON answer at brotli's slowest quality, which
/// takes seconds for the scenario of a large map (and buys nothing on loopback).
inline constexpr const char* kJsonType = "application/json; charset=utf-8";

struct Reply {
  int status = 200;
  std::string content_type = kJsonType;
  std::string body;
};

struct ServiceOptions {
  /// Every solve's wall-clock limit (`landsite serve --time-limit`); a request may ask for less.
  double time_limit_s = 10.0;
};

class Service {
 public:
  /// Preconditions: validate(scenario) holds (the loader guarantees it).
  Service(Scenario scenario, ServiceOptions options);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  /// Routes a request: the API under /api/, the page's files elsewhere, 404 for the rest.
  Reply handle(std::string_view method, std::string_view path, std::string_view body);

  Reply get_scenario() const;
  Reply get_methods() const;
  Reply solve(std::string_view body);
  Reply verify(std::string_view body) const;
  /// Replaces the scenario for later requests; a request already running keeps the one it
  /// started with. A bad document leaves the previous scenario in place.
  Reply replace_scenario(std::string_view body);

 private:
  struct State;
  std::shared_ptr<const State> current() const;

  ServiceOptions options_;
  mutable std::mutex mutex_;  // guards state_ (the pointer, not what it points to)
  std::shared_ptr<const State> state_;
};

/// `{"error": message}` with the given status.
Reply error_reply(int status, std::string_view message);

}  // namespace landsite::server
