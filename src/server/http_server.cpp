// cpp-httplib in front of the Service. httplib accepts the connections and parses the requests;
// each connection is read by a Connection under deadlines (docs/serve.md "Limits"), on one of
// kConnections threads, and at most kWorkers requests are answered by the Service at once.

#include "server/http_server.hpp"

#include <fmt/core.h>
#include <httplib.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <semaphore>

#include "server/connection.hpp"

namespace landsite::server {

namespace {

// Requests the Service answers at once (each solve holds a Planner), and connections read at
// once: a connection whose client is slow to send waits on its thread, not on a worker, so that
// up to kConnections - kWorkers slow clients keep no one else waiting (docs/serve.md "Limits").
constexpr std::ptrdiff_t kWorkers = 16;
constexpr std::size_t kConnections = 64;

// The connection whose request is being served on this thread: the error handler asks it
// whether a body failed to arrive in time.
thread_local const Connection* tl_connection = nullptr;

std::string seconds(std::chrono::milliseconds ms) {
  return fmt::format("{:g} s", static_cast<double>(ms.count()) / 1000.0);
}

class Server : public httplib::Server {
 public:
  explicit Server(const ReadLimits& limits) : limits_(limits) {}

  // httplib listens with a backlog of 5 connections: with more clients connecting at once the
  // kernel drops their SYNs and each waits a second to try again. Linux lets a listening socket
  // be given a longer backlog by calling listen() once more.
  void lengthen_backlog() { ::listen(svr_sock_, SOMAXCONN); }

 private:
  // Replaces httplib's loop over the requests of a connection (which reads through a socket
  // stream of its own, with a timeout per read only).
  bool process_and_close_socket(socket_t sock) override {
    Connection connection(sock, limits_, std::chrono::seconds(write_timeout_sec_));
    tl_connection = &connection;
    const bool served = serve_requests(connection);
    tl_connection = nullptr;
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
    return served;
  }

  bool serve_requests(Connection& connection) {
    bool served = false;
    for (std::size_t left = keep_alive_max_count_; left > 0 && svr_sock_ != INVALID_SOCKET;
         --left) {
      if (!connection.wait_for_request(std::chrono::seconds(keep_alive_timeout_sec_))) break;
      const Connection::HeadRead read = connection.read_head();
      if (read == Connection::HeadRead::kClosed) break;
      if (read != Connection::HeadRead::kComplete) {
        connection.refuse(refusal_of(read));
        break;
      }
      const HeadCheck check = check_request_head(connection.head(), limits_.max_body_bytes);
      if (check.refusal) {
        connection.refuse(*check.refusal);
        break;
      }
      connection.start_body(check.facts);
      bool closed = false;
      served = process_request(connection, left == 1, closed, nullptr);
      if (!served || closed || connection.timed_out()) break;
    }
    return served;
  }

  HeadRefusal refusal_of(Connection::HeadRead read) const {
    if (read == Connection::HeadRead::kTimedOut) {
      return {408, "the request line and headers did not arrive within " + seconds(limits_.head)};
    }
    return {431, fmt::format("the request line and headers are longer than {} KiB",
                             limits_.max_head_bytes >> 10)};
  }

  ReadLimits limits_;
};

// Why `host:port` cannot be bound, found by binding a socket there: httplib only says that it
// failed.
std::string bind_failure(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (const int e = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found)) {
    return std::string("cannot listen there: not an address (") + ::gai_strerror(e) + ")";
  }
  int error = 0;
  const int fd = ::socket(found->ai_family, found->ai_socktype, found->ai_protocol);
  if (fd < 0) {
    error = errno;
  } else {
    const int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(fd, found->ai_addr, found->ai_addrlen) != 0) error = errno;
    ::close(fd);
  }
  ::freeaddrinfo(found);
  if (error == EADDRINUSE) {
    return fmt::format("cannot listen there: address in use (another program listens on port {})",
                       port);
  }
  if (error == EADDRNOTAVAIL) return "cannot listen there: not an address of this machine";
  return "cannot listen there" + (error ? ": " + std::string(std::strerror(error)) : "");
}

