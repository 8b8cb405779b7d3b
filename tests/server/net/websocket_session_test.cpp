#include "server/net/websocket_session.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/net/responses.hpp"
#include "server/net/server.hpp"
#include "server/net/target.hpp"
#include "tests/support/http/websocket_client.hpp"

namespace hamr::server::net {
namespace {

namespace http = boost::beast::http;
namespace websocket = boost::beast::websocket;
using test_http::WebSocketClient;

// Upgrades /stream?topic=T to a subscription of T that first sends "hello";
// anything else is refused with 401 (no token) or 404.
tl::expected<Subscription, Response> decide(const Request& request) {
  const auto target = parse_target(
      std::string_view(request.message.target().data(), request.message.target().size()));
  if (!target || target->path != "/stream") {
    return tl::make_unexpected(
        error_response(http::status::not_found, "route.not_found", "no stream here"));
  }
  if (!target->query_value("token")) {
    return tl::make_unexpected(
        error_response(http::status::unauthorized, "auth.required", "token needed"));
  }
  Subscription subscription{{std::string(target->query_value("topic").value_or("all"))},
                            {HubMessage::make("hello")}};
  // kinds=a,b: the telemetry kinds taken (the manager's `telemetry`).
  if (const auto kinds = target->query_value("kinds")) {
    subscription.telemetry_kinds.emplace();
    for (std::size_t start = 0; start <= kinds->size();) {
      const auto comma = std::min(kinds->find(',', start), kinds->size());
      subscription.telemetry_kinds->emplace(kinds->substr(start, comma - start));
      start = comma + 1;
    }
  }
  return subscription;
}

class WebSocketSessionTest : public ::testing::Test {
 protected:
  void start(SessionLimits limits = {}) {
    ServerOptions options;
    options.port = 0;
    options.threads = 2;
    options.limits = limits;
    server_ = std::make_unique<Server>(
        options,
        Handlers{[](const Request&) {
                   return error_response(http::status::not_found, "route.not_found", "none");
                 },
                 decide},
        hub_);
    const auto bound = server_->start();
    ASSERT_TRUE(bound.has_value()) << bound.error();
    port_ = bound->port();
  }

  // A connected client that has read the initial "hello", which the session
  // sends only after subscribing: from then on, published messages reach it.
  std::unique_ptr<WebSocketClient> subscribed(const std::string& topic, int receive_buffer = 0) {
    auto client = std::make_unique<WebSocketClient>("127.0.0.1", port_);
    const auto connected =
        client->connect("/stream?token=t&topic=" + topic, {}, receive_buffer);
    EXPECT_TRUE(connected.has_value()) << (connected ? "" : connected.error().body);
    const auto hello = client->read_text();
    EXPECT_EQ(hello.value_or(hello.error()), "hello");
    return client;
  }

  // Every message `client` reads before "end" (a read error fails the test
  // and ends the list).
  static std::vector<std::string> read_until_end(WebSocketClient& client) {
    std::vector<std::string> texts;
    for (;;) {
      auto text = client.read_text();
      EXPECT_TRUE(text.has_value()) << (text ? "" : text.error());
      if (!text || *text == "end") {
        return texts;
      }
      texts.push_back(std::move(*text));
    }
  }

  // A server whose queues hold `cap` messages and a client of "match/1"
  // with a small receive buffer, so it falls behind at once.
  std::unique_ptr<WebSocketClient> slow_client_behind_cap(std::size_t cap) {
    SessionLimits limits;
    limits.websocket_queue_limit = cap;
    start(limits);
    return subscribed("match/1", 4096);
  }

  void TearDown() override {
    if (server_) {
      server_->stop();
    }
  }

