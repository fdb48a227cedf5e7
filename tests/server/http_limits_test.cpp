// The HTTP binding against clients that misbehave, over raw loopback sockets: malformed heads
// answered 400 at once (docs/serve.md "Limits"), a head or body trickled in dropped when its
// time is up, slow clients that keep no solve waiting, and a port that is already taken.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "landsite/io.hpp"
#include "serving.hpp"
#include "support/files.hpp"

namespace landsite::server {
namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr const char* kSolveBody = R"({"target": [4, 12.5]})";

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A loopback TCP connection, closed on destruction.
class RawClient {
 public:
  explicit RawClient(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawClient() { ::close(fd_); }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  [[nodiscard]] bool connected() const { return connected_; }
  // False once the server has closed its end (a send then fails).
  bool send(std::string_view bytes) {
    return ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
           static_cast<ssize_t>(bytes.size());
  }
  // Everything the server sends until it closes the connection, or until `wait` passes
  // without a byte (then closed_by_server() is false).
  std::string read_to_end(milliseconds wait = milliseconds(20000)) {
    patience(wait);
    std::string out;
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n > 0) {
        out.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      closed_by_server_ = n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK);
      return out;
    }
  }
  [[nodiscard]] bool closed_by_server() const { return closed_by_server_; }
  // True when the server has answered or closed the connection within `wait`.
  bool server_spoke_or_closed(milliseconds wait) {
    patience(wait);
    char c;
    const ssize_t n = ::recv(fd_, &c, 1, MSG_PEEK);
    return n >= 0 || (errno != EAGAIN && errno != EWOULDBLOCK);
  }

 private:
  void patience(milliseconds wait) {
    timeval t{static_cast<time_t>(wait.count() / 1000),
              static_cast<suseconds_t>(wait.count() % 1000 * 1000)};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &t, sizeof t);
  }

  int fd_;
  bool connected_ = false;
  bool closed_by_server_ = false;
};

// "HTTP/1.1 400 Bad Request\r\n...": 400.
int status_of(const std::string& answer) {
  if (answer.rfind("HTTP/1.1 ", 0) != 0 || answer.size() < 12) return -1;
  return std::stoi(answer.substr(9, 3));
}

std::string body_of(const std::string& answer) {
  const std::size_t end = answer.find("\r\n\r\n");
  return end == std::string::npos ? std::string() : answer.substr(end + 4);
}

std::string solve_request(std::string_view extra_headers, std::string_view body) {
  return "POST /api/solve HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" +
         std::string(extra_headers) + "Content-Type: application/json\r\n\r\n" + std::string(body);
}

std::string with_length(std::string_view body) {
  return solve_request("Content-Length: " + std::to_string(body.size()) + "\r\n", body);
}

// Sends `bytes` one every 100 ms until the server answers or closes (or 5 s pass): the seconds
// that took, negative when the server never spoke.
double trickle(RawClient& client, std::string_view bytes) {
  const auto start = Clock::now();
  for (std::size_t i = 0; i < bytes.size() && seconds_since(start) < 5.0; ++i) {
    if (client.server_spoke_or_closed(milliseconds(100))) return seconds_since(start);
    if (!client.send(bytes.substr(i, 1))) break;
  }
  return -seconds_since(start);
}

class HttpLimitsTest : public testing::ServingTest {
 protected:
  // One request on a fresh connection: the whole answer, and how long it took.
  std::pair<std::string, double> exchange(std::string_view request) {
    RawClient client(port);
    EXPECT_TRUE(client.connected());
    const auto start = Clock::now();
    client.send(request);
    std::string answer = client.read_to_end();
    return {answer, seconds_since(start)};
  }

  // The server still answers a good request with the record of a solve.
  void expect_a_solve_is_answered() {
    const auto [answer, took] = exchange(with_length(kSolveBody));
    EXPECT_EQ(status_of(answer), 200) << answer;
    EXPECT_EQ(Json::parse(body_of(answer)).at("status"), "optimal");
  }
};

TEST_F(HttpLimitsTest, MalformedHeadsAre400AtOnceAndTheServerStaysUp) {
  start(ReadLimits{});
  const std::string body = kSolveBody;
  const std::string length = "Content-Length: " + std::to_string(body.size()) + "\r\n";
  struct Case {
    std::string request;
    std::string message;
  };
  const std::vector<Case> cases = {
      {solve_request(length + "Content-Length: 5\r\n", body), "Content-Length a second time"},
      {solve_request(length + length, body), "Content-Length a second time"},
      {solve_request("X-Broken header line\r\n" + length, body), "has no colon"},
      {solve_request("Content-Length: -5\r\n", body), "'-5', not a length in bytes"},
      {solve_request("Content-Length: 1e3\r\n", body), "not a length in bytes"},
      {solve_request("Bad Name: x\r\n" + length, body), "does not start with a header name"},
      {solve_request(length + " folded\r\n", body), "folded continuation line"},
      {solve_request(length + "Transfer-Encoding: chunked\r\n", body), "both Content-Length"},
      {with_length(R"({"target": [4, 12.5], "target": [1, 1]})"), "target: this key appears twice"},
  };
  for (const Case& c : cases) {
    const auto [answer, took] = exchange(c.request);
    EXPECT_EQ(status_of(answer), 400) << c.request << "\n->\n" << answer;
    EXPECT_LT(took, 2.0) << c.request;
    const std::string message = Json::parse(body_of(answer)).at("error").get<std::string>();
    EXPECT_NE(message.find(c.message), std::string::npos) << message;
    expect_a_solve_is_answered();
  }
}

