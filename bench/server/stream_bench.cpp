// Stream fan-out benchmarks: the manager's EventHub feeding WebSocket
// sessions of a real net::Server over loopback, with frame-sized (2 KiB)
// messages.
//
//   cmake --build build-bench --target server_stream_bench
//   build-bench/bench/server/server_stream_bench
//   build-bench/bench/server/server_stream_bench --benchmark_filter=SlowClient
//
// Fanout/C/R: C clients subscribed to one topic; the publisher sends R
// messages per second for 2 s (R = 0: as fast as it can), every one
// droppable like a monitor frame, then one non-droppable end marker each
// client reads to finish. Counters: delivered_per_s (messages received by all
// clients together per second of the run), delivered_frac (received /
// published x clients), dropped (the hub's count of messages slow queues
// dropped), lat_p50_us / lat_p99_us (publish to receipt).
//
// SlowClient: one client that never reads (4 KiB receive buffer) and one
// that reads, while 300000 messages (600 MiB) are published as fast as
// possible (9 of 10 droppable frames, 1 of 10 non-droppable like telemetry).
// Counters: the process's RSS before and after 10000, 60000 and 300000
// messages, and its peak sampled every 500 (rss_*_mib; the server, the
// clients and the publisher share the process), the deepest subscriber queue
// seen (messages), the drops, and what the reading client got.
// Memory is bounded when rss_300k_mib stays near rss_60k_mib although five
// times as many messages went out. Run it alone (--benchmark_filter) for
// clean RSS figures: the fan-out runs before it leave the heap grown.

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "server/net/event_hub.hpp"
#include "server/net/handler.hpp"
#include "server/net/hub_message.hpp"
#include "server/net/responses.hpp"
#include "server/net/server.hpp"
#include "tests/support/http/websocket_client.hpp"

namespace {

namespace http = boost::beast::http;
using hamr::server::net::EventHub;
using hamr::server::net::Handlers;
using hamr::server::net::HubMessage;
using hamr::server::net::Request;
using hamr::server::net::Response;
using hamr::server::net::Server;
using hamr::server::net::ServerOptions;
using hamr::server::net::Subscription;
using hamr::test_http::WebSocketClient;
using Clock = std::chrono::steady_clock;

constexpr std::string_view kTopic = "match/1";
constexpr std::string_view kHello = "hello";
constexpr std::string_view kEnd = "end";
constexpr std::size_t kFrameBytes = 2048;
constexpr std::string_view kSentKey = "\"sent_ns\":";
constexpr auto kReadTimeout = std::chrono::seconds(10);
constexpr auto kFanoutRun = std::chrono::seconds(2);

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

// A 2 KiB JSON text shaped like a monitor frame, stamped with its publish
// time so a reader can measure the delay.
std::string frame_text(std::int64_t sent_ns) {
  std::string text = "{\"type\":\"frame\"," + std::string(kSentKey) + std::to_string(sent_ns) +
                     ",\"players\":\"";
  text.resize(kFrameBytes - 2, 'p');
  text += "\"}";
  return text;
}

std::optional<std::int64_t> sent_ns_of(std::string_view text) {
  const auto at = text.find(kSentKey);
  if (at == std::string_view::npos) {
    return std::nullopt;
  }
  const char* first = text.data() + at + kSentKey.size();
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(first, text.data() + text.size(), value);
  if (ec != std::errc{}) {
    return std::nullopt;
  }
  return value;
}

// The process's resident set (VmRSS) in MiB; 0 when /proc is unreadable.
double rss_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) {
      return std::stod(line.substr(6)) / 1024.0;
    }
  }
  return 0.0;
}

// A net::Server on 127.0.0.1:0 whose every upgrade subscribes to kTopic and
// first receives kHello; plain HTTP requests get 404.
// Ownership: owns the hub and the server (the hub outlives it).
// Thread-safety: as net::Server; hub() may be used from any thread.
class StreamServer {
 public:
  StreamServer() {
    ServerOptions options;
    options.port = 0;
    options.threads = 2;
    options.shutdown_grace = std::chrono::seconds(2);
    Handlers handlers{
        [](const Request&) {
          return hamr::server::net::error_response(http::status::not_found, "route.not_found",
                                                   "streams only");
        },
        [](const Request&) -> tl::expected<Subscription, Response> {
          return Subscription{{std::string(kTopic)}, {HubMessage::make(std::string(kHello))}};
        }};
    server_ = std::make_unique<Server>(options, std::move(handlers), hub_);
  }
  StreamServer(const StreamServer&) = delete;
  StreamServer& operator=(const StreamServer&) = delete;
  ~StreamServer() { server_->stop(); }