  EventHub hub_;
  std::unique_ptr<Server> server_;
  unsigned short port_ = 0;
};

TEST_F(WebSocketSessionTest, EventsArriveInOrderAndFramesOnlyNewer) {
  start();
  auto client = subscribed("match/1");
  auto other = subscribed("match/2");
  // Odd numbers are events, even ones frames (droppable snapshots).
  for (int i = 0; i < 200; ++i) {
    hub_.publish("match/1", HubMessage::make(std::to_string(i), i % 2 == 0));
  }
  hub_.publish("match/1", HubMessage::make("end"));
  hub_.publish("match/2", HubMessage::make("other"));
  int next_event = 1;
  int last_frame = -1;
  int frames = 0;
  for (const auto& text : read_until_end(*client)) {
    const int n = std::stoi(text);
    if (n % 2 == 1) {
      ASSERT_EQ(n, next_event);
      next_event += 2;
    } else {
      ASSERT_GT(n, last_frame);
      last_frame = n;
      ++frames;
    }
  }
  EXPECT_EQ(next_event, 201);
  EXPECT_EQ(last_frame, 198);
  // A frame is dropped only when a newer one replaced it.
  EXPECT_EQ(hub_.stats().dropped, static_cast<std::uint64_t>(100 - frames));
  EXPECT_EQ(other->read_text().value_or("error"), "other");
}

TEST_F(WebSocketSessionTest, RefusedUpgradeGetsTheHttpError) {
  start();
  WebSocketClient client("127.0.0.1", port_);
  const auto refused = client.connect("/stream?topic=x");
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().status, 401);
  EXPECT_NE(refused.error().body.find("auth.required"), std::string::npos);

  WebSocketClient elsewhere("127.0.0.1", port_);
  const auto missing = elsewhere.connect("/nowhere?token=t");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().status, 404);
}

// Issue 9: cross-site WebSocket hijacking. Browsers send the page's Origin
// with the upgrade and no CORS rule protects the stream: the server must.
TEST_F(WebSocketSessionTest, UpgradeFromAForeignOriginOrHostIsRefused) {
  start();
  const std::string port = std::to_string(port_);
  for (const auto& [header, value] :
       {std::pair{std::string("Origin"), std::string("http://evil.example")},
        std::pair{std::string("Origin"), std::string("null")},
        std::pair{std::string("Host"), "evil.example:" + port}}) {
    WebSocketClient client("127.0.0.1", port_);
    const auto refused = client.connect("/stream?token=t&topic=x", {{header, value}});
    ASSERT_FALSE(refused.has_value()) << header << ": " << value;
    EXPECT_EQ(refused.error().status, 403) << header << ": " << value;
    EXPECT_NE(refused.error().body.find(header == "Origin" ? "origin.not_allowed"
                                                           : "host.not_allowed"),
              std::string::npos)
        << refused.error().body;
  }
  WebSocketClient same_origin("127.0.0.1", port_);
  const auto connected =
      same_origin.connect("/stream?token=t&topic=x", {{"Origin", "http://127.0.0.1:" + port}});
  ASSERT_TRUE(connected.has_value()) << connected.error().body;
  EXPECT_EQ(same_origin.read_text().value_or("error"), "hello");
}

TEST_F(WebSocketSessionTest, ClientThatNeverReadsKeepsOneWaitingFrame) {
  start();
  auto client = subscribed("match/1", 4096);
  const std::string frame(1024, 'f');
  constexpr int kMessages = 100000;
  HubStats worst;
  for (int i = 0; i < kMessages; ++i) {
    hub_.publish("match/1", HubMessage::make(frame, true));
    if (i % 1000 == 999) {
      const auto stats = hub_.stats();
      worst.max_queued = std::max(worst.max_queued, stats.max_queued);
      EXPECT_GE(stats.dropped, worst.dropped);
      worst.dropped = stats.dropped;
    }
  }
  const auto stats = hub_.stats();
  EXPECT_EQ(stats.subscribers, 1U);
  // The frame being written and the newest one waiting.
  EXPECT_LE(worst.max_queued, 2U);
  // 100 MB cannot sit in socket buffers: nearly everything was dropped.
  EXPECT_GT(stats.dropped, static_cast<std::uint64_t>(kMessages / 2));
}

TEST_F(WebSocketSessionTest, LaggingClientStillGetsTheNewestFrame) {
  auto client = slow_client_behind_cap(64);
  // Far more telemetry than the client takes, with a frame after each event:
  // the frames never starve behind the telemetry, and the last one arrives.
  const std::string event(1024, 'e');
  constexpr int kRounds = 20000;
  for (int i = 0; i < kRounds; ++i) {
    hub_.publish("match/1", HubMessage::make(event, false));
    hub_.publish("match/1", HubMessage::make("frame " + std::to_string(i), true));
  }
  hub_.publish("match/1", HubMessage::make("end", false));
  std::string last_frame;
  int frames = 0;
  for (const auto& text : read_until_end(*client)) {
    if (text.starts_with("frame ")) {
      ++frames;
      last_frame = text;
    }
  }
  EXPECT_EQ(last_frame, "frame " + std::to_string(kRounds - 1));
  EXPECT_GE(frames, 1);
  EXPECT_GT(hub_.stats().dropped, 0U);
}

