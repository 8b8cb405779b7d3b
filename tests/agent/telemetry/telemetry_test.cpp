#include "agent/telemetry/telemetry.hpp"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace hamr::agent::telemetry {
namespace {

using nlohmann::json;

std::vector<json> parse_lines(const std::string& text) {
  std::vector<json> events;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    events.push_back(json::parse(line));
  }
  return events;
}

// A stream buffer that holds the first write until released, standing in
// for a pipe nobody reads: the writer thread blocks, the buffer fills.
class GatedBuffer : public std::stringbuf {
 public:
  void wait_until_blocked() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return blocked_; });
  }
  void release() {
    std::lock_guard lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }

 protected:
  std::streamsize xsputn(const char* text, std::streamsize count) override {
    {
      std::unique_lock lock(mutex_);
      blocked_ = true;
      changed_.notify_all();
      changed_.wait(lock, [this] { return open_; });
    }
    return std::stringbuf::xsputn(text, count);
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool blocked_ = false;
  bool open_ = false;
};

TEST(TelemetryTest, WritesOneStampedJsonLinePerEventAndAFinalCount) {
  std::ostringstream out;
  {
    Telemetry telemetry(out, "HAMR");
    telemetry.set_robot(7);
    EXPECT_TRUE(telemetry.emit("utility", 12, {{"task", 3}, {"utility", 41}}));
    EXPECT_TRUE(telemetry.emit("say", 12, {{"text", "eBj403-33"}, {"layer", "coordinator"}}));
    telemetry.finish(13);
  }
  EXPECT_EQ(out.str(),
            R"({"cycle":12,"event":"utility","robot":7,"task":3,"team":"HAMR","utility":41})"
            "\n"
            R"({"cycle":12,"event":"say","layer":"coordinator","robot":7,"team":"HAMR","text":"eBj403-33"})"
            "\n"
            R"({"cycle":13,"dropped":0,"event":"telemetry_end","robot":7,"sent":2,"team":"HAMR"})"
            "\n");
}

TEST(TelemetryTest, StampsOverwriteTheCallersFieldsAndNonObjectsBecomeEmpty) {
  std::ostringstream out;
  Telemetry telemetry(out, "T");
  telemetry.emit("play", 5, {{"cycle", 99}, {"event", "fake"}, {"name", "drive"}});
  telemetry.emit("replan", 6, json::array({1, 2}));
  telemetry.finish(6);
  const auto events = parse_lines(out.str());
  ASSERT_EQ(events.size(), 3U);
  EXPECT_EQ(events[0]["event"], "play");
  EXPECT_EQ(events[0]["cycle"], 5);
  EXPECT_EQ(events[0]["name"], "drive");
  EXPECT_EQ(events[1], (json{{"event", "replan"}, {"cycle", 6}, {"team", "T"}, {"robot", 0}}));
}

TEST(TelemetryTest, AFullBufferDropsCountsAndReportsTheOverflow) {
  GatedBuffer gate;
  std::ostream out(&gate);
  Telemetry telemetry(out, "HAMR", 4);
  // The writer takes the first event and blocks writing it.
  ASSERT_TRUE(telemetry.emit("heard", 1));
  gate.wait_until_blocked();
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(telemetry.emit("heard", 2));
  }
  // Full: these three are dropped without waiting.
  EXPECT_FALSE(telemetry.emit("heard", 3));
  EXPECT_FALSE(telemetry.emit("heard", 3));
  EXPECT_FALSE(telemetry.emit("heard", 3));
  EXPECT_EQ(telemetry.counts().dropped, 3U);
  gate.release();
  telemetry.finish(4);

  const auto events = parse_lines(gate.str());
  ASSERT_EQ(events.size(), 6U);
  const json& end = events.back();
  EXPECT_EQ(end["event"], "telemetry_end");
  EXPECT_EQ(end["sent"], 5);
  EXPECT_EQ(end["dropped"], 3);
  // The reader got exactly `sent` events before the final one.
  EXPECT_EQ(events.size() - 1, end["sent"].get<std::size_t>());
}

