#include "sim/sensors/audio.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::sensors {
namespace {

using testing::join;
using testing::make_test_world;

// Records what Audio sends, one "to: message" line per delivery.
class RecordingSink : public AudioSink {
 public:
  void to_player(int slot, std::string_view message) override {
    lines.push_back("p" + std::to_string(slot) + ": " + std::string(message));
  }
  void to_trainer(std::string_view message) override {
    lines.push_back("trainer: " + std::string(message));
  }
  void to_online_coach(rcss::Side side, std::string_view message) override {
    lines.push_back(std::string("coach_") + rcss::side_char(side) + ": " + std::string(message));
  }
  std::vector<std::string> lines;
};

class AudioTest : public ::testing::Test {
 protected:
  AudioTest() : w(make_test_world(42)), audio(w.params) {
    join(w, rcss::Side::Left, 1, {0.0, 0.0});    // slot 0, the listener
    join(w, rcss::Side::Left, 2, {0.0, 10.0});   // slot 1, 90° from the listener's body
    join(w, rcss::Side::Left, 3, {-10.0, 0.0});  // slot 2, 180°
    join(w, rcss::Side::Right, 1, {10.0, 0.0});  // slot 11, 0°
  }

  // What slot 0 hears at the next cycle.
  std::vector<std::string> heard_by_listener() {
    ++w.time;
    sink.lines.clear();
    audio.new_cycle(w, w.rng, sink);
    std::vector<std::string> mine;
    for (const std::string& line : sink.lines) {
      if (line.rfind("p0: ", 0) == 0) {
        mine.push_back(line.substr(4));
      }
    }
    return mine;
  }