  // Starts listening; the bound port, or why it failed.
  [[nodiscard]] tl::expected<unsigned short, std::string> start() {
    const auto bound = server_->start();
    if (!bound) {
      return tl::make_unexpected(bound.error());
    }
    return bound->port();
  }

  [[nodiscard]] EventHub& hub() { return hub_; }

 private:
  EventHub hub_;
  std::unique_ptr<Server> server_;
};

// One WebSocket client; once connected, it reads on its own thread until the
// end marker (or an error), counting frames and, if asked, their delays.
// Ownership: owns its client and thread (joined by join() or the destructor).
// Thread-safety: connect()/start()/join() from the owning thread; the
// results are read after join().
class Reader {
 public:
  Reader(unsigned short port, bool record_latency)
      : client_("127.0.0.1", port), record_latency_(record_latency) {}
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  ~Reader() { join(); }

  // Connects and waits for the hello, after which published messages reach
  // this client. `receive_buffer` > 0 shrinks the socket's receive buffer.
  [[nodiscard]] tl::expected<void, std::string> connect(int receive_buffer = 0) {
    const auto connected = client_.connect("/stream", {}, receive_buffer);
    if (!connected) {
      return tl::make_unexpected("connect: " + connected.error().body);
    }
    const auto hello = client_.read_text(kReadTimeout);
    if (!hello || *hello != kHello) {
      return tl::make_unexpected("no hello: " + hello.value_or(hello.error()));
    }
    return {};
  }

  void start() {
    thread_ = std::thread([this] { run(); });
  }

  void join() {
    if (thread_.joinable()) {
      thread_.join();
    }
  }

  // Sends the closing handshake (bounded); call after join().
  void close() { client_.close(); }

  [[nodiscard]] std::uint64_t received() const { return received_; }
  [[nodiscard]] const std::vector<std::int64_t>& latencies_ns() const { return latencies_ns_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  void run() {
    while (true) {
      auto text = client_.read_text(kReadTimeout);
      if (!text) {
        error_ = text.error();
        return;
      }
      if (*text == kEnd) {
        return;
      }
      ++received_;
      if (record_latency_) {
        if (const auto sent = sent_ns_of(*text)) {
          latencies_ns_.push_back(now_ns() - *sent);
        }
      }
    }
  }

  WebSocketClient client_;
  bool record_latency_;
  std::thread thread_;
  std::uint64_t received_ = 0;
  std::vector<std::int64_t> latencies_ns_;
  std::string error_;
};

double percentile_us(std::vector<std::int64_t>& values, double fraction) {
  if (values.empty()) {
    return 0.0;
  }
  const auto at = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(at), values.end());
  return static_cast<double>(values[at]) / 1000.0;
}

