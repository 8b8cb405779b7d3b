#include "sim/physics/simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "sim/physics/model.hpp"
#include "sim/physics/random_draws.hpp"
#include "sim/physics/stamina.hpp"
#include "sim/world/field.hpp"
#include "sim/world/world_factory.hpp"

namespace hamr::sim::physics {

using model::kDegToRad;
using model::kPi;

namespace {

constexpr double kEpsilon = 1.0e-10;
constexpr std::size_t kBallIndex = 22;
constexpr int kMaxCollisionPasses = 10;


// The goal post nearest to `pos`, as its centre.
Eigen::Vector2d nearest_post(const rcss::params::ServerParams& params, const Eigen::Vector2d& pos) {
  const double x = world::kPitchHalfLength - world::kGoalPostRadius;
  const double y = params.goal_width * 0.5 + world::kGoalPostRadius;
  return {pos.x() > 0.0 ? x : -x, pos.y() > 0.0 ? y : -y};
}

// Accumulated collision positions of one object during one pass.
struct CollisionSum {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  bool collided = false;

  void add(const Eigen::Vector2d& pos) {
    sum += pos;
    ++count;
    collided = true;
  }
};

// Positions of two overlapping objects moved apart symmetrically to the
// contact distance (rcssserver Stadium::calcCollisionPos).
std::pair<Eigen::Vector2d, Eigen::Vector2d> separate(std::mt19937& rng, const Eigen::Vector2d& a,
                                                     double a_size, const Eigen::Vector2d& b,
                                                     double b_size) {
  const Eigen::Vector2d mid = (a + b) / 2.0;
  Eigen::Vector2d mid2a = a - mid;
  Eigen::Vector2d mid2b = b - mid;
  const double half = (a_size + b_size) / 2.0 + kEpsilon;
  if (a == b || (mid2a.norm() < kEpsilon && mid2b.norm() < kEpsilon)) {
    const double angle = uniform(rng, -kPi, kPi);
    mid2a = model::polar(half, angle);
    mid2b = -mid2a;
  } else {
    mid2a = mid2a.normalized() * half;
    mid2b = mid2b.normalized() * half;
  }
  Eigen::Vector2d apos = mid + mid2a;
  Eigen::Vector2d bpos = mid + mid2b;
  const double contact2 = (a_size + b_size) * (a_size + b_size);
  for (int i = 0; i < 10 && (apos - bpos).squaredNorm() < contact2; ++i) {
    mid2a *= 1.0001;
    mid2b *= 1.0001;
    apos = mid + mid2a;
    bpos = mid + mid2b;
  }
  return {apos, bpos};
}

}  // namespace

Simulator::Simulator(world::World& world, referee::RefereeListener& listener)
    : world_(world), referee_(world, listener) {}

bool Simulator::is_active(const world::Player& player) const {
  return player.connected && !player.sent_off;
}

void Simulator::apply_dash(world::Player& player) {
  world::LegDash& left = player.legs[0];
  world::LegDash& right = player.legs[1];
  if (!left.pending && !right.pending) {
    return;
  }
  ++player.counts.dash;
  const rcss::params::ServerParams& p = world_.params;
  const rcss::params::PlayerType& type = world_.type_of(player);
  const auto wanted = [](const world::LegDash& leg) {
    if (!leg.pending) return 0.0;
    return leg.power < 0.0 ? -leg.power : leg.power * 0.5;
  };
  double left_cost = wanted(left);
  double right_cost = wanted(right);
  const double total_wanted = left_cost + right_cost;
  if (total_wanted < 1.0e-5) {
    return;
  }
  const double total = std::min(total_wanted, player.stamina + type.extra_stamina);
  left_cost = total * left_cost / total_wanted;
  right_cost = total * right_cost / total_wanted;

  const auto leg_accel = [&](const world::LegDash& leg, double consumed) -> Eigen::Vector2d {
    if (!leg.pending) {
      return Eigen::Vector2d::Zero();
    }
    const double power = model::clamp_dash_power(p, leg.power < 0.0 ? -consumed : consumed * 2.0);
    double magnitude =
        std::fabs(player.effort * power * model::dash_direction_rate(p, leg.direction) *
                  type.dash_power_rate);
    if (player.pos.y() < 0.0) {
      magnitude /= player.side == rcss::Side::Left ? p.slowness_on_top_for_left_team
                                                   : p.slowness_on_top_for_right_team;
    }
    Eigen::Vector2d accel =
        model::polar(magnitude, model::normalize_angle(player.body + leg.direction * kDegToRad));
    return power < 0.0 ? Eigen::Vector2d(-accel) : accel;
  };
  const Eigen::Vector2d vel_l = player.vel + leg_accel(left, left_cost);
  const Eigen::Vector2d vel_r = player.vel + leg_accel(right, right_cost);
  const Eigen::Vector2d body_unit = model::polar(1.0, player.body);
  player.accel += (vel_l + vel_r) / 2.0 - player.vel;
  // rcssserver tests the left leg twice: a right-only dash never rotates.
  if (left.pending) {
    const double omega = (vel_l.dot(body_unit) - vel_r.dot(body_unit)) / (type.player_size * 2.0);
    player.pending_body = model::normalize_angle(
        player.body + (1.0 + uniform(world_.rng, -p.player_rand, p.player_rand)) * omega);
  }
  player.stamina = std::max(0.0, player.stamina - total);
}

void Simulator::open_cycle() {
  if (!cycle_open_) {
    finish_cycle();
  }
}

void Simulator::step() {
  open_cycle();
  for (world::Player& player : world_.players) {
    if (!player.connected) {
      continue;
    }
    apply_dash(player);
    player.legs = {};
    if (player.tackle_cycles > 0) --player.tackle_cycles;
    if (player.foul_charged_cycles > 0) --player.foul_charged_cycles;
    player.body_command_done = player.tackle_cycles > 0 || player.foul_charged_cycles > 0;
    player.turn_neck_done = false;
    player.dashed_last_cycle = player.dashed_this_cycle;
    player.dashed_this_cycle = false;
    player.tackle_this_cycle = false;
    player.collided_ball = false;
    player.collided_player = false;
    player.collided_post = false;
    if (player.arm_movable_cycles > 0) --player.arm_movable_cycles;
    if (player.arm_expires_cycles > 0 && --player.arm_expires_cycles == 0) {
      player.arm_target.reset();
    }
  }

  const rcss::PlayMode mode = world_.play_mode;
  if (mode == rcss::PlayMode::BeforeKickOff) {
    for (world::Player& player : world_.players) {
      player.body = player.pending_body;
      player.vel.setZero();
      player.accel.setZero();
    }
    ++world_.stoppage_time;
    referee_.analyse();
  } else if (rcss::is_stoppage(mode)) {
    world_.ball_holder.reset();
    move_objects();
    ++world_.stoppage_time;
    referee_.analyse();
    if (world_.play_mode != mode) {
      ++world_.time;
      world_.stoppage_time = 0;
    }
  } else if (mode == rcss::PlayMode::TimeOver) {
    ++world_.stoppage_time;
  } else {
    move_objects();
    ++world_.time;
    world_.stoppage_time = 0;
    referee_.analyse();
  }

  const rcss::params::ServerParams& p = world_.params;
  for (world::Player& player : world_.players) {
    if (!is_active(player)) {
      continue;
    }
    update_stamina(p, world_.type_of(player), player);
    player.hear_capacity_team = std::min(p.hear_max, player.hear_capacity_team + p.hear_inc);
    player.hear_capacity_opponent =
        std::min(p.hear_max, player.hear_capacity_opponent + p.hear_inc);
    if (player.catch_ban_cycles > 0) --player.catch_ban_cycles;
  }
  cycle_open_ = false;
}

void Simulator::finish_cycle() {
  cycle_open_ = true;
  for (world::Player& player : world_.players) {
    unsigned keep = ~world::state_bits::kPerCycle;
    if (player.tackle_cycles > 0) {
      keep |= world::state_bits::kTackle | world::state_bits::kTackleFault;
    }
    player.state &= keep;
    if (player.foul_charged_cycles > 0) {
      player.state |= world::state_bits::kFoulCharged;
    } else {
      player.state &= ~world::state_bits::kFoulCharged;
    }
    player.kicked_last_cycle = false;
  }
}

void Simulator::move_object(Eigen::Vector2d& pos, Eigen::Vector2d& vel, Eigen::Vector2d& accel,
                            double size, double accel_max, double speed_max, double rand,
                            double decay, bool* hit_post) {
  if (accel.x() != 0.0 || accel.y() != 0.0) {
    const double a = accel.norm();
    if (a > accel_max) {
      accel *= accel_max / a;
    }
    vel += accel;
    const double v = vel.norm();
    if (v > speed_max) {
      vel *= speed_max / v;
    }
  }
  const double noise = uniform(world_.rng, 0.0, rand * vel.norm());
  vel += model::polar(noise, uniform(world_.rng, -kPi, kPi));

  // Goal posts (circles enlarged by the object's size): an object starting
  // inside one is pushed out; a path that enters one stops at the contact
  // point, and the rest of the path and the velocity are mirrored at the
  // contact normal.
  const double radius = world::kGoalPostRadius + size;
  const Eigen::Vector2d start_post = nearest_post(world_.params, pos);
  if ((pos - start_post).norm() < radius) {
    Eigen::Vector2d out = pos - start_post;
    if (out.norm() < kEpsilon) out = model::polar(1.0, uniform(world_.rng, -kPi, kPi));
    const Eigen::Vector2d normal = out.normalized();
    pos = start_post + normal * radius * 1.01;
    if (vel.dot(normal) < 0.0) vel -= 2.0 * vel.dot(normal) * normal;
    if (hit_post != nullptr) *hit_post = true;
  }
  const Eigen::Vector2d path = vel;
  const Eigen::Vector2d post = nearest_post(world_.params, pos + path);
  const Eigen::Vector2d from_post = pos - post;
  const double a = path.squaredNorm();
  const double b = 2.0 * from_post.dot(path);
  const double c = from_post.squaredNorm() - radius * radius;
  const double disc = b * b - 4.0 * a * c;
  double t = -1.0;
  if (a > kEpsilon && disc >= 0.0) {
    t = (-b - std::sqrt(disc)) / (2.0 * a);
  }
  if (t >= 0.0 && t <= 1.0) {
    const Eigen::Vector2d contact = pos + t * path;
    const Eigen::Vector2d normal = (contact - post).normalized();
    Eigen::Vector2d rest = (1.0 - t) * path;
    rest -= 2.0 * rest.dot(normal) * normal;
    vel -= 2.0 * vel.dot(normal) * normal;
    pos = contact + normal * 1.0e-6 + rest;
    if (hit_post != nullptr) *hit_post = true;
  } else {
    pos += path;
  }
  vel *= decay;
  accel.setZero();
}

void Simulator::move_objects() {
  const rcss::params::ServerParams& p = world_.params;
  std::array<std::size_t, 23> order{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < world_.players.size(); ++i) {
    if (is_active(world_.players[i])) {
      order[n++] = i;
    }
  }
  order[n++] = kBallIndex;
  std::shuffle(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), world_.rng);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t index = order[k];
    if (index == kBallIndex) {
      world::Ball& ball = world_.ball;
      move_object(ball.pos, ball.vel, ball.accel, p.ball_size, p.ball_accel_max, p.ball_speed_max,
                  p.ball_rand, p.ball_decay, nullptr);
      continue;
    }
    world::Player& player = world_.players[index];
    const rcss::params::PlayerType& type = world_.type_of(player);
    player.body = player.pending_body;
    bool hit_post = false;
    move_object(player.pos, player.vel, player.accel, type.player_size, p.player_accel_max,
                type.player_speed_max, p.player_rand, type.player_decay, &hit_post);
    if (hit_post) {
      player.collided_post = true;
      player.state |= world::state_bits::kPostCollide;
    }
  }
  resolve_collisions();
  if (world_.ball_holder) {
    const world::Player& goalie = world_.players[*world_.ball_holder];
    world_.ball.pos =
        goalie.pos + model::polar(world_.type_of(goalie).player_size + p.ball_size, goalie.body);
    world_.ball.vel.setZero();
    world_.ball.accel.setZero();
  }
}

