#include "server/match/match_registry.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/free_ports.hpp"
#include "tests/support/wait.hpp"

namespace hamr::server::match {
namespace {

using namespace std::chrono_literals;

// Counts status reports; nothing else matters here.
class StatusCounter : public MatchObserver {
 public:
  void on_status(const MatchInfo& match) override {
    if (match.status == MatchStatus::Running) {
      ++running;
    }
  }
  void on_frame(long long, const Frame&) override {}
  void on_telemetry(long long, const std::string&, std::string) override {}
  void on_process(long long, const RobotInfo&) override {}
  void on_restart_pending(long long, const RobotInfo&) override {}
  void on_log(long long, const std::string&, const std::string&) override {}
  int running = 0;
};

TEST(MatchRegistryTest, FindsRunnersByIdAndRefusesDuplicates) {
  boost::asio::io_context io;
  MatchRegistry registry;
  RunnerOptions options{HAMR_SIM_PATH, HAMR_AGENT_PATH, "/nonexistent", 1s, 1s};
  auto first = MatchRunner::create(io, 1, MatchConfig{}, options, nullptr, nullptr);
  auto second = MatchRunner::create(io, 2, MatchConfig{}, options, nullptr, nullptr);
  EXPECT_TRUE(registry.add(first));
  EXPECT_TRUE(registry.add(second));
  EXPECT_FALSE(registry.add(MatchRunner::create(io, 1, MatchConfig{}, options, nullptr, nullptr)));
  EXPECT_EQ(registry.find(1), first);
  EXPECT_EQ(registry.find(3), nullptr);
  EXPECT_EQ(registry.running(), 2);
  registry.remove(1);
  EXPECT_EQ(registry.find(1), nullptr);
  EXPECT_EQ(registry.all().size(), 1U);
}

TEST(MatchRegistryTest, StopAllReturnsWhenEveryProcessIsGone) {
  const auto base = test_support::free_udp_base(3 * 2);
  ASSERT_NE(base, 0);
  supervisor::PortPool pool(base, 2);
  boost::asio::io_context io;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hamr-registry-test-" + std::to_string(::getpid()));
  MatchRegistry registry;
  auto counter = std::make_shared<StatusCounter>();
  for (long long id : {1LL, 2LL}) {
    MatchConfig config;
    config.half_time = 30;
    config.left.players = 1;
    config.right.players = 1;
    RunnerOptions options{HAMR_SIM_PATH, HAMR_AGENT_PATH, dir / std::to_string(id), 20s, 2s};
    auto runner = MatchRunner::create(io, id, config, options, &pool, counter);
    ASSERT_TRUE(runner->start());
    registry.add(runner);
  }
  ASSERT_TRUE(test_support::run_until(io, [&] { return counter->running == 2; }, 60s));
  bool stopped = false;
  registry.stop_all([&] { stopped = true; });
  ASSERT_TRUE(test_support::run_until(io, [&] { return stopped; }, 30s));
  for (const auto& runner : registry.all()) {
    EXPECT_EQ(runner->info().status, MatchStatus::Stopped)
        << to_string(runner->info().status) << ": " << runner->info().error.value_or("");
    EXPECT_TRUE(runner->done());
  }
  EXPECT_EQ(registry.running(), 0);
  EXPECT_EQ(pool.leased(), 0);
  std::filesystem::remove_all(dir);
}

TEST(MatchRegistryTest, StopAllWithNothingRunningIsDoneAtOnce) {
  MatchRegistry registry;
  bool stopped = false;
  registry.stop_all([&] { stopped = true; });
  EXPECT_TRUE(stopped);
}

}  // namespace
}  // namespace hamr::server::match
