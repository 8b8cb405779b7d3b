#include "server/match/frame.hpp"

#include <gtest/gtest.h>

namespace hamr::server::match {
namespace {

TEST(FrameTest, RendersTheContractFrameObject) {
  Frame frame;
  frame.cycle = 123;
  frame.play_mode = rcss::PlayMode::PlayOn;
  frame.left_score = 1;
  frame.ball_x = 1.25;
  frame.ball_y = -3.5;
  frame.ball_vx = 0.5;
  frame.players.push_back({rcss::Side::Left, 1, -50.0, 0.0, 0.0, 0.0, true, 8000.0});
  frame.players.push_back({rcss::Side::Right, 3, 10.0, -2.0, 180.0, -20.0, false, std::nullopt});
  EXPECT_EQ(frame_to_json(frame, 7).dump(),
            R"({"ball":{"vx":0.5,"vy":0.0,"x":1.25,"y":-3.5},"cycle":123,"match":7,)"
            R"("play_mode":"play_on","players":[{"body":0.0,"goalie":true,"neck":0.0,)"
            R"("side":"left","stamina":8000.0,"unum":1,"x":-50.0,"y":0.0},{"body":180.0,)"
            R"("goalie":false,"neck":-20.0,"side":"right","stamina":null,"unum":3,"x":10.0,)"
            R"("y":-2.0}],"score":{"left":1,"right":0},"type":"frame"})");
}

}  // namespace
}  // namespace hamr::server::match