void Simulator::resolve_collisions() {
  const double ball_size = world_.params.ball_size;
  std::array<CollisionSum, 23> sums{};
  bool any = false;
  for (int pass = 0; pass < kMaxCollisionPasses; ++pass) {
    bool collided = false;
    for (CollisionSum& s : sums) {
      s.sum.setZero();
      s.count = 0;
    }
    for (std::size_t i = 0; i < world_.players.size(); ++i) {
      world::Player& player = world_.players[i];
      if (!is_active(player) || world_.ball_holder == i) {
        continue;
      }
      const double size = world_.type_of(player).player_size;
      if ((world_.ball.pos - player.pos).squaredNorm() >= (ball_size + size) * (ball_size + size)) {
        continue;
      }
      collided = true;
      player.collided_ball = true;
      player.state |= world::state_bits::kBallCollide;
      referee_.ball_touched(player);
      if (world_.play_mode == rcss::PlayMode::PlayOn) {
        const auto [bpos, ppos] = separate(world_.rng, world_.ball.pos, ball_size, player.pos, size);
        sums[kBallIndex].add(bpos);
        sums[i].add(ppos);
      } else {
        Eigen::Vector2d b2p;
        if (world_.ball.pos == player.pos) {
          b2p = model::polar(ball_size + size + kEpsilon, uniform(world_.rng, -kPi, kPi));
        } else {
          b2p = (player.pos - world_.ball.pos).normalized() * (ball_size + size + kEpsilon);
        }
        sums[kBallIndex].add(world_.ball.pos);
        sums[i].add(world_.ball.pos + b2p);
      }
    }
    for (std::size_t i = 0; i + 1 < world_.players.size(); ++i) {
      world::Player& a = world_.players[i];
      if (!is_active(a)) continue;
      const double a_size = world_.type_of(a).player_size;
      for (std::size_t j = i + 1; j < world_.players.size(); ++j) {
        world::Player& b = world_.players[j];
        if (!is_active(b)) continue;
        const double b_size = world_.type_of(b).player_size;
        if ((a.pos - b.pos).squaredNorm() >= (a_size + b_size) * (a_size + b_size)) {
          continue;
        }
        collided = true;
        a.collided_player = true;
        b.collided_player = true;
        a.state |= world::state_bits::kPlayerCollide;
        b.state |= world::state_bits::kPlayerCollide;
        const auto [apos, bpos] = separate(world_.rng, a.pos, a_size, b.pos, b_size);
        sums[i].add(apos);
        sums[j].add(bpos);
      }
    }
    for (std::size_t i = 0; i < world_.players.size(); ++i) {
      if (sums[i].count > 0) {
        world_.players[i].pos = sums[i].sum / sums[i].count;
      }
    }
    if (sums[kBallIndex].count > 0) {
      world_.ball.pos = sums[kBallIndex].sum / sums[kBallIndex].count;
    }
    any = any || collided;
    if (!collided) {
      break;
    }
  }
  if (!any) {
    return;
  }
  for (std::size_t i = 0; i < world_.players.size(); ++i) {
    if (sums[i].collided) {
      world_.players[i].vel *= -0.1;
    }
  }
  if (sums[kBallIndex].collided) {
    world_.ball.vel *= -0.1;
  }
}

