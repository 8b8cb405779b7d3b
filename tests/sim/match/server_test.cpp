#include "sim/match/server.hpp"

#include <chrono>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "rcss/params/player_params.hpp"
#include "rcss/params/server_params.hpp"
#include "sim/clock/time_source.hpp"
#include "sim/net/compression.hpp"
#include "tests/support/local_client.hpp"
#include "tests/support/udp_client.hpp"

namespace hamr::sim::match {
namespace {

using std::chrono::milliseconds;
using test_support::LocalClient;
using test_support::UdpClient;

constexpr milliseconds kWait{2000};

// Synch-mode options on ephemeral ports without log files.
Options test_options() {
  Options options;
  options.server.port = 0;
  options.server.coach_port = 0;
  options.server.olcoach_port = 0;
  options.server.synch_mode = true;
  options.server.game_logging = false;
  options.server.text_logging = false;
  options.synch_timeout_ms = 100;
  options.seed = 1;
  return options;
}

// A Server running on its own thread for the lifetime of the fixture.
class RunningServer {
 public:
  explicit RunningServer(Options options) : options_(std::move(options)) {
    auto created = Server::create(options_, time_);
    if (!created) {
      ADD_FAILURE() << created.error();
      return;
    }
    server_ = std::move(*created);
    thread_ = std::thread([this] { result_ = server_->run(); });
  }
  ~RunningServer() { stop(); }

  void stop() {
    if (thread_.joinable()) {
      server_->request_stop();
      thread_.join();
    }
  }

  Server& server() { return *server_; }
  const Options& options() const { return options_; }
  const tl::expected<MatchResult, std::string>& result() const { return result_; }

