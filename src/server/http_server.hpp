#pragma once
/// \file http_server.hpp
/// The HTTP binding of a Service (cpp-httplib): every request goes to Service::handle; bodies
/// over kMaxBodyBytes are refused with 413 before they are read, and a request must arrive
/// within the time of its ReadLimits (docs/serve.md "Limits").

#include <memory>
#include <string>

#include "landsite/expected.hpp"
#include "server/request_head.hpp"
#include "server/service.hpp"

namespace landsite::server {

class HttpServer {
 public:
  explicit HttpServer(Service& service, const ReadLimits& limits = {});
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Binds `host:port` (port 0: a free port); returns the port bound, or a kIo error saying
  /// why (a port another program listens on: "address in use").
  Expected<int> bind(const std::string& host, int port);
  /// Serves until stop(); false if the server could not run.
  bool listen();
  /// Makes listen() return; callable from any thread.
  void stop();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// True for the loopback names (127.0.0.1 and the rest of 127/8, ::1, localhost): only those
/// keep the server unreachable from other machines.
bool is_loopback(const std::string& host);

}  // namespace landsite::server