void Simulator::kick_off() {
  const rcss::params::ServerParams& p = world_.params;
  if (p.keepaway) {
    referee_.change_play_mode(rcss::PlayMode::PlayOn);
    return;
  }
  const int half = p.half_time_cycles();
  const int extra = p.extra_half_time_cycles();
  const int normal_time = half * p.nr_normal_halfs;
  const int t = world_.time;
  const bool at_half_start = half <= 0 || (t <= normal_time && t % half == 0) ||
                             (t > normal_time && extra > 0 && (t - normal_time) % extra == 0);
  if (!at_half_start) {
    return;
  }
  int current = t;
  int length = half;
  if (t > normal_time) {
    current -= normal_time;
    length = extra;
  }
  const bool left = length <= 0 || (current / length) % 2 == 0;
  if (p.nr_normal_halfs >= 0 && t < normal_time) {
    recover();
  }
  referee_.place_ball(Eigen::Vector2d::Zero());
  if (t == 0 && !world_.kicked_off) {
    assign_player_types();
  }
  world_.kicked_off = true;
  referee_.change_play_mode(left ? rcss::PlayMode::KickOffL : rcss::PlayMode::KickOffR);
}

void Simulator::recover() {
  for (world::Player& player : world_.players) {
    if (is_active(player)) {
      world::fully_recover(world_, player);
    }
  }
}