TEST_F(HttpLimitsTest, AnAnnouncedBodyOverTheLimitIs413AtOnce) {
  start(ReadLimits{});
  const auto [answer, took] =
      exchange(solve_request("Content-Length: " + std::to_string(kMaxBodyBytes + 1) + "\r\n", ""));
  EXPECT_EQ(status_of(answer), 413) << answer;
  EXPECT_LT(took, 2.0);
  expect_a_solve_is_answered();
}

// A request without Content-Length has no body (RFC 9112 6.3): answered at once, not read to
// the end of the connection.
TEST_F(HttpLimitsTest, ARequestWithoutALengthHasNoBody) {
  start(ReadLimits{});
  for (const char* method : {"POST", "PUT", "PATCH", "DELETE"}) {
    const auto [answer, took] = exchange(std::string(method) +
                                         " /api/scenario HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                         "Connection: close\r\n\r\n");
    EXPECT_EQ(status_of(answer), std::string(method) == "POST" ? 400 : 405) << answer;
    EXPECT_LT(took, 2.0) << method;
  }
}

// A byte every 100 ms keeps every single read short; the head's total time still runs out.
TEST_F(HttpLimitsTest, AHeadTrickledInIsDroppedWhenItsTimeIsUp) {
  ReadLimits limits;
  limits.head = milliseconds(1000);
  start(limits);
  RawClient client(port);
  ASSERT_TRUE(client.connected());
  const std::string request = solve_request("X-Padding: " + std::string(200, 'x') + "\r\n", "");
  const double took = trickle(client, request);
  EXPECT_GT(took, 0.0) << "still reading after " << -took << " s";
  EXPECT_GT(took, 0.9);
  EXPECT_LT(took, 3.0);
  const std::string answer = client.read_to_end();
  EXPECT_EQ(status_of(answer), 408) << answer;
  expect_a_solve_is_answered();
}

TEST_F(HttpLimitsTest, ABodyTrickledInIsDroppedWhenItsTimeIsUp) {
  ReadLimits limits;
  limits.body_base = milliseconds(1000);
  start(limits);
  RawClient client(port);
  ASSERT_TRUE(client.connected());
  const std::string body = R"({"target": [4, 12.5], "margin": 0.1)" + std::string(200, ' ') + "}";
  ASSERT_TRUE(client.send(with_length(body).substr(0, with_length(body).size() - body.size())));
  const double took = trickle(client, body);
  EXPECT_GT(took, 0.0) << "still reading after " << -took << " s";
  EXPECT_LT(took, 3.0);
  const std::string answer = client.read_to_end();
  EXPECT_EQ(status_of(answer), 408) << answer;
  EXPECT_NE(body_of(answer).find("did not arrive"), std::string::npos) << answer;
  expect_a_solve_is_answered();
}

// 24 clients send a header line every 500 ms, more than the 16 requests answered at once: a
// solve sent after them is answered at once, and each of them is dropped when the head's
// time (5 s) is up.
TEST_F(HttpLimitsTest, SlowClientsKeepNoSolveWaiting) {
  start(ReadLimits{});
  constexpr int kSlow = 24;
  std::vector<std::unique_ptr<RawClient>> slow;
  for (int i = 0; i < kSlow; ++i) {
    slow.push_back(std::make_unique<RawClient>(port));
    ASSERT_TRUE(slow.back()->connected());
    ASSERT_TRUE(slow.back()->send("POST /api/solve HTTP/1.1\r\n"));
  }
  const auto start_time = Clock::now();
  std::thread senders([&] {
    for (int line = 0; line < 16; ++line) {
      std::this_thread::sleep_for(milliseconds(500));
      for (auto& c : slow) {
        if (!c->server_spoke_or_closed(milliseconds(1))) c->send("X-Slow: 1\r\n");
      }
    }
  });
  std::this_thread::sleep_for(milliseconds(300));
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(10, 0);
  const auto asked = Clock::now();
  auto r = client.Post("/api/solve", kSolveBody, "application/json");
  const double answered_in = seconds_since(asked);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_LT(answered_in, 3.0);
  senders.join();  // 8 s of header lines: each slow client was dropped at about 5 s
  EXPECT_GT(seconds_since(start_time), 7.5);
  int dropped = 0;
  for (auto& c : slow) {
    const std::string answer = c->read_to_end(milliseconds(500));
    dropped += c->closed_by_server() && status_of(answer) == 408 ? 1 : 0;
  }
  EXPECT_EQ(dropped, kSlow);
}

TEST_F(HttpLimitsTest, APortInUseIsRefusedByName) {
  start(ReadLimits{});
  auto loaded = load_scenario(testing::example_path("paper_map.json"));
  ASSERT_TRUE(loaded);
  Service other_service(loaded->scenario, ServiceOptions{5.0});
  HttpServer second(other_service);
  auto bound = second.bind("127.0.0.1", port);
  ASSERT_FALSE(bound) << "a second server listens on port " << port;
  const std::string message = bound.error().message();
  EXPECT_NE(message.find("address in use"), std::string::npos) << message;
  EXPECT_NE(message.find(std::to_string(port)), std::string::npos) << message;
  expect_a_solve_is_answered();
}

}  // namespace
}  // namespace landsite::server
