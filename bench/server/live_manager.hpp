#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "tests/support/child_process.hpp"
#include "tests/support/http/http_client.hpp"

namespace hamr::bench::server {

// The paths of the three programs a live manager runs.
struct ManagerPrograms {
  std::string manager;
  std::string sim;
  std::string agent;
};

// One answer of the manager's API: the HTTP status and the body as JSON
// (null when the body is not JSON); status 0 when the request failed.
struct ApiAnswer {
  int status = 0;
  nlohmann::json body;
};

// A real hamr-manager for the benchmarks: started on 127.0.0.1:0 with a
// database, token and match files in a scratch directory of its own, UDP
// ports from a block found free at start, and one keep-alive HTTP client.
// A thread drains the manager's stdout into `manager.log` in the scratch
// directory so the manager never blocks on a full pipe.
// Ownership: owns the child process, the drain thread and the scratch
// directory; stop() (or the destructor) ends the manager with SIGTERM, waits
// for it (its matches' processes go with it), then removes the directory.
// Thread-safety: call() and the other members from one thread; pid(),
// port(), token() and rss_kib() from any.
class LiveManager {
 public:
  // Starts the manager and waits for its "listening on" line; why it failed
  // otherwise. `port_blocks` is the manager's --port-blocks.
  [[nodiscard]] static tl::expected<std::unique_ptr<LiveManager>, std::string> start(
      const ManagerPrograms& programs, int port_blocks = 4);

  LiveManager(const LiveManager&) = delete;
  LiveManager& operator=(const LiveManager&) = delete;
  ~LiveManager();

  // One API call over the kept connection; POST and DELETE carry the token.
  [[nodiscard]] ApiAnswer call(const std::string& method, const std::string& target,
                               const std::string& body = "");

  // GETs `target` until `done(body)` holds; the last body, or nothing when
  // `limit` passed first (a failure guard: each poll is a real request).
  [[nodiscard]] std::optional<nlohmann::json> wait_for(
      const std::string& target, const std::function<bool(const nlohmann::json&)>& done,
      std::chrono::seconds limit = std::chrono::seconds(300));

  // The manager's resident set (VmRSS of /proc/PID/status) in KiB; 0 when
  // it cannot be read.
  [[nodiscard]] long rss_kib() const;

  // The manager's peak resident set so far (VmHWM) in KiB; 0 when unknown.
  [[nodiscard]] long peak_rss_kib() const;

  // The CPU time (user + system) the manager's own threads used so far, in
  // seconds; 0 when it cannot be read. Its children are not counted.
  [[nodiscard]] double cpu_seconds() const;

  // Ends the manager with SIGTERM and waits up to 30 s; its exit status, or
  // nothing when it had to be SIGKILLed. Idempotent.
  std::optional<int> stop();

  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] unsigned short port() const { return port_; }
  [[nodiscard]] const std::string& token() const { return token_; }

 private:
  LiveManager(std::filesystem::path scratch, test_support::ChildProcess child, pid_t pid,
              unsigned short port);

  void drain();
  [[nodiscard]] long status_kib(const std::string& field) const;

  std::filesystem::path scratch_;
  test_support::ChildProcess child_;
  pid_t pid_;
  unsigned short port_;
  std::string token_;
  test_http::HttpClient http_;
  std::atomic<bool> draining_{true};
  std::thread drain_thread_;
  bool stopped_ = false;
};

}  // namespace hamr::bench::server