void Simulator::change_play_mode(rcss::PlayMode mode) { referee_.change_play_mode(mode); }

void Simulator::move_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel) {
  open_cycle();
  world_.ball_holder.reset();
  world_.ball.pos = pos;
  world_.ball.vel = vel;
  world_.ball.accel.setZero();
}

void Simulator::move_player(world::Player& player, const Eigen::Vector2d& pos,
                            std::optional<double> body_deg, std::optional<Eigen::Vector2d> vel) {
  open_cycle();
  player.pos = pos;
  if (body_deg) {
    player.body = model::normalize_angle(*body_deg * kDegToRad);
    player.pending_body = player.body;
  }
  if (vel) {
    player.vel = *vel;
  }
  resolve_collisions();
}

void Simulator::assign_player_types() {
  const world::SubstitutionRules& rules = world_.substitution_rules;
  if (rules.allow_mult_default_type ||
      (world_.params.nr_normal_halfs == 0 && world_.params.nr_extra_halfs == 0)) {
    return;
  }
  const int type_count = static_cast<int>(world_.player_types.size());
  for (const rcss::Side side : {rcss::Side::Left, rcss::Side::Right}) {
    world::Team& team = world_.team(side);
    team.type_uses.assign(static_cast<std::size_t>(type_count), 0);
    std::vector<world::Player*> order;
    for (int unum = 1; unum <= 11; ++unum) {
      world::Player& player = world_.player(side, unum);
      if (!player.connected) continue;
      if (player.substituted) {
        ++team.type_uses[static_cast<std::size_t>(player.type)];
      }
      if (player.goalie) {
        order.insert(order.begin(), &player);
      } else {
        order.push_back(&player);
      }
    }
    for (world::Player* player : order) {
      if (player->substituted &&
          team.type_uses[static_cast<std::size_t>(player->type)] <= rules.pt_max) {
        continue;
      }
      for (int type = 0; type < type_count; ++type) {
        int& uses = team.type_uses[static_cast<std::size_t>(type)];
        if (uses >= rules.pt_max) continue;
        ++uses;
        if (player->substituted) {
          --team.type_uses[static_cast<std::size_t>(player->type)];
        }
        if (player->type != type) {
          player->type = type;
          world::fully_recover(world_, *player);
          referee_.player_type_changed(*player);
        }
        break;
      }
    }
  }
}