 private:
  Options options_;
  clock::SteadyTimeSource time_;
  std::unique_ptr<Server> server_;
  std::thread thread_;
  tl::expected<MatchResult, std::string> result_ = tl::make_unexpected("not run");
};

// The next message that starts with `prefix`, skipping the per-cycle
// stream (sense_body, see, think, hear); of a UdpClient or a LocalClient.
template <typename AnyClient>
std::optional<std::string> receive_starting(AnyClient& client, std::string_view prefix) {
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (std::chrono::steady_clock::now() < deadline) {
    auto text = client.receive(kWait);
    if (!text) {
      return std::nullopt;
    }
    if (text->starts_with(prefix)) {
      return text;
    }
  }
  return std::nullopt;
}

TEST(ServerTest, PlayerInitGetsTheWholeSequenceFromADedicatedPort) {
  RunningServer running(test_options());
  UdpClient client(running.server().player_port());
  client.send("(init TeamA (version 19))");

  const auto init = client.receive(kWait);
  ASSERT_TRUE(init.has_value());
  EXPECT_EQ(*init, "(init l 1 before_kick_off)");
  EXPECT_NE(client.server_port(), running.server().player_port());

  auto expected_server = running.options().server;
  EXPECT_EQ(client.receive(kWait), expected_server.to_message(19));
  rcss::params::PlayerParams expected_player;
  expected_player.random_seed = 1;
  EXPECT_EQ(client.receive(kWait), expected_player.to_message(19));
  for (int id = 0; id < expected_player.player_types; ++id) {
    const auto type = client.receive(kWait);
    ASSERT_TRUE(type.has_value());
    EXPECT_TRUE(type->starts_with("(player_type (id " + std::to_string(id) + ")")) << *type;
  }
  EXPECT_EQ(client.receive(kWait), "(ok synch_see)");
  // Then the cycle stream begins.
  const auto body = client.receive(kWait);
  ASSERT_TRUE(body.has_value());
  EXPECT_TRUE(body->starts_with("(sense_body 0 ")) << *body;
}

TEST(ServerTest, SecondPlayerAndSecondTeamGetTheirSidesAndNumbers) {
  RunningServer running(test_options());
  UdpClient a1(running.server().player_port());
  UdpClient a2(running.server().player_port());
  UdpClient b1(running.server().player_port());
  UdpClient c1(running.server().player_port());
  a1.send("(init TeamA (version 19) (goalie))");
  EXPECT_EQ(a1.receive(kWait), "(init l 1 before_kick_off)");
  a2.send("(init TeamA (version 19))");
  EXPECT_EQ(a2.receive(kWait), "(init l 2 before_kick_off)");
  b1.send("(init TeamB (version 18))");
  EXPECT_EQ(b1.receive(kWait), "(init r 1 before_kick_off)");
  c1.send("(init TeamC (version 19))");
  EXPECT_EQ(c1.receive(kWait), "(error no_more_team)");
}

TEST(ServerTest, InitErrorsUseRcssserverTokens) {
  RunningServer running(test_options());
  const auto reply_to = [&](std::string_view text) {
    UdpClient client(running.server().player_port());
    client.send(text);
    return client.receive(kWait).value_or("<nothing>");
  };
  EXPECT_EQ(reply_to("(hello)"), "(error unknown_command)");
  EXPECT_EQ(reply_to("(init ThisNameIsFarTooLong (version 19))"),
            "(error illegal_teamname_or_too_long_teamname)");
  EXPECT_EQ(reply_to("(init TeamA (version))"), "(error illegal_command_form)");
  EXPECT_EQ(reply_to("(init TeamA (version 99))"),
            "(error no_more_player_or_goalie_or_illegal_client_version)");
  EXPECT_EQ(reply_to("(reconnect Nobody 3)"), "(error no_such_team_or_player)");

  UdpClient goalie(running.server().player_port());
  goalie.send("(init TeamA (version 19) (goalie))");
  EXPECT_EQ(goalie.receive(kWait), "(init l 1 before_kick_off)");
  EXPECT_EQ(reply_to("(init TeamA (version 19) (goalie))"),
            "(error no_more_player_or_goalie_or_illegal_client_version)");
}

TEST(ServerTest, TwelfthPlayerIsRefused) {
  RunningServer running(test_options());
  std::vector<std::unique_ptr<UdpClient>> players;
  for (int unum = 1; unum <= 11; ++unum) {
    players.push_back(std::make_unique<UdpClient>(running.server().player_port()));
    players.back()->send("(init TeamA (version 19))");
    EXPECT_EQ(players.back()->receive(kWait),
              "(init l " + std::to_string(unum) + " before_kick_off)");
  }
  UdpClient twelfth(running.server().player_port());
  twelfth.send("(init TeamA (version 19))");
  EXPECT_EQ(twelfth.receive(kWait),
            "(error no_more_player_or_goalie_or_illegal_client_version)");
}

TEST(ServerTest, OnlyInitAllowedOnInitPortForV8Players) {
  RunningServer running(test_options());
  UdpClient client(running.server().player_port());
  client.send("(init TeamA (version 19))");
  ASSERT_TRUE(client.receive(kWait).has_value());
  client.send_to_init_port("(dash 100)");
  EXPECT_TRUE(receive_starting(client, "(error").has_value());
}

TEST(ServerTest, MalformedCommandsAreAnsweredInBand) {
  RunningServer running(test_options());
  UdpClient client(running.server().player_port());
  client.send("(init TeamA (version 19))");
  ASSERT_TRUE(client.receive(kWait).has_value());
  client.send("(dash 100.)");
  EXPECT_EQ(receive_starting(client, "(error"), "(error illegal_command_form)");
  client.send_raw("(score)");  // no NUL: warned, still executed
  EXPECT_EQ(receive_starting(client, "(warning"), "(warning message_not_null_terminated)");
  EXPECT_EQ(receive_starting(client, "(score"), "(score 0 0 0)");
}

TEST(ServerTest, CompressionDeflatesBothWaysAfterThePlainOk) {
  RunningServer running(test_options());
  UdpClient client(running.server().player_port());
  client.send("(init TeamA (version 19))");
  ASSERT_TRUE(client.receive(kWait).has_value());
  client.send("(compression 6)");
  EXPECT_EQ(receive_starting(client, "(ok compression"), "(ok compression 6)");

  // Everything from now on is zlib, both ways.
  const auto next = client.receive_raw(kWait);
  ASSERT_TRUE(next.has_value());
  const auto inflated = net::decompress(*next);
  ASSERT_TRUE(inflated.has_value());
  EXPECT_EQ(inflated->back(), '\0');
  client.send_raw(net::compress(std::string("(score)\0", 8), 6));
  std::optional<std::string> score;
  for (int i = 0; i < 50 && !score; ++i) {
    const auto raw = client.receive_raw(kWait);
    ASSERT_TRUE(raw.has_value());
    const auto text = net::decompress(*raw);
    ASSERT_TRUE(text.has_value()) << "an uncompressed datagram";
    if (text->starts_with("(score")) {
      score = *text;
    }
  }
  EXPECT_EQ(score, std::string("(score 0 0 0)\0", 14));
}

TEST(ServerTest, RandomBytesOnEveryPortNeitherCrashNorStallTheServer) {
  auto options = test_options();
  options.server.coach_w_referee = true;
  RunningServer running(options);
  UdpClient player(running.server().player_port());
  player.send("(init TeamA (version 19))");
  ASSERT_TRUE(player.receive(kWait).has_value());
  UdpClient trainer(running.server().coach_port());
  trainer.send("(init (version 19))");
  EXPECT_EQ(receive_starting(trainer, "(init"), "(init ok)");

  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> length(0, 300);
  std::uniform_int_distribution<int> byte(0, 255);
  const auto junk = [&] {
    std::string text(static_cast<std::size_t>(length(rng)), '\0');
    for (auto& c : text) {
      c = static_cast<char>(byte(rng));
    }
    return text;
  };
  std::vector<std::unique_ptr<UdpClient>> strangers;
  for (const auto port : {running.server().player_port(), running.server().coach_port(),
                          running.server().olcoach_port()}) {
    strangers.push_back(std::make_unique<UdpClient>(port));
  }
  for (int i = 0; i < 300; ++i) {
    for (auto& stranger : strangers) {
      stranger->send_raw(junk());
    }
    if (i % 3 == 0) {
      player.send_raw(junk());  // on its dedicated port
      trainer.send_raw(junk());
    }
  }
  // Still serving: a new player connects and the connected one is answered.
  // The junk may have filled the port's receive buffer, and UDP drops what
  // does not fit, so the newcomer retries as real clients do.
  UdpClient late(running.server().player_port());
  std::optional<std::string> welcome;
  for (int attempt = 0; attempt < 10 && !welcome; ++attempt) {
    late.send("(init TeamA (version 19))");
    welcome = late.receive(milliseconds(200));
  }
  EXPECT_EQ(welcome, "(init l 2 before_kick_off)");
  // The junk's error replies may have overflowed the player's socket; a
  // (think) means the burst is over and the server moved on to a new cycle.
  ASSERT_TRUE(receive_starting(player, "(think)").has_value());
  player.send("(score)");
  EXPECT_EQ(receive_starting(player, "(score"), "(score 0 0 0)");
}

TEST(ServerTest, TrainerNeedsCoachMode) {
  RunningServer running(test_options());
  UdpClient trainer(running.server().coach_port());
  trainer.send("(init (version 19))");
  EXPECT_EQ(trainer.receive(kWait), "(error connected_offline_coach_without_coach_mode)");
}

TEST(ServerTest, TrainerDisconnectPlayerRemovesItAtOnce) {
  auto options = test_options();
  options.server.coach_w_referee = true;
  RunningServer running(options);
  UdpClient player(running.server().player_port());
  player.send("(init TeamA (version 19))");
  ASSERT_EQ(player.receive(kWait), "(init l 1 before_kick_off)");
  UdpClient trainer(running.server().coach_port());
  trainer.send("(init (version 19))");
  ASSERT_EQ(receive_starting(trainer, "(init"), "(init ok)");

  trainer.send("(disconnect_player TeamA 1)");
  EXPECT_EQ(receive_starting(trainer, "(ok disconnect"), "(ok disconnect_player TeamA 1)");
  trainer.send("(disconnect_player TeamA 1)");
  EXPECT_EQ(receive_starting(trainer, "(warning"), "(warning no_such_player)");
  trainer.send("(disconnect_player Nobody 1)");
  EXPECT_EQ(receive_starting(trainer, "(warning"), "(warning no_team_found)");

  // The slot is free of its client: nothing more is sent to the old socket
  // once what was in flight has drained.
  while (player.receive(milliseconds(300))) {
  }
  EXPECT_FALSE(player.receive(milliseconds(300)).has_value());
  running.stop();
  EXPECT_FALSE(running.server().world().player(rcss::Side::Left, 1).connected);
}

TEST(ServerTest, ByeFreesTheSlotAndReconnectTakesItBack) {
  RunningServer running(test_options());
  UdpClient player(running.server().player_port());
  player.send("(init TeamA (version 19))");
  ASSERT_EQ(player.receive(kWait), "(init l 1 before_kick_off)");
  player.send("(bye)");
  UdpClient again(running.server().player_port());
  // The bye is executed at the next step; retry until the slot is free.
  std::optional<std::string> reply;
  for (int attempt = 0; attempt < 20; ++attempt) {
    again.send_to_init_port("(reconnect TeamA 1)");
    reply = receive_starting(again, "(");
    if (reply && reply->starts_with("(reconnect")) {
      break;
    }
  }
  EXPECT_EQ(reply, "(reconnect l before_kick_off)");
}

TEST(ServerTest, MonitorGetsParametersThenAShowEveryStep) {
  RunningServer running(test_options());
  UdpClient monitor(running.server().player_port());
  monitor.send("(dispinit version 5)");
  const auto params = monitor.receive(kWait);
  ASSERT_TRUE(params.has_value());
  EXPECT_EQ(*params, running.options().server.to_message(
                         rcss::params::ServerParams::kMonitorVersion));
  const auto first = receive_starting(monitor, "(show ");
  const auto second = receive_starting(monitor, "(show ");
  ASSERT_TRUE(first.has_value() && second.has_value());
  EXPECT_TRUE(first->starts_with("(show 0 (pm 1) (tm null null 0 0)")) << *first;
}

// The time of a `(show T …)` frame.
int show_time(const std::string& show) { return std::stoi(show.substr(6)); }

TEST(ServerTest, SynchModeStepsAsSoonAsEveryPlayerIsDone) {
  auto options = test_options();
  options.server.coach_w_referee = true;
  options.synch_timeout_ms = 10000;  // a missed (done) would take 10 s
  RunningServer running(options);
  UdpClient player(running.server().player_port());
  player.send("(init TeamA (version 19))");
  ASSERT_TRUE(player.receive(kWait).has_value());
  UdpClient trainer(running.server().coach_port());
  trainer.send("(init (version 19))");
  ASSERT_EQ(receive_starting(trainer, "(init"), "(init ok)");
  trainer.send("(start)");
  ASSERT_EQ(receive_starting(trainer, "(ok start"), "(ok start)");

  // Answer 30 (think)s; each must come right after the last (done).
  const auto start = std::chrono::steady_clock::now();
  int last_time = -1;
  for (int i = 0; i < 30; ++i) {
    const auto body = receive_starting(player, "(sense_body ");
    ASSERT_TRUE(body.has_value());
    last_time = std::stoi(body->substr(12));
    ASSERT_TRUE(receive_starting(player, "(think)").has_value());
    player.send("(turn 10)(done)");
  }
  EXPECT_GE(last_time, 28);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(ServerTest, ALocalTransportPlayerPlaysBesideAUdpPlayerWithTheSameTexts) {
  auto options = test_options();
  options.server.coach_w_referee = true;
  options.synch_timeout_ms = 10000;  // a (done) lost on either transport would take 10 s
  options.local_sockets = true;
  RunningServer running(options);
  UdpClient trainer(running.server().coach_port());
  trainer.send("(init (version 19))");
  ASSERT_EQ(receive_starting(trainer, "(init"), "(init ok)");
  UdpClient udp(running.server().player_port());
  udp.send("(init TeamA (version 19))");
  EXPECT_EQ(udp.receive(kWait), "(init l 1 before_kick_off)");
  LocalClient local(running.server().player_port());
  ASSERT_TRUE(local.send("(init TeamA (version 19))"));
  EXPECT_EQ(local.receive(kWait), "(init l 2 before_kick_off)");
  // Answered from a socket of its own, as a UDP client is from a port.
  EXPECT_TRUE(local.has_dedicated_server());
  // The parameter messages are the same bytes on both transports.
  for (int i = 0; i < 3; ++i) {
    const auto over_udp = udp.receive(kWait);
    ASSERT_TRUE(over_udp.has_value());
    EXPECT_EQ(local.receive(kWait), over_udp);
  }

  // The think round under way waits for both players' (done) before the
  // trainer's (start) is read.
  trainer.send("(start)");
  ASSERT_TRUE(receive_starting(udp, "(think)").has_value());
  ASSERT_TRUE(receive_starting(local, "(think)").has_value());
  udp.send("(done)");
  local.send("(done)");
  ASSERT_EQ(receive_starting(trainer, "(ok start"), "(ok start)");
  // Each cycle steps once both players sent (done), whichever transport.
  for (int i = 0; i < 10; ++i) {
    const auto udp_body = receive_starting(udp, "(sense_body ");
    const auto local_body = receive_starting(local, "(sense_body ");
    ASSERT_TRUE(udp_body.has_value() && local_body.has_value());
    EXPECT_EQ(udp_body->substr(0, udp_body->find(' ', 12)),
              local_body->substr(0, local_body->find(' ', 12)));
    ASSERT_TRUE(receive_starting(udp, "(think)").has_value());
    ASSERT_TRUE(receive_starting(local, "(think)").has_value());
    udp.send("(turn 10)(done)");
    local.send("(dash 50)(done)");
  }
  // The local player's dashes moved it: its commands arrived and ran.
  const auto later = receive_starting(local, "(sense_body ");
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(later->find("(speed 0 0)"), std::string::npos) << *later;
}

TEST(ServerTest, LocalSocketsOffLeavesTheLocalNameUnbound) {
  RunningServer running(test_options());
  LocalClient local(running.server().player_port());
  // Nobody is bound at hamr-rcss:<port>: the kernel refuses at once.
  EXPECT_FALSE(local.send("(init TeamA (version 19))"));
}

TEST(ServerTest, SilentPlayerCostsOneTimeoutNotOnePerCycle) {
  auto options = test_options();
  options.server.coach_w_referee = true;
  options.synch_timeout_ms = 300;
  RunningServer running(options);
  UdpClient silent(running.server().player_port());
  silent.send("(init TeamA (version 19))");
  ASSERT_TRUE(silent.receive(kWait).has_value());
  UdpClient monitor(running.server().player_port());
  monitor.send("(dispinit version 5)");
  ASSERT_TRUE(monitor.receive(kWait).has_value());
  UdpClient trainer(running.server().coach_port());
  trainer.send("(init (version 19))");
  ASSERT_EQ(receive_starting(trainer, "(init"), "(init ok)");
  trainer.send("(start)");
  ASSERT_EQ(receive_starting(trainer, "(ok start"), "(ok start)");

  // 40 cycles waiting 300 ms each would take 12 s.
  const auto start = std::chrono::steady_clock::now();
  int time = 0;
  while (time < 40) {
    const auto show = receive_starting(monitor, "(show ");
    ASSERT_TRUE(show.has_value());
    time = show_time(*show);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(4));
}

TEST(ServerTest, RealTimeModeStepsOnTheClock) {
  auto options = test_options();
  options.server.synch_mode = false;
  options.server.coach_w_referee = true;
  options.server.simulator_step = 20;  // 50 cycles a second
  RunningServer running(options);
  UdpClient monitor(running.server().player_port());
  monitor.send("(dispinit version 5)");
  ASSERT_TRUE(monitor.receive(kWait).has_value());
  UdpClient trainer(running.server().coach_port());
  trainer.send("(init (version 19))");
  ASSERT_EQ(receive_starting(trainer, "(init"), "(init ok)");
  trainer.send("(start)");
  ASSERT_EQ(receive_starting(trainer, "(ok start"), "(ok start)");

  const auto first = receive_starting(monitor, "(show ");
  ASSERT_TRUE(first.has_value());
  const auto start = std::chrono::steady_clock::now();
  int time = show_time(*first);
  const int target = time + 10;
  while (time < target) {
    const auto show = receive_starting(monitor, "(show ");
    ASSERT_TRUE(show.has_value());
    time = show_time(*show);
  }
  // Ten 20 ms cycles: not faster than the clock allows (one cycle of
  // slack for the first frame's phase), and not stalled.
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_GE(elapsed, milliseconds(9 * 20));
  EXPECT_LT(elapsed, milliseconds(2000));
}

TEST(ServerTest, OnlineCoachInitNeedsItsTeam) {
  RunningServer running(test_options());
  UdpClient early(running.server().olcoach_port());
  early.send("(init TeamA (version 19))");
  EXPECT_EQ(early.receive(kWait), "(error no_such_team)");

  UdpClient player(running.server().player_port());
  player.send("(init TeamA (version 19))");
  ASSERT_TRUE(player.receive(kWait).has_value());
  UdpClient coach(running.server().olcoach_port());
  coach.send("(init TeamA (version 19))");
  EXPECT_EQ(coach.receive(kWait), "(init l ok)");
  EXPECT_EQ(coach.receive(kWait), running.options().server.to_message(19));
  EXPECT_NE(coach.server_port(), running.server().olcoach_port());
  UdpClient second(running.server().olcoach_port());
  second.send("(init TeamA (version 19))");
  EXPECT_EQ(second.receive(kWait), "(error already_have_coach)");
}

TEST(ServerTest, OnlineCoachNamesTheGoalieBeforeKickOff) {
  RunningServer running(test_options());
  UdpClient player(running.server().player_port());
  player.send("(init TeamA (version 19))");
  ASSERT_EQ(player.receive(kWait), "(init l 1 before_kick_off)");
  UdpClient coach(running.server().olcoach_port());
  coach.send("(init TeamA (version 19))");
  ASSERT_EQ(coach.receive(kWait), "(init l ok)");

  coach.send("(change_player_type 9 goalie)");
  EXPECT_EQ(receive_starting(coach, "(warning"), "(warning no_such_player)");
  coach.send("(change_player_type 1 goalie)");
  EXPECT_EQ(receive_starting(coach, "(ok change_player_type"), "(ok change_player_type 1 goalie)");
  EXPECT_EQ(receive_starting(player, "(change_player_type"), "(change_player_type l 1 goalie)");
  coach.send("(change_player_type 1 goalie)");
  EXPECT_EQ(receive_starting(coach, "(error"), "(error goalie_already_exists)");
}

TEST(ServerTest, ExpectedPlayersHoldEachStepForTheNextJoinThenKickOffAfterTheWait) {
  // hamr::expected_players (docs/simulator.md): step S at TIME 0 waits for
  // min(S, N) players, and kick_off_wait counts from the step the N-th
  // joined before. Without it the server steps every 50 ms while players
  // are missing and never kicks off with fewer than 22.
  Options options = test_options();
  options.expected_players = 2;
  options.server.auto_mode = true;
  options.server.kick_off_wait = 3;
  RunningServer running(options);
  UdpClient a(running.server().player_port());
  a.send("(init TeamA (version 19))");
  ASSERT_TRUE(receive_starting(a, "(think)"));  // after step 1, A's
  a.send("(done)");
  // Step 2 waits for the second player however long it takes: no think.
  bool stepped = false;
  const auto quiet_until = std::chrono::steady_clock::now() + milliseconds(300);
  while (std::chrono::steady_clock::now() < quiet_until) {
    if (const auto text = a.receive(milliseconds(50))) {
      stepped = stepped || text->starts_with("(think)");
    }
  }
  EXPECT_FALSE(stepped) << "a TIME-0 step passed before the second player joined";
  UdpClient b(running.server().player_port());
  b.send("(init TeamB (version 19))");
  ASSERT_TRUE(receive_starting(b, "(init r 1 before_kick_off)"));
  // Steps 2, 3 and 4 count the wait down; the kick-off comes with step 4's
  // messages, after A's thinks of steps 2 and 3. B never answers: after one
  // synch timeout it is not waited for.
  int thinks = 0;
  bool kicked_off = false;
  while (!kicked_off) {
    const auto text = a.receive(kWait);
    ASSERT_TRUE(text) << "no kick-off after " << thinks << " thinks";
    if (text->find("referee kick_off_l") != std::string::npos) {
      kicked_off = true;
    } else if (text->starts_with("(think)")) {
      ++thinks;
      a.send("(done)");
    }
  }
  EXPECT_EQ(thinks, 2);
}

TEST(ServerTest, RequestStopEndsRunWithTheResult) {
  RunningServer running(test_options());
  UdpClient player(running.server().player_port());
  player.send("(init TeamA (version 19))");
  ASSERT_TRUE(player.receive(kWait).has_value());
  running.stop();
  ASSERT_TRUE(running.result().has_value()) << running.result().error();
  EXPECT_EQ(running.result()->teams[0].name, "TeamA");
  EXPECT_EQ(running.result()->teams[1].name, "");
  EXPECT_EQ(running.result()->seed, 1U);
}

}  // namespace
}  // namespace hamr::sim::match