// SO_REUSEADDR only, unlike httplib's default of SO_REUSEPORT: with it a second server could
// listen on a port already taken, and the kernel would split the connections between the two.
void reuse_address_only(socket_t sock) {
  const int yes = 1;
  ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
}

}  // namespace

struct HttpServer::Impl {
  Impl(Service& s, const ReadLimits& limits) : service(s), http(limits) {}
  Service& service;
  Server http;
  std::counting_semaphore<kWorkers> workers{kWorkers};
};

namespace {

void answer(HttpServer::Impl& impl, const httplib::Request& request, httplib::Response& response) {
  impl.workers.acquire();
  Reply reply;
  try {
    reply = impl.service.handle(request.method, request.path, request.body);
  } catch (...) {
    impl.workers.release();
    throw;
  }
  impl.workers.release();
  response.status = reply.status;
  response.set_content(std::move(reply.body), reply.content_type.c_str());
}

// The JSON body of a status httplib set itself (413 for a form body over its limit, 400 for a
// request it cannot parse, or whose body did not arrive in time: then 408).
void explain_error(const httplib::Request& req, httplib::Response& res, const ReadLimits& limits) {
  if (!res.body.empty()) return;
  std::string message;
  if (tl_connection && tl_connection->timed_out()) {
    res.status = 408;
    message = fmt::format("the body did not arrive within its time ({} and 1 s per {} KiB)",
                          seconds(limits.body_base),
                          static_cast<long long>(limits.body_bytes_per_s / 1024));
  } else if (res.status == 413) {
    // httplib caps a form-encoded body (curl -d's default type) at 8 KiB whatever the limit.
    const bool form = req.get_header_value("Content-Type") == "application/x-www-form-urlencoded";
    message = form ? "a form-encoded body is limited to 8 KiB: send it as application/json"
                   : fmt::format("the body is larger than the limit of {} MiB",
                                 limits.max_body_bytes >> 20);
  } else {
    message = "the request could not be read (HTTP " + std::to_string(res.status) + ")";
  }
  const Reply reply = error_reply(res.status, message);
  res.set_content(reply.body, reply.content_type.c_str());
}

}  // namespace

HttpServer::HttpServer(Service& service, const ReadLimits& limits)
    : impl_(std::make_unique<Impl>(service, limits)) {
  httplib::Server& http = impl_->http;
  Impl& impl = *impl_;
  const auto handler = [&impl](const httplib::Request& req, httplib::Response& res) {
    answer(impl, req, res);
  };
  http.Get(".*", handler);
  http.Post(".*", handler);
  http.Put(".*", handler);
  http.Patch(".*", handler);
  http.Delete(".*", handler);
  http.set_payload_max_length(limits.max_body_bytes);
  http.set_socket_options(reuse_address_only);
  // A browser keeps its connections open, and an open connection holds a thread: a short
  // keep-alive keeps a few open pages from using them all up.
  http.set_keep_alive_timeout(2);
  http.new_task_queue = [] { return new httplib::ThreadPool(kConnections); };
  http.set_error_handler([limits](const httplib::Request& req, httplib::Response& res) {
    explain_error(req, res, limits);
  });
  http.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
        const Reply reply = error_reply(500, "internal error");
        res.status = 500;
        res.set_content(reply.body, reply.content_type.c_str());
      });
}

HttpServer::~HttpServer() = default;

Expected<int> HttpServer::bind(const std::string& host, int port) {
  const int bound = port == 0 ? impl_->http.bind_to_any_port(host)
                              : (impl_->http.bind_to_port(host, port) ? port : -1);
  if (bound <= 0) {
    return make_error(ErrorCode::kIo, host + ":" + std::to_string(port), bind_failure(host, port));
  }
  impl_->http.lengthen_backlog();
  return bound;
}

bool HttpServer::listen() { return impl_->http.listen_after_bind(); }

void HttpServer::stop() { impl_->http.stop(); }

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.starts_with("127.");
}

}  // namespace landsite::server