tl::expected<void, std::string_view> Simulator::substitute(rcss::Side side, int unum, int type,
                                                           bool enforce_limits) {
  using Error = tl::unexpected<std::string_view>;
  world::Team& team = world_.team(side);
  const world::SubstitutionRules& rules = world_.substitution_rules;
  if (team.type_uses.size() < world_.player_types.size()) {
    team.type_uses.resize(world_.player_types.size(), 0);
  }
  const bool in_range = type >= 0 && static_cast<std::size_t>(type) < world_.player_types.size();
  const bool unlimited_default = type == 0 && rules.allow_mult_default_type;
  if (enforce_limits) {
    const rcss::params::ServerParams& p = world_.params;
    const int last_cycle = p.half_time_cycles() * p.nr_normal_halfs +
                           p.extra_half_time_cycles() * p.nr_extra_halfs;
    if (world_.play_mode == rcss::PlayMode::PlayOn) {
      return Error("cannot_sub_while_playon");
    }
    if (p.half_time >= 0 && world_.time >= last_cycle) {
      return Error("cannot_sub_while_penalty_shootouts");
    }
    if (world_.kicked_off && team.substitutions >= rules.subs_max) {
      return Error("no_subs_left");
    }
    if (!in_range) {
      return Error("out_of_range_player_type");
    }
    if (!unlimited_default && team.type_uses[static_cast<std::size_t>(type)] >= rules.pt_max) {
      return Error("no_left_of_that_type");
    }
  }
  if (!in_range) {
    return Error("out_of_range_player_type");
  }
  if (unum < 1 || unum > 11 || !world_.player(side, unum).connected) {
    return Error("no_such_player");
  }
  world::Player& player = world_.player(side, unum);
  if (enforce_limits && !unlimited_default) {
    int on_field = 0;
    for (int u = 1; u <= 11; ++u) {
      const world::Player& other = world_.player(side, u);
      if (other.connected && other.type == type && (other.substituted || world_.kicked_off)) {
        ++on_field;
      }
    }
    if (on_field >= rules.pt_max && !(player.substituted && player.type == type)) {
      return Error("max_of_that_type_on_field");
    }
  }
  player.type = type;
  player.substituted = true;
  world::fully_recover(world_, player);
  player.state &= world::state_bits::kEnabled | world::state_bits::kGoalie |
                  world::state_bits::kDiscard;
  player.card = world::Card::None;
  if (world_.kicked_off) {
    ++team.substitutions;
    ++team.type_uses[static_cast<std::size_t>(type)];
  }
  referee_.player_type_changed(player);
  return {};
}

tl::expected<void, std::string_view> Simulator::make_goalie(rcss::Side side, int unum,
                                                            bool enforce_limits) {
  using Error = tl::unexpected<std::string_view>;
  if (enforce_limits && world_.play_mode == rcss::PlayMode::PlayOn) {
    return Error("cannot_change_goalie_while_playon");
  }
  for (int u = 1; u <= 11; ++u) {
    const world::Player& other = world_.player(side, u);
    if (other.connected && !other.sent_off && other.goalie) {
      return Error("goalie_already_exists");
    }
  }
  if (unum < 1 || unum > 11 || !world_.player(side, unum).connected) {
    return Error("no_such_player");
  }
  world::Player& player = world_.player(side, unum);
  player.goalie = true;
  player.state |= world::state_bits::kGoalie;
  return {};
}

}  // namespace hamr::sim::physics
