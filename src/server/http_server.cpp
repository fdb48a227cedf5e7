// cpp-httplib in front of the Service. httplib's own thread pool serves the connections (one
// request per worker at a time); the Service does the rest.

#include "server/http_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

namespace landsite::server {

namespace {

constexpr std::size_t kWorkers = 16;

// httplib listens with a backlog of 5 connections: with more clients connecting at once the
// kernel drops their SYNs and each waits a second to try again. Linux lets a listening socket
// be given a longer backlog by calling listen() once more.
class Server : public httplib::Server {
 public:
  void lengthen_backlog() { ::listen(svr_sock_, SOMAXCONN); }
};

}  // namespace

struct HttpServer::Impl {
  explicit Impl(Service& s) : service(s) {}
  Service& service;
  Server http;
};

namespace {

void answer(Service& service, const httplib::Request& request, httplib::Response& response) {
  Reply reply = service.handle(request.method, request.path, request.body);
  response.status = reply.status;
  response.set_content(std::move(reply.body), reply.content_type.c_str());
}

}  // namespace

HttpServer::HttpServer(Service& service) : impl_(std::make_unique<Impl>(service)) {
  httplib::Server& http = impl_->http;
  Service& s = impl_->service;
  const auto handler = [&s](const httplib::Request& req, httplib::Response& res) {
    answer(s, req, res);
  };
  http.Get(".*", handler);
  http.Post(".*", handler);
  http.Put(".*", handler);
  http.Patch(".*", handler);
  http.Delete(".*", handler);
  http.set_payload_max_length(kMaxBodyBytes);
  // A browser keeps its connections open, and an open connection holds a worker: a short
  // keep-alive and twice httplib's default of 8 workers keep a few open pages from using them
  // all up.
  http.set_keep_alive_timeout(2);
  http.new_task_queue = [] { return new httplib::ThreadPool(kWorkers); };
  // Statuses httplib sets itself (413 for a body over the limit, 400 for a request it cannot
  // parse) get a JSON body like every other error.
  http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    // httplib caps a form-encoded body (curl -d's default type) at 8 KiB whatever the limit.
    const bool form = req.get_header_value("Content-Type") == "application/x-www-form-urlencoded";
    const std::string message =
        res.status != 413
            ? "the request could not be read (HTTP " + std::to_string(res.status) + ")"
        : form ? "a form-encoded body is limited to 8 KiB: send it as application/json"
               : "the body is larger than the limit of 32 MiB";
    const Reply reply = error_reply(res.status, message);
    res.set_content(reply.body, reply.content_type.c_str());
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
    return make_error(ErrorCode::kIo, host + ":" + std::to_string(port),
                      "cannot listen there (in use, or not an address of this machine)");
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
