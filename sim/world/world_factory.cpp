#include "sim/world/world_factory.hpp"

#include <utility>

#include "sim/world/field.hpp"

namespace hamr::sim::world {

World make_world(const rcss::params::ServerParams& params,
                 std::vector<rcss::params::PlayerType> types, std::uint32_t seed) {
  World world;
  world.params = params;
  if (types.empty()) {
    types.push_back(rcss::params::PlayerType::from_defaults(params));
  }
  world.player_types = std::move(types);
  world.rng.seed(seed);
  for (const rcss::Side side : {rcss::Side::Left, rcss::Side::Right}) {
    for (int unum = 1; unum <= 11; ++unum) {
      Player& player = world.player(side, unum);
      player.side = side;
      player.unum = unum;
      reset_player_state(world, player);
      player.pos = off_pitch_position(rcss::sign(side), unum);
    }
  }
  return world;
}

Player& connect_player(World& world, rcss::Side side, int unum, bool goalie, int version) {
  Player& player = world.player(side, unum);
  player.connected = true;
  player.goalie = goalie;
  player.version = version;
  reset_player_state(world, player);
  player.pos = off_pitch_position(rcss::sign(side), unum);
  player.state = state_bits::kEnabled | (goalie ? state_bits::kGoalie : 0U);
  return player;
}

void disconnect_player(World& world, rcss::Side side, int unum) {
  Player& player = world.player(side, unum);
  if (world.ball_holder == World::index_of(side, unum)) {
    world.ball_holder.reset();
  }
  player.connected = false;
  player.goalie = false;
  player.pos = off_pitch_position(rcss::sign(side), unum);
  player.vel.setZero();
  player.accel.setZero();
  player.legs = {};
  player.state &= state_bits::kYellowCard | state_bits::kRedCard;
}

void reset_player_state(const World& world, Player& player) {
  const rcss::params::ServerParams& params = world.params;
  player.vel.setZero();
  player.accel.setZero();
  player.body = 0.0;
  player.pending_body = 0.0;
  player.neck = 0.0;
  player.stamina = params.stamina_max;
  player.recovery = params.recover_init;
  player.effort = params.effort_init;
  player.capacity = params.stamina_capacity;
  if (player.type >= 0 && static_cast<std::size_t>(player.type) < world.player_types.size()) {
    player.effort = world.type_of(player).effort_max;
  }
  player.legs = {};
  player.body_command_done = false;
  player.turn_neck_done = false;
  player.dashed_this_cycle = false;
  player.dashed_last_cycle = false;
  player.view_width = ViewWidth::Normal;
  player.view_quality = ViewQuality::High;
  player.synch_see = false;
  player.gaussian_see = false;
  player.focus_dist = 0.0;
  player.focus_dir = 0.0;
  player.arm_target.reset();
  player.arm_movable_cycles = 0;
  player.arm_expires_cycles = 0;
  player.attention_side.reset();
  player.attention_unum = 0;
  player.tackle_cycles = 0;
  player.tackle_this_cycle = false;
  player.foul_charged_cycles = 0;
  player.card = Card::None;
  player.sent_off = false;
  player.kicked_last_cycle = false;
  player.catch_ban_cycles = 0;
  player.goalie_moves = 0;
  player.state = 0;
  player.collided_ball = false;
  player.collided_player = false;
  player.collided_post = false;
  player.hear_capacity_team = params.hear_max;
  player.hear_capacity_opponent = params.hear_max;
}

void fully_recover(const World& world, Player& player) {
  player.stamina = world.params.stamina_max;
  player.recovery = 1.0;
  player.effort = world.type_of(player).effort_max;
  player.capacity = world.params.stamina_capacity;
  player.hear_capacity_team = world.params.hear_max;
  player.hear_capacity_opponent = world.params.hear_max;
}

}  // namespace hamr::sim::world