void BM_Fanout(benchmark::State& state) {
  const auto clients = static_cast<std::size_t>(state.range(0));
  const auto rate = state.range(1);
  for (auto _ : state) {
    StreamServer server;
    const auto port = server.start();
    if (!port) {
      state.SkipWithError(port.error().c_str());
      return;
    }
    std::vector<std::unique_ptr<Reader>> readers;
    for (std::size_t i = 0; i < clients; ++i) {
      readers.push_back(std::make_unique<Reader>(*port, true));
      if (const auto connected = readers.back()->connect(); !connected) {
        state.SkipWithError(connected.error().c_str());
        return;
      }
    }
    for (auto& reader : readers) {
      reader->start();
    }

    const auto period = rate > 0 ? std::chrono::nanoseconds(1'000'000'000 / rate)
                                 : std::chrono::nanoseconds(0);
    const auto start = Clock::now();
    auto next = start;
    std::uint64_t published = 0;
    while (Clock::now() - start < kFanoutRun) {
      server.hub().publish(std::string(kTopic), HubMessage::make(frame_text(now_ns()), true));
      ++published;
      if (rate > 0) {
        next += period;
        std::this_thread::sleep_until(next);
      }
    }
    server.hub().publish(std::string(kTopic), HubMessage::make(std::string(kEnd)));
    for (auto& reader : readers) {
      reader->join();
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const auto stats = server.hub().stats();

    std::uint64_t received = 0;
    std::vector<std::int64_t> latencies;
    for (auto& reader : readers) {
      if (!reader->error().empty()) {
        state.SkipWithError(("reader: " + reader->error()).c_str());
        return;
      }
      received += reader->received();
      latencies.insert(latencies.end(), reader->latencies_ns().begin(),
                       reader->latencies_ns().end());
      reader->close();
    }
    state.SetIterationTime(seconds);
    state.counters["published"] = static_cast<double>(published);
    state.counters["delivered_per_s"] = static_cast<double>(received) / seconds;
    state.counters["delivered_frac"] =
        static_cast<double>(received) / static_cast<double>(published * clients);
    state.counters["dropped"] = static_cast<double>(stats.dropped);
    state.counters["lat_p50_us"] = percentile_us(latencies, 0.50);
    state.counters["lat_p99_us"] = percentile_us(latencies, 0.99);
  }
}
BENCHMARK(BM_Fanout)
    ->ArgNames({"clients", "rate"})
    ->ArgsProduct({{1, 10, 50}, {1000, 0}})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

void BM_SlowClient(benchmark::State& state) {
  constexpr std::uint64_t kFirst = 10000;
  constexpr std::uint64_t kSecond = 60000;
  constexpr std::uint64_t kTotal = 300000;
  constexpr std::uint64_t kSampleEvery = 500;
  constexpr int kTinyReceiveBuffer = 4096;
  for (auto _ : state) {
    StreamServer server;
    const auto port = server.start();
    if (!port) {
      state.SkipWithError(port.error().c_str());
      return;
    }
    auto stalled = std::make_unique<WebSocketClient>("127.0.0.1", *port);
    if (const auto connected = stalled->connect("/stream", {}, kTinyReceiveBuffer); !connected) {
      state.SkipWithError(("stalled client: " + connected.error().body).c_str());
      return;
    }
    Reader reader(*port, false);
    if (const auto connected = reader.connect(); !connected) {
      state.SkipWithError(connected.error().c_str());
      return;
    }
    reader.start();

    const double rss_start = rss_mib();
    double rss_first = 0.0;
    double rss_second = 0.0;
    double rss_peak = rss_start;
    std::size_t max_queued = 0;
    const auto start = Clock::now();
    for (std::uint64_t i = 1; i <= kTotal; ++i) {
      server.hub().publish(std::string(kTopic),
                           HubMessage::make(frame_text(now_ns()), i % 10 != 0));
      if (i % kSampleEvery == 0) {
        rss_peak = std::max(rss_peak, rss_mib());
        max_queued = std::max(max_queued, server.hub().stats().max_queued);
      }
      if (i == kFirst) {
        rss_first = rss_mib();
      }
      if (i == kSecond) {
        rss_second = rss_mib();
      }
    }
    const double rss_end = rss_mib();
    const auto stats = server.hub().stats();
    server.hub().publish(std::string(kTopic), HubMessage::make(std::string(kEnd)));
    reader.join();
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (!reader.error().empty()) {
      state.SkipWithError(("reader: " + reader.error()).c_str());
      return;
    }
    // Dropping the stalled client closes its socket, so the server's pending
    // write fails and that session ends before the server stops.
    stalled.reset();
    reader.close();

    state.SetIterationTime(seconds);
    state.counters["published"] = static_cast<double>(kTotal);
    state.counters["rss_start_mib"] = rss_start;
    state.counters["rss_10k_mib"] = rss_first;
    state.counters["rss_60k_mib"] = rss_second;
    state.counters["rss_300k_mib"] = rss_end;
    state.counters["rss_peak_mib"] = rss_peak;
    state.counters["max_queued"] = static_cast<double>(max_queued);
    state.counters["dropped"] = static_cast<double>(stats.dropped);
    state.counters["reader_received"] = static_cast<double>(reader.received());
  }
}
BENCHMARK(BM_SlowClient)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
