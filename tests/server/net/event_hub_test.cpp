#include "server/net/event_hub.hpp"

#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace hamr::server::net {
namespace {

class RecordingSubscriber : public Subscriber {
 public:
  void deliver(const HubMessage& message) override {
    const std::lock_guard lock(mutex_);
    texts_.push_back(*message.text);
  }
  [[nodiscard]] SubscriberStats stats() const override {
    const std::lock_guard lock(mutex_);
    return SubscriberStats{texts_.size(), 0};
  }
  [[nodiscard]] std::vector<std::string> texts() const {
    const std::lock_guard lock(mutex_);
    return texts_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> texts_;
};

TEST(EventHubTest, DeliversOnlyToTopicSubscribersInOrder) {
  EventHub hub;
  auto one = std::make_shared<RecordingSubscriber>();
  auto all = std::make_shared<RecordingSubscriber>();
  hub.subscribe("match/1", one);
  hub.subscribe(std::string(EventHub::kAllTopic), all);
  EXPECT_EQ(hub.publish("match/1", HubMessage::make("a")), 1U);
  EXPECT_EQ(hub.publish("match/2", HubMessage::make("b")), 0U);
  EXPECT_EQ(hub.publish(std::string(EventHub::kAllTopic), HubMessage::make("c")), 1U);
  EXPECT_EQ(hub.publish("match/1", HubMessage::make("d")), 1U);
  EXPECT_EQ(one->texts(), (std::vector<std::string>{"a", "d"}));
  EXPECT_EQ(all->texts(), (std::vector<std::string>{"c"}));
}

TEST(EventHubTest, SubscribingTwiceDeliversOnce) {
  EventHub hub;
  auto subscriber = std::make_shared<RecordingSubscriber>();
  hub.subscribe("t", subscriber);
  hub.subscribe("t", subscriber);
  EXPECT_EQ(hub.subscriber_count("t"), 1U);
  EXPECT_EQ(hub.publish("t", HubMessage::make("x")), 1U);
}

TEST(EventHubTest, ExpiredAndUnsubscribedAreSkipped) {
  EventHub hub;
  auto kept = std::make_shared<RecordingSubscriber>();
  auto gone = std::make_shared<RecordingSubscriber>();
  auto left = std::make_shared<RecordingSubscriber>();
  hub.subscribe("t", kept);
  hub.subscribe("t", gone);
  hub.subscribe("t", left);
  hub.subscribe("u", left);
  gone.reset();
  hub.unsubscribe(left.get());
  EXPECT_EQ(hub.subscriber_count("t"), 1U);
  EXPECT_EQ(hub.subscriber_count("u"), 0U);
  EXPECT_EQ(hub.publish("t", HubMessage::make("x")), 1U);
  EXPECT_TRUE(left->texts().empty());
}

TEST(EventHubTest, StatsCountDistinctSubscribers) {
  EventHub hub;
  auto a = std::make_shared<RecordingSubscriber>();
  auto b = std::make_shared<RecordingSubscriber>();
  hub.subscribe("t", a);
  hub.subscribe("u", a);
  hub.subscribe("u", b);
  hub.publish("u", HubMessage::make("1"));
  hub.publish("u", HubMessage::make("2"));
  hub.publish("t", HubMessage::make("3"));
  const auto stats = hub.stats();
  EXPECT_EQ(stats.subscribers, 2U);
  EXPECT_EQ(stats.max_queued, 3U);
}

TEST(EventHubTest, ConcurrentPublishersReachEverySubscriber) {
  EventHub hub;
  auto subscriber = std::make_shared<RecordingSubscriber>();
  hub.subscribe("t", subscriber);
  std::vector<std::thread> publishers;
  for (int p = 0; p < 4; ++p) {
    publishers.emplace_back([&hub] {
      for (int i = 0; i < 1000; ++i) {
        hub.publish("t", HubMessage::make("m"));
      }
    });
  }
  for (auto& thread : publishers) {
    thread.join();
  }
  EXPECT_EQ(subscriber->texts().size(), 4000U);
}

}  // namespace
}  // namespace hamr::server::net
