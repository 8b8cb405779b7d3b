// The manager's memory under many stream clients on a live match: a real
// hamr-manager plays one 11-v-11 synchronous match of hamr-agent robots on
// the embedded hamr-sim while WebSocket clients watch it on
// GET /api/v1/stream?match=ID, and the manager's resident set (VmRSS of
// /proc/PID/status) is sampled every second from just before the match is
// created until it is over.
//
//   cmake --build build-bench --target server_live_stream_bench
//   build-bench/bench/server/server_live_stream_bench
//
// LiveStream/clients:C/half_time:H — C clients connected while the match
// starts: half read everything until the final status, a quarter read one
// message every kSlowReadPause, a quarter never read (4 KiB receive buffer).
// The match plays two halves of H seconds (10 cycles each) as fast as the
// robots think. Counters: rss_idle_mib (the manager before the match),
// rss_first/min/max/last_mib over the samples (first: clients connected,
// match created; last: after the final status), rss_hwm_mib (the kernel's
// peak, VmHWM), samples, cycles (the match's last cycle), frames_full_min
// and frames_full_max (frames one reading client got; at most one per
// cycle), frames_slow_total, frames_total and messages_total (everything
// every client received), match_s (wall time of the match), manager_cpu_s
// and clients_cpu_s (CPU time the manager's threads and this process's
// clients used meanwhile). The samples go to stdout as one line. Memory is flat
// when rss_last stays near rss_first although the clients that never read
// stopped taking messages at the start.

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "bench/server/live_manager.hpp"
#include "tests/support/http/websocket_client.hpp"

