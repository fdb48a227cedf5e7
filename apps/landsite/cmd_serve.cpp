// `landsite serve [SCENARIO] [--port P] [--host H] [--time-limit S]`: the interactive map in a
// browser and its JSON API (FORMATS.md "Server API"), until SIGINT or SIGTERM.

#include <fmt/core.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <memory>
#include <string>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "server/http_server.hpp"
#include "server/service.hpp"

namespace landsite::cli {
namespace {

struct ServeOptions {
  std::string scenario_path = bundled_example("paper_map.json");
  std::string host = "127.0.0.1";
  int port = 8080;
  double time_limit_s = 10.0;
};

std::string url(const std::string& host, int port) {
  const bool ipv6 = host.find(':') != std::string::npos;
  return fmt::format("http://{}{}{}:{}/", ipv6 ? "[" : "", host, ipv6 ? "]" : "", port);
}

int run_serve(const ServeOptions& o) {
  auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  if (!server::is_loopback(o.host)) {
    fmt::print(stderr,
               "landsite: warning: --host {}: the server can be reached from other machines, "
               "and it asks no one who they are\n",
               o.host);
  }
  server::Service service(std::move(*scenario), server::ServiceOptions{o.time_limit_s});
  server::HttpServer http(service);
  const auto port = http.bind(o.host, o.port);
  if (!port) {
    report_error("", port.error());
    return kExitBadInput;
  }
  // SIGINT and SIGTERM end the server cleanly: blocked in every thread (httplib's workers
  // inherit the mask) and taken by one thread that stops the server.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread waiter([&] {
    int signal = 0;
    sigwait(&signals, &signal);
    http.stop();
  });
  fmt::print("landsite: serving {} at {}\n", o.scenario_path, url(o.host, *port));
  std::fflush(stdout);
  const bool served = http.listen();
  if (!served) kill(getpid(), SIGTERM);  // wakes the waiter, which has nothing left to stop
  waiter.join();
  return served ? kExitOk : kExitBadInput;
}

}  // namespace

void register_serve(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* cmd = root.add_subcommand("serve", "the interactive map in a browser, and its API");
  cmd->add_option("scenario", o->scenario_path, "scenario JSON (default: the bundled example)");
  cmd->add_option("--port", o->port, "TCP port (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--host", o->host, "address to listen on (other than loopback: with a warning)")
      ->check(non_empty("an address"))
      ->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit_s, "seconds per solve, at most (every request)")
      ->check(positive_number())
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = run_serve(*o); });
}

}  // namespace landsite::cli