  world::World w;
  Audio audio;
  RecordingSink sink;
  CoachListeners coaches;
};

TEST_F(AudioTest, DeliversSaysAtTheNextCycleWithTheNewTime) {
  w.time = 4;
  audio.player_say(w, w.player(rcss::Side::Left, 1), "mine", coaches, sink);
  audio.player_say(w, w.player(rcss::Side::Right, 1), "theirs", coaches, sink);
  EXPECT_TRUE(sink.lines.empty());
  EXPECT_EQ(heard_by_listener(),
            (std::vector<std::string>{"(hear 5 self \"mine\")", "(hear 5 0 opp \"theirs\")"}));
  EXPECT_TRUE(heard_by_listener().empty());
}

TEST_F(AudioTest, TeammateDirectionIsRelativeToTheBodyAndTruncated) {
  world::Player& listener = w.player(rcss::Side::Left, 1);
  listener.body = rcss::geometry::deg_to_rad(30.7);  // speaker at 90° − 30.7° = 59.3°
  listener.neck = rcss::geometry::deg_to_rad(50.0);  // the neck does not matter
  audio.player_say(w, w.player(rcss::Side::Left, 2), "hi", coaches, sink);
  EXPECT_EQ(heard_by_listener(), (std::vector<std::string>{"(hear 1 59 our 2 \"hi\")"}));
}

TEST_F(AudioTest, SpeakersBeyondTheCutDistanceAreNotHeard) {
  w.player(rcss::Side::Right, 1).pos = {50.01, 0.0};
  audio.player_say(w, w.player(rcss::Side::Right, 1), "far", coaches, sink);
  EXPECT_TRUE(heard_by_listener().empty());
  w.player(rcss::Side::Right, 1).pos = {50.0, 0.0};
  audio.player_say(w, w.player(rcss::Side::Right, 1), "edge", coaches, sink);
  EXPECT_EQ(heard_by_listener(), (std::vector<std::string>{"(hear 2 0 opp \"edge\")"}));
}

TEST_F(AudioTest, CapacityAllowsOneTeammatePerCycleAndPartialFormsWhenAsked) {
  audio.player_say(w, w.player(rcss::Side::Left, 2), "two", coaches, sink);
  audio.player_say(w, w.player(rcss::Side::Left, 3), "three", coaches, sink);
  std::vector<std::string> heard = heard_by_listener();
  ASSERT_EQ(heard.size(), 1U);
  EXPECT_TRUE(heard[0] == "(hear 1 90 our 2 \"two\")" || heard[0] == "(hear 1 180 our 3 \"three\")")
      << heard[0];

  audio.set_ear(0, true, rcss::Side::Left, false, true);  // (ear on our partial)
  audio.player_say(w, w.player(rcss::Side::Left, 2), "two", coaches, sink);
  audio.player_say(w, w.player(rcss::Side::Left, 3), "three", coaches, sink);
  heard = heard_by_listener();
  ASSERT_EQ(heard.size(), 2U);
  EXPECT_TRUE((heard[0] == "(hear 2 90 our 2 \"two\")" && heard[1] == "(hear 2 our 3)") ||
              (heard[0] == "(hear 2 180 our 3 \"three\")" && heard[1] == "(hear 2 our 2)"))
      << heard[0] << " / " << heard[1];
}

TEST_F(AudioTest, PicksMessagesInRandomOrder) {
  int two_first = 0;
  for (int i = 0; i < 200; ++i) {
    audio.player_say(w, w.player(rcss::Side::Left, 2), "two", coaches, sink);
    audio.player_say(w, w.player(rcss::Side::Left, 3), "three", coaches, sink);
    const std::vector<std::string> heard = heard_by_listener();
    ASSERT_EQ(heard.size(), 1U);
    two_first += heard[0].find("our 2") != std::string::npos ? 1 : 0;
  }
  EXPECT_GT(two_first, 70);
  EXPECT_LT(two_first, 130);
}

TEST_F(AudioTest, AttentionTargetIsHeardFirst) {
  world::Player& listener = w.player(rcss::Side::Left, 1);
  listener.attention_side = rcss::Side::Left;
  listener.attention_unum = 3;
  for (int i = 0; i < 20; ++i) {
    audio.player_say(w, w.player(rcss::Side::Left, 2), "two", coaches, sink);
    audio.player_say(w, w.player(rcss::Side::Left, 3), "three", coaches, sink);
    const std::vector<std::string> heard = heard_by_listener();
    ASSERT_EQ(heard.size(), 1U);
    EXPECT_NE(heard[0].find("our 3 \"three\""), std::string::npos) << heard[0];
  }
}

TEST_F(AudioTest, LargerHearMaxLetsMoreThrough) {
  w.params.hear_max = 2;
  w.params.hear_inc = 2;
  audio.player_say(w, w.player(rcss::Side::Left, 2), "two", coaches, sink);
  audio.player_say(w, w.player(rcss::Side::Left, 3), "three", coaches, sink);
  EXPECT_EQ(heard_by_listener().size(), 2U);
}

TEST_F(AudioTest, EarOffSilencesATeam) {
  audio.set_ear(0, false, rcss::Side::Right, true, true);
  audio.player_say(w, w.player(rcss::Side::Right, 1), "x", coaches, sink);
  EXPECT_TRUE(heard_by_listener().empty());
}

TEST_F(AudioTest, OldClientsHearAtOnceInTheirFormat) {
  w.time = 7;
  w.player(rcss::Side::Left, 1).version = 7;
  audio.player_say(w, w.player(rcss::Side::Right, 1), "old", coaches, sink);
  ASSERT_EQ(sink.lines.size(), 0U + 1U);
  EXPECT_EQ(sink.lines[0], "p0: (hear 7 0 \"old\")");
}

TEST_F(AudioTest, RefereeTrainerAndCoachesHearTheirForms) {
  coaches.trainer_connected = true;
  coaches.trainer_ear = true;
  coaches.trainer_version = 19;
  coaches.online_coach_connected = {true, false};
  coaches.online_coach_version = {19, 5};
  w.params.coach_w_referee = true;
  w.time = 12;

  audio.referee_say(w, "kick_off_l", coaches, sink);
  EXPECT_EQ(sink.lines[0], "p0: (hear 12 referee kick_off_l)");
  EXPECT_EQ(sink.lines[4], "coach_l: (hear 12 referee kick_off_l)");
  EXPECT_EQ(sink.lines[5], "trainer: (hear referee 12 kick_off_l)");
  EXPECT_EQ(sink.lines.size(), 6U);

  sink.lines.clear();
  audio.player_say(w, w.player(rcss::Side::Right, 1), "msg", coaches, sink);
  EXPECT_EQ(sink.lines, (std::vector<std::string>{"trainer: (hear 12 (p \"TeamB\" 1) \"msg\")",
                                                  "coach_l: (hear 12 (p \"TeamB\" 1) \"msg\")"}));

  sink.lines.clear();
  audio.trainer_say(w, "go", coaches, sink);
  EXPECT_EQ(sink.lines, (std::vector<std::string>{"trainer: (hear 12 referee \"go\")",
                                                  "coach_l: (hear 12 referee go)"}));
  EXPECT_EQ(heard_by_listener(), (std::vector<std::string>{"(hear 13 coach \"go\")",
                                                           "(hear 13 0 opp \"msg\")"}));
}

TEST_F(AudioTest, OnlineCoachClangReachesItsOwnTeamOrIsUnsupported) {
  audio.set_clang_range(0, 7, 9);
  w.time = 30;
  audio.online_coach_say(w, rcss::Side::Left, "(freeform \"hi all\")", 8, coaches, sink);
  EXPECT_EQ(sink.lines,
            (std::vector<std::string>{"p0: (hear 30 online_coach_left (freeform \"hi all\"))",
                                      "p1: (hear 30 online_coach_left (unsupported_clang))",
                                      "p2: (hear 30 online_coach_left (unsupported_clang))"}));
}

}  // namespace
}  // namespace hamr::sim::sensors
