#pragma once
// A fixture that serves examples/paper_map.json on a free loopback port, on a thread of its
// own, and stops the server cleanly after the test.

#include <gtest/gtest.h>

#include <memory>
#include <thread>

#include "landsite/io.hpp"
#include "server/http_server.hpp"
#include "support/files.hpp"

namespace landsite::testing {

class ServingTest : public ::testing::Test {
 protected:
  void start(const server::ReadLimits& limits) {
    auto loaded = load_scenario(example_path("paper_map.json"));
    ASSERT_TRUE(loaded);
    service = std::make_unique<server::Service>(loaded->scenario, server::ServiceOptions{5.0});
    http = std::make_unique<server::HttpServer>(*service, limits);
    auto bound = http->bind("127.0.0.1", 0);
    ASSERT_TRUE(bound) << bound.error().message();
    port = *bound;
    serving = std::thread([this] { http->listen(); });
  }

  void TearDown() override {
    if (http) http->stop();
    if (serving.joinable()) serving.join();
  }

  std::unique_ptr<server::Service> service;
  std::unique_ptr<server::HttpServer> http;
  std::thread serving;
  int port = 0;
};

}  // namespace landsite::testing
