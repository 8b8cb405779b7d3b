#include "server/match/frame.hpp"

namespace hamr::server::match {

nlohmann::json frame_to_json(const Frame& frame, long long match_id) {
  nlohmann::json players = nlohmann::json::array();
  for (const FramePlayer& p : frame.players) {
    players.push_back({{"side", p.side == rcss::Side::Left ? "left" : "right"},
                       {"unum", p.unum},
                       {"x", p.x},
                       {"y", p.y},
                       {"body", p.body},
                       {"neck", p.neck},
                       {"goalie", p.goalie},
                       {"stamina", p.stamina ? nlohmann::json(*p.stamina) : nlohmann::json()}});
  }
  return {{"type", "frame"},
          {"match", match_id},
          {"cycle", frame.cycle},
          {"play_mode", std::string(rcss::to_string(frame.play_mode))},
          {"score", {{"left", frame.left_score}, {"right", frame.right_score}}},
          {"ball", {{"x", frame.ball_x}, {"y", frame.ball_y}, {"vx", frame.ball_vx}, {"vy", frame.ball_vy}}},
          {"players", std::move(players)}};
}

}  // namespace hamr::server::match
