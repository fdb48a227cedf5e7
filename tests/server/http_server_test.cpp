// The HTTP binding (server/http_server.hpp) on a free loopback port: statuses httplib sets
// itself (413), the JSON of every error, concurrent clients, and a clean stop.

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "serving.hpp"

namespace landsite::server {
namespace {

using Json = nlohmann::json;

class HttpServerTest : public testing::ServingTest {
 protected:
  void SetUp() override { start(ReadLimits{}); }
};

TEST_F(HttpServerTest, AnswersEveryStatusWithJson) {
  httplib::Client client("127.0.0.1", port);
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  auto missing = client.Get("/api/none");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_TRUE(Json::parse(missing->body).contains("error"));
  auto bad = client.Post("/api/solve", "{", "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  auto wrong = client.Get("/api/verify");
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 405);
  auto huge = client.Post("/api/scenario", std::string(kMaxBodyBytes + 1, ' '), "application/json");
  ASSERT_TRUE(huge);
  EXPECT_EQ(huge->status, 413);
  EXPECT_NE(Json::parse(huge->body).at("error").get<std::string>().find("32 MiB"),
            std::string::npos);
  auto form =
      client.Post("/api/scenario", std::string(9000, ' '), "application/x-www-form-urlencoded");
  ASSERT_TRUE(form);
  EXPECT_EQ(form->status, 413);
  EXPECT_NE(form->body.find("application/json"), std::string::npos);
}

TEST_F(HttpServerTest, SixteenClientsAreAllAnswered) {
  const std::string request = R"({"target": [4, 12.5]})";
  std::atomic<int> ok{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < 16; ++c) {
    clients.emplace_back([&] {
      httplib::Client client("127.0.0.1", port);
      for (int i = 0; i < 10; ++i) {
        auto r = client.Post("/api/solve", request, "application/json");
        if (r && r->status == 200 && Json::parse(r->body).at("status") == "optimal") ++ok;
      }
    });
  }
  for (std::thread& t : clients) t.join();
  EXPECT_EQ(ok, 160);
}

}  // namespace
}  // namespace landsite::server
