// A client connection read under deadlines (connection.hpp, docs/serve.md "Limits").

#include "server/connection.hpp"

#include <fmt/core.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace landsite::server {
std::string_view reason_phrase(int status) {
  switch (status) {
    case 400:
      return "Bad Request";
    case 408:
      return "Request Timeout";
    case 413:
      return "Payload Too Large";
    case 431:
      return "Request Header Fields Too Large";
    default:
      return "Error";
  }
}

Connection::Connection(int fd, const ReadLimits& limits, std::chrono::seconds write_timeout)
    : fd_(fd), limits_(limits), write_timeout_(write_timeout) {}

bool Connection::wait_for_request(std::chrono::milliseconds idle) {
  if (buffered() > 0) return true;
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, static_cast<int>(idle.count())) > 0;
}

Connection::HeadRead Connection::read_head() {
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(offset_));
  offset_ = 0;
  head_size_ = 0;
  timed_out_ = false;
  deadline_ = Clock::now() + limits_.head;
  std::size_t searched = 0;  // the end cannot lie wholly within what was searched already
  for (;;) {
    const std::string_view text(buffer_.data(), buffer_.size());
    const std::size_t end = text.find("\r\n\r\n", searched < 3 ? 0 : searched - 3);
    if (end != std::string_view::npos) {
      head_size_ = end + 4;
      return HeadRead::kComplete;
    }
    if (buffer_.size() > limits_.max_head_bytes) return HeadRead::kTooLarge;
    searched = buffer_.size();
    if (!fill()) return timed_out_ ? HeadRead::kTimedOut : HeadRead::kClosed;
  }
}

std::string_view Connection::head() const { return {buffer_.data(), head_size_}; }

void Connection::start_body(const HeadFacts& facts) {
  if (!facts.content_length && !facts.chunked) {
    // RFC 9112 6.3: a request with neither has no body.
    constexpr std::string_view kNoBody = "Content-Length: 0\r\n";
    buffer_.insert(buffer_.begin() + static_cast<std::ptrdiff_t>(head_size_ - 2), kNoBody.begin(),
                   kNoBody.end());
    head_size_ += kNoBody.size();
  }
  const double bytes = facts.content_length ? static_cast<double>(*facts.content_length)
                                            : static_cast<double>(limits_.max_body_bytes);
  deadline_ = Clock::now() + limits_.body_base +
              std::chrono::milliseconds(
                  static_cast<long long>(std::ceil(1000.0 * bytes / limits_.body_bytes_per_s)));
}

void Connection::refuse(const HeadRefusal& refusal) {
  const Reply reply = error_reply(refusal.status, refusal.message);
  const std::string answer =
      fmt::format(
          "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\n"
          "Connection: close\r\n\r\n",
          refusal.status, reason_phrase(refusal.status), reply.content_type, reply.body.size()) +
      reply.body;
  for (std::size_t sent = 0; sent < answer.size();) {
    const ssize_t n = write(answer.data() + sent, answer.size() - sent);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fd_, SHUT_WR);
  buffer_.clear();
  offset_ = 0;
  deadline_ = Clock::now() + limits_.linger;
  while (fill()) buffer_.clear();
}

bool Connection::fill() {
  for (;;) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline_ - Clock::now());
    if (left.count() <= 0) {
      timed_out_ = true;
      return false;
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      timed_out_ = ready == 0;
      return false;
    }
    char chunk[16 * 1024];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer_.insert(buffer_.end(), chunk, chunk + n);
    return true;
  }
}

bool Connection::is_readable() const {
  if (buffered() > 0) return true;
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline_ - Clock::now());
  pollfd p{fd_, POLLIN, 0};
  return left.count() > 0 && ::poll(&p, 1, static_cast<int>(left.count())) > 0;
}

bool Connection::is_writable() const {
  pollfd p{fd_, POLLOUT, 0};
  return ::poll(&p, 1, static_cast<int>(write_timeout_.count() * 1000)) > 0;
}

ssize_t Connection::read(char* ptr, std::size_t size) {
  if (buffered() == 0) {
    buffer_.clear();
    offset_ = 0;
    head_size_ = 0;
    if (!fill()) return -1;
  }
  const std::size_t n = std::min(size, buffered());
  std::memcpy(ptr, buffer_.data() + offset_, n);
  offset_ += n;
  return static_cast<ssize_t>(n);
}

ssize_t Connection::write(const char* ptr, std::size_t size) {
  if (!is_writable()) return -1;
  for (;;) {
    const ssize_t n = ::send(fd_, ptr, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    return n;
  }
}

namespace {

// The numeric address and port of one end of a connected socket.
void address_of(int fd, bool peer, std::string& ip, int& port) {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  auto* a = reinterpret_cast<sockaddr*>(&address);
  if ((peer ? ::getpeername(fd, a, &length) : ::getsockname(fd, a, &length)) != 0) return;
  char host[NI_MAXHOST];
  char service[NI_MAXSERV];
  if (::getnameinfo(a, length, host, sizeof host, service, sizeof service,
                    NI_NUMERICHOST | NI_NUMERICSERV) == 0) {
    ip = host;
    port = std::atoi(service);
  }
}

}  // namespace

void Connection::get_remote_ip_and_port(std::string& ip, int& port) const {
  address_of(fd_, true, ip, port);
}

void Connection::get_local_ip_and_port(std::string& ip, int& port) const {
  address_of(fd_, false, ip, port);
}

}  // namespace landsite::server