TEST(TelemetryTest, TheNextEventWithRoomCarriesAnOverflowReport) {
  GatedBuffer gate;
  std::ostream out(&gate);
  Telemetry telemetry(out, "HAMR", 3);
  ASSERT_TRUE(telemetry.emit("say", 1));
  gate.wait_until_blocked();
  for (int i = 0; i < 3; ++i) {
    telemetry.emit("say", 2);
  }
  EXPECT_FALSE(telemetry.emit("say", 2));
  EXPECT_FALSE(telemetry.emit("say", 2));
  gate.release();
  // Wait for the writer to drain by finishing after one more event would
  // fit: emit until accepted (the writer empties the queue quickly).
  while (!telemetry.emit("say", 9)) {
  }
  telemetry.finish(10);
  const auto events = parse_lines(gate.str());
  std::vector<json> overflow;
  for (const auto& event : events) {
    if (event["event"] == "telemetry_overflow") {
      overflow.push_back(event);
    }
  }
  ASSERT_FALSE(overflow.empty());
  EXPECT_EQ(overflow.front()["cycle"], 9);
  std::uint64_t reported = 0;
  for (const auto& event : overflow) {
    reported += event["dropped"].get<std::uint64_t>();
  }
  EXPECT_EQ(reported, telemetry.counts().dropped);
  EXPECT_EQ(events.back()["sent"].get<std::size_t>(), events.size() - 1);
  EXPECT_EQ(events.back()["dropped"], telemetry.counts().dropped);
}

// Counts the stream's flushes (sync), one per batch the writer wrote.
class CountingBuffer : public std::stringbuf {
 public:
  [[nodiscard]] int syncs() const { return syncs_; }

 protected:
  int sync() override {
    ++syncs_;
    return std::stringbuf::sync();
  }

 private:
  int syncs_ = 0;
};

TEST(TelemetryTest, AfterAFlushEventsGoOutOneBatchPerFlush) {
  CountingBuffer buffer;
  std::ostream out(&buffer);
  // No delay-driven write of lines no flush took gets in between.
  Telemetry telemetry(out, "HAMR", Telemetry::kDefaultCapacity, Telemetry::kDefaultFlushInterval,
                      std::chrono::hours(1));
  // The caller flushes: from now on only flush() wakes the writer.
  telemetry.flush();
  for (int i = 0; i < 5; ++i) {
    EXPECT_TRUE(telemetry.emit("heard", 7, {{"from", i}}));
  }
  telemetry.flush();
  telemetry.finish(8);
  // One batch for the five events, one write for telemetry_end.
  EXPECT_EQ(buffer.syncs(), 2);
  const auto events = parse_lines(buffer.str());
  ASSERT_EQ(events.size(), 6U);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(events[static_cast<std::size_t>(i)]["from"], i);
  }
  EXPECT_EQ(events.back()["sent"], 5);
}

TEST(TelemetryTest, EmitFieldsWritesTheLineEmitWritesForTheSameObject) {
  std::ostringstream fast;
  std::ostringstream general;
  {
    Telemetry a(fast, "HAMR");
    Telemetry b(general, "HAMR");
    a.set_robot(4);
    b.set_robot(4);
    const Field blocked[] = {{"coordinator", 1U}};
    a.emit_fields("cycle_stats", 12,
                  {{"decision_us", 131L},
                   {"situation", "play_on"},
                   {"task", nullptr},
                   {"blocked", std::span<const Field>(blocked)},
                   {"dropped", 0U},
                   {"event", "ignored"}});
    b.emit("cycle_stats", 12,
           {{"decision_us", 131},
            {"situation", "play_on"},
            {"task", nullptr},
            {"blocked", {{"coordinator", 1}}},
            {"dropped", 0},
            {"event", "ignored"}});
    a.emit_fields("utility", 13, {{"what", "mark"}, {"target", 9}, {"utility", 80.0}, {"wire", 80}});
    b.emit("utility", 13, {{"what", "mark"}, {"target", 9}, {"utility", 80.0}, {"wire", 80}});
    a.finish(14);
    b.finish(14);
  }
  EXPECT_EQ(fast.str(), general.str());
  EXPECT_EQ(parse_lines(fast.str()).front(),
            json::parse(R"({"blocked":{"coordinator":1},"cycle":12,"decision_us":131,"dropped":0,)"
                        R"("event":"cycle_stats","robot":4,"situation":"play_on","task":null,)"
                        R"("team":"HAMR"})"));
}

