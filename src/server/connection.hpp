#pragma once
/// \file connection.hpp
/// One client connection of the HTTP server as cpp-httplib's Stream, read under the deadlines
/// of ReadLimits (docs/serve.md "Limits"): a client that trickles bytes is dropped when its
/// time is up, however often it sends. The head is read here, before httplib sees it, so that
/// it can be checked whole (check_request_head).

#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "server/request_head.hpp"

namespace landsite::server {

/// A connection's socket as httplib's Stream, with its own read buffer and deadlines. Not
/// thread-safe: one worker serves one connection.
class Connection : public httplib::Stream {
 public:
  enum class HeadRead { kComplete, kClosed, kTimedOut, kTooLarge };

  Connection(int fd, const ReadLimits& limits, std::chrono::seconds write_timeout);

  /// Waits up to `idle` for the first byte of the next request (true when one is there).
  bool wait_for_request(std::chrono::milliseconds idle);
  /// Reads the next request's head under ReadLimits::head; on kComplete, head() holds it.
  HeadRead read_head();
  [[nodiscard]] std::string_view head() const;
  /// Starts the body's deadline and makes the head say what httplib should read: a request
  /// announcing no body gets `Content-Length: 0`, which httplib would otherwise read to the
  /// end of the connection.
  void start_body(const HeadFacts& facts);
  /// True when the last read failed because the request's time was up.
  [[nodiscard]] bool timed_out() const { return timed_out_; }
  /// Writes a whole answer with a JSON body and `Connection: close`, then ends the sending
  /// side and reads and drops what the client still sends for ReadLimits::linger at most: a
  /// client still sending its body reads the answer instead of a reset connection.
  void refuse(const HeadRefusal& refusal);

  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* ptr, std::size_t size) override;
  ssize_t write(const char* ptr, std::size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  int socket() const override { return fd_; }

 private:
  using Clock = std::chrono::steady_clock;
  // Reads what the socket has into the buffer, waiting until the deadline at most; false on
  // the end of the connection, an error or the deadline.
  bool fill();
  [[nodiscard]] std::size_t buffered() const { return buffer_.size() - offset_; }

  int fd_;
  ReadLimits limits_;
  std::chrono::seconds write_timeout_;
  std::vector<char> buffer_;
  std::size_t offset_ = 0;     // next byte of buffer_ to hand out
  std::size_t head_size_ = 0;  // of the request being read, once read_head found its end
  Clock::time_point deadline_;
  bool timed_out_ = false;
};

/// The status line's reason phrase of the statuses this layer answers itself.
std::string_view reason_phrase(int status);

}  // namespace landsite::server