namespace {

using hamr::bench::server::LiveManager;
using hamr::bench::server::ManagerPrograms;
using hamr::test_http::WebSocketClient;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int kPlayers = 11;
constexpr int kTinyReceiveBuffer = 4096;
constexpr auto kSlowReadPause = 20ms;
constexpr auto kReadTimeout = 60s;
constexpr auto kSamplePeriod = 1s;
constexpr auto kMatchLimit = 30min;

ManagerPrograms programs() { return {HAMR_MANAGER_PATH, HAMR_SIM_PATH, HAMR_AGENT_PATH}; }

double mib(long kib) { return static_cast<double>(kib) / 1024.0; }

// The CPU time (user + system) this process used so far, in seconds.
double own_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& time) {
    return static_cast<double>(time.tv_sec) + static_cast<double>(time.tv_usec) / 1e6;
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// The top-level "type" of a stream message. The manager writes keys sorted,
// so the top level's "type" is the last "type" key of the text (nested
// objects, "event", "players", "task", come before it).
std::string_view message_type(std::string_view text) {
  constexpr std::string_view kKey = "\"type\":\"";
  const auto at = text.rfind(kKey);
  if (at == std::string_view::npos) {
    return {};
  }
  const auto begin = at + kKey.size();
  const auto end = text.find('"', begin);
  return end == std::string_view::npos ? std::string_view{} : text.substr(begin, end - begin);
}

enum class Pace { ReadsAll, ReadsSlowly, NeverReads };

// One stream client of the match. ReadsAll and ReadsSlowly clients read on a
// thread of their own until the match's final status (or, for the slow
// ones, until finish() is called); a NeverReads client only connects.
// Ownership: owns its WebSocket client and thread; the destructor joins the
// thread and drops the connection.
// Thread-safety: start()/finish()/join() and the results from the owning
// thread; the results only after join().
class StreamClient {
 public:
  StreamClient(unsigned short port, Pace pace) : client_("127.0.0.1", port), pace_(pace) {}
  StreamClient(const StreamClient&) = delete;
  StreamClient& operator=(const StreamClient&) = delete;
  ~StreamClient() {
    finish();
    join();
  }

  // Connects to the match's stream; the refusal's text when it failed.
  [[nodiscard]] std::string connect(int match) {
    const auto connected = client_.connect("/api/v1/stream?match=" + std::to_string(match), {},
                                           pace_ == Pace::NeverReads ? kTinyReceiveBuffer : 0);
    return connected ? "" : std::to_string(connected.error().status) + " " + connected.error().body;
  }

  void start() {
    if (pace_ != Pace::NeverReads) {
      thread_ = std::thread([this] { run(); });
    }
  }

  // Tells a slow reader to stop after its current read.
  void finish() { finishing_.store(true); }

  void join() {
    if (thread_.joinable()) {
      thread_.join();
    }
  }

  [[nodiscard]] Pace pace() const { return pace_; }
  [[nodiscard]] std::uint64_t frames() const { return frames_; }
  [[nodiscard]] std::uint64_t messages() const { return messages_; }
  [[nodiscard]] bool saw_end() const { return saw_end_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  void run() {
    while (!finishing_.load() || pace_ == Pace::ReadsAll) {
      auto text = client_.read_text(kReadTimeout);
      if (!text) {
        error_ = text.error();
        return;
      }
      ++messages_;
      const auto type = message_type(*text);
      if (type == "frame") {
        ++frames_;
      } else if (type == "status") {
        const auto status = json::parse(*text, nullptr, false).value("status", "");
        if (status != "starting" && status != "running") {
          saw_end_ = true;
          return;
        }
      }
      if (pace_ == Pace::ReadsSlowly) {
        // The client's own pace, not a wait for anything.
        std::this_thread::sleep_for(kSlowReadPause);
      }
    }
  }

  WebSocketClient client_;
  Pace pace_;
  std::thread thread_;
  std::atomic<bool> finishing_{false};
  std::uint64_t frames_ = 0;
  std::uint64_t messages_ = 0;
  bool saw_end_ = false;
  std::string error_;
};

Pace pace_of(std::size_t index, std::size_t clients) {
  if (index < clients / 2) {
    return Pace::ReadsAll;
  }
  return index < clients * 3 / 4 ? Pace::ReadsSlowly : Pace::NeverReads;
}

void BM_LiveStream(benchmark::State& state) {
  const auto clients = static_cast<std::size_t>(state.range(0));
  const auto half_time = state.range(1);
  for (auto _ : state) {
    auto started = LiveManager::start(programs());
    if (!started) {
      state.SkipWithError(started.error().c_str());
      return;
    }
    LiveManager& manager = **started;
    const long rss_idle = manager.rss_kib();
    const double manager_cpu_before = manager.cpu_seconds();
    const double own_cpu_before = own_cpu_seconds();
    const json body = {{"server", {{"half_time", half_time}, {"seed", 7}}},
                       {"left", {{"players", kPlayers}}},
                       {"right", {{"players", kPlayers}}}};
    const auto created = manager.call("POST", "/api/v1/matches", body.dump());
    if (created.status != 201) {
      state.SkipWithError(("create answered " + created.body.dump()).c_str());
      return;
    }
    const int id = created.body.value("id", 0);
    const auto start = Clock::now();
    std::vector<std::unique_ptr<StreamClient>> readers;
    for (std::size_t i = 0; i < clients; ++i) {
      readers.push_back(std::make_unique<StreamClient>(manager.port(), pace_of(i, clients)));
      if (const auto refused = readers.back()->connect(id); !refused.empty()) {
        state.SkipWithError(("stream refused: " + refused).c_str());
        return;
      }
    }
    for (auto& reader : readers) {
      reader->start();
    }

    std::vector<long> samples{manager.rss_kib()};
    json match;
    auto next = Clock::now() + kSamplePeriod;
    while (Clock::now() - start < kMatchLimit) {
      std::this_thread::sleep_until(next);
      next += kSamplePeriod;
      samples.push_back(manager.rss_kib());
      match = manager.call("GET", "/api/v1/matches/" + std::to_string(id)).body;
      const auto status = match.value("status", "");
      if (status != "starting" && status != "running") {
        break;
      }
    }
    const double match_s = std::chrono::duration<double>(Clock::now() - start).count();
    samples.push_back(manager.rss_kib());
    const long rss_hwm = manager.peak_rss_kib();
    const double manager_cpu = manager.cpu_seconds() - manager_cpu_before;
    const double clients_cpu = own_cpu_seconds() - own_cpu_before;
    std::printf("clients %zu rss_mib", clients);
    for (const long sample : samples) {
      std::printf(" %.1f", mib(sample));
    }
    std::printf("\n");
    std::fflush(stdout);
    if (match.value("status", "") != "finished") {
      state.SkipWithError(("match did not finish: " + match.dump()).c_str());
      return;
    }

    std::uint64_t full_min = UINT64_MAX;
    std::uint64_t full_max = 0;
    std::uint64_t slow_total = 0;
    std::uint64_t frames_total = 0;
    std::uint64_t messages_total = 0;
    for (auto& reader : readers) {
      reader->finish();
    }
    for (auto& reader : readers) {
      reader->join();
      if (reader->pace() == Pace::ReadsAll) {
        if (!reader->saw_end()) {
          state.SkipWithError(("a reading client missed the end: " + reader->error()).c_str());
          return;
        }
        full_min = std::min(full_min, reader->frames());
        full_max = std::max(full_max, reader->frames());
      }
      if (reader->pace() == Pace::ReadsSlowly) {
        slow_total += reader->frames();
      }
      frames_total += reader->frames();
      messages_total += reader->messages();
    }
    readers.clear();
    if (const auto status = manager.stop(); status != 0) {
      state.SkipWithError("hamr-manager did not exit 0 on SIGTERM");
      return;
    }

    state.SetIterationTime(match_s);
    state.counters["rss_idle_mib"] = mib(rss_idle);
    state.counters["rss_first_mib"] = mib(samples.front());
    state.counters["rss_min_mib"] = mib(*std::min_element(samples.begin(), samples.end()));
    state.counters["rss_max_mib"] = mib(*std::max_element(samples.begin(), samples.end()));
    state.counters["rss_last_mib"] = mib(samples.back());
    state.counters["rss_hwm_mib"] = mib(rss_hwm);
    state.counters["samples"] = static_cast<double>(samples.size());
    state.counters["cycles"] = match.value("cycle", 0);
    state.counters["frames_full_min"] = static_cast<double>(full_min);
    state.counters["frames_full_max"] = static_cast<double>(full_max);
    state.counters["frames_slow_total"] = static_cast<double>(slow_total);
    state.counters["frames_total"] = static_cast<double>(frames_total);
    state.counters["messages_total"] = static_cast<double>(messages_total);
    state.counters["match_s"] = match_s;
    state.counters["manager_cpu_s"] = manager_cpu;
    state.counters["clients_cpu_s"] = clients_cpu;
  }
}
BENCHMARK(BM_LiveStream)
    ->ArgNames({"clients", "half_time"})
    ->Args({4, 300})
    ->Args({100, 300})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