TEST_F(WebSocketSessionTest, KeptMessagesAreBoundedByTheCap) {
  auto client = slow_client_behind_cap(64);
  const std::string event(1024, 'e');
  // The writer takes messages off the queue meanwhile, so the queue is
  // watched after every publish: it reaches the cap and never exceeds it.
  std::size_t deepest = 0;
  for (int i = 0; i < 30000; ++i) {
    hub_.publish("match/1", HubMessage::make(event, false));
    deepest = std::max(deepest, hub_.stats().max_queued);
  }
  EXPECT_EQ(deepest, 64U);
  EXPECT_GT(hub_.stats().dropped, 0U);
}

// The record is the stored history; a stream that lost events says how
// many, in order, so a client knows to read the history again.
TEST_F(WebSocketSessionTest, LostEventsAreAnnouncedByGapNotices) {
  auto client = slow_client_behind_cap(64);
  const std::string padding(1024, 'e');
  constexpr int kEvents = 30000;
  for (int i = 0; i < kEvents; ++i) {
    hub_.publish("match/1", HubMessage::make(std::to_string(i) + " " + padding));
  }
  hub_.publish("match/1", HubMessage::make("end"));
  int received = 0;
  int last = -1;
  std::uint64_t announced = 0;
  int notices = 0;
  for (const auto& text : read_until_end(*client)) {
    if (text.starts_with("{")) {
      const auto notice = nlohmann::json::parse(text);
      ASSERT_EQ(notice.value("type", ""), "gap") << text;
      ASSERT_GT(notice.value("dropped", 0U), 0U) << text;
      announced += notice.value("dropped", 0U);
      ++notices;
      continue;
    }
    const int n = std::stoi(text);
    ASSERT_GT(n, last);
    last = n;
    ++received;
  }
  EXPECT_EQ(last, kEvents - 1);
  EXPECT_GE(notices, 1);
  // Every event either arrived or was announced lost, and those are the drops.
  EXPECT_EQ(static_cast<std::uint64_t>(received) + announced, static_cast<std::uint64_t>(kEvents));
  EXPECT_EQ(hub_.stats().dropped, announced);
}

TEST_F(WebSocketSessionTest, OnlyTheSubscribedTelemetryKindsAreQueued) {
  start();
  auto client = std::make_unique<WebSocketClient>("127.0.0.1", port_);
  ASSERT_TRUE(client->connect("/stream?token=t&topic=match/1&kinds=bid,award").has_value());
  EXPECT_EQ(client->read_text().value_or("error"), "hello");
  auto everything = subscribed("match/1");
  const std::vector<std::pair<std::string, std::string>> published = {
      {"say 1", "say"}, {"bid 1", "bid"}, {"status 1", ""}, {"utility 1", "utility"},
      {"award 1", "award"}, {"frame 1", ""}};
  for (const auto& [text, kind] : published) {
    hub_.publish("match/1", HubMessage::make(text, text.starts_with("frame"), kind));
  }
  hub_.publish("match/1", HubMessage::make("end"));
  EXPECT_EQ(read_until_end(*client),
            (std::vector<std::string>{"bid 1", "status 1", "award 1", "frame 1"}));
  EXPECT_EQ(read_until_end(*everything).size(), published.size());
  EXPECT_EQ(hub_.stats().dropped, 0U) << "a kind left out is not a drop";
}

TEST_F(WebSocketSessionTest, StopClosesWithGoingAway) {
  start();
  auto client = subscribed("match/1");
  std::thread stopper([this] { server_->stop(); });
  const auto read = client->read_text();
  stopper.join();
  ASSERT_FALSE(read.has_value());
  ASSERT_TRUE(client->close_reason().has_value()) << read.error();
  EXPECT_EQ(client->close_reason()->code, websocket::close_code::going_away);
  EXPECT_EQ(hub_.subscriber_count("match/1"), 0U);
}

TEST_F(WebSocketSessionTest, ClosedClientIsUnsubscribed) {
  start();
  {
    auto client = subscribed("match/3");
    EXPECT_EQ(hub_.subscriber_count("match/3"), 1U);
    client->close();
  }
  // The session ends once the close handshake is done; publishing to it
  // afterwards is harmless and reaches nobody.
  server_->stop();
  EXPECT_EQ(hub_.publish("match/3", HubMessage::make("late")), 0U);
}

}  // namespace
}  // namespace hamr::server::net