TEST(TelemetryTest, WithinTheFlushIntervalEventsWaitForALaterFlushOrFinish) {
  CountingBuffer buffer;
  std::ostream out(&buffer);
  Telemetry telemetry(out, "HAMR", Telemetry::kDefaultCapacity, std::chrono::hours(1),
                      std::chrono::hours(1));
  telemetry.flush();
  for (int i = 0; i < 5; ++i) {
    EXPECT_TRUE(telemetry.emit_fields("heard", 7, {{"from", i}}));
    // Only the first of these wakes the writer; an hour never passes.
    telemetry.flush();
  }
  telemetry.finish(8);
  // At most the first flush's batch and the rest at finish, then the end.
  EXPECT_LE(buffer.syncs(), 3);
  const auto events = parse_lines(buffer.str());
  ASSERT_EQ(events.size(), 6U);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(events[static_cast<std::size_t>(i)]["from"], i);
  }
  EXPECT_EQ(events.back()["sent"], 5);
}

// Hands each batch the writer wrote to the test thread (sync() ends one).
class WatchedBuffer : public std::stringbuf {
 public:
  // The text written, once `batches` batches were; nullopt if they were
  // not within a minute (the deadline is only a failure guard).
  std::optional<std::string> wait_for_batches(int batches) {
    std::unique_lock lock(mutex_);
    if (!synced_.wait_for(lock, std::chrono::minutes(1), [&] { return syncs_ >= batches; })) {
      return std::nullopt;
    }
    return str();
  }

 protected:
  std::streamsize xsputn(const char* text, std::streamsize count) override {
    std::lock_guard lock(mutex_);
    return std::stringbuf::xsputn(text, count);
  }
  int sync() override {
    std::lock_guard lock(mutex_);
    ++syncs_;
    synced_.notify_all();
    return std::stringbuf::sync();
  }

 private:
  std::mutex mutex_;
  std::condition_variable synced_;
  int syncs_ = 0;
};

TEST(TelemetryTest, EventsAFlushLeftGoOutWhenTheIntervalIsUpWithoutAnotherFlush) {
  // A robot taken off the pitch by a kill decides no more, so it flushes no
  // more: its last cycle's lines, left by a flush within the interval, went
  // out only at a flush that never came, and the manager, which waits for
  // that cycle's cycle_stats before the SIGKILL, waited in vain.
  WatchedBuffer buffer;
  std::ostream out(&buffer);
  Telemetry telemetry(out, "HAMR", Telemetry::kDefaultCapacity, std::chrono::milliseconds(50));
  // The caller flushes (from now on only flush() wakes the writer); the
  // first flush with events is due and starts the interval.
  telemetry.flush();
  EXPECT_TRUE(telemetry.emit_fields("say", 7, {{"text", "first"}}));
  telemetry.flush();
  ASSERT_TRUE(buffer.wait_for_batches(1).has_value());
  EXPECT_TRUE(telemetry.emit_fields("cycle_stats", 8, {{"dropped", 0U}}));
  // Within the 50 ms of the first wake (or not, on a slow machine: then
  // this flush writes it) — either way no flush comes after it.
  telemetry.flush();
  const auto written = buffer.wait_for_batches(2);
  ASSERT_TRUE(written.has_value()) << "the cycle_stats line never left the buffer";
  const auto events = parse_lines(*written);
  ASSERT_EQ(events.size(), 2U);
  EXPECT_EQ(events[1]["event"], "cycle_stats");
  EXPECT_EQ(events[1]["cycle"], 8);
  telemetry.finish(8);
}

TEST(TelemetryTest, NothingIsAcceptedAfterFinish) {
  std::ostringstream out;
  Telemetry telemetry(out, "HAMR");
  telemetry.finish(0);
  EXPECT_FALSE(telemetry.emit("say", 1));
  telemetry.finish(2);
  EXPECT_EQ(parse_lines(out.str()).size(), 1U);
  EXPECT_EQ(telemetry.counts().dropped, 0U);
}

}  // namespace
}  // namespace hamr::agent::telemetry
