#include "rcss/params/hetero_generator.hpp"

#include <cmath>
#include <utility>

namespace hamr::rcss::params {
namespace {

// rcssserver's EPS (utility.h).
constexpr double kEpsilon = 1.0e-10;

}  // namespace

double uniform_real(std::mt19937& engine, double min, double max) {
  // generate_canonical<double, 53> with a 32-bit engine: k = 2 outputs,
  // summed in double precision as x0 + x1·2³², then divided by 2⁶⁴. The sum
  // rounds exactly as libstdc++'s does, so the quotient is the same double.
  constexpr double kRange = 4294967296.0;
  double sum = static_cast<double>(engine() - std::mt19937::min());
  sum += static_cast<double>(engine() - std::mt19937::min()) * kRange;
  double canonical = sum / (kRange * kRange);
  if (canonical >= 1.0) {
    canonical = std::nextafter(1.0, 0.0);
  }
  return canonical * (max - min) + min;
}

std::optional<int> choose_seed(const PlayerParams& player, int server_seed) {
  if (player.random_seed >= 0) {
    return player.random_seed;
  }
  if (server_seed >= 0) {
    return server_seed;
  }
  return std::nullopt;
}

HeteroGenerator::HeteroGenerator(const PlayerParams& player, const ServerParams& server, int seed)
    : player_(player), server_(server), engine_(static_cast<std::mt19937::result_type>(seed)) {}

double HeteroGenerator::delta(double min, double max) {
  if (min == max) {
    return min;
  }
  if (min > max) {
    std::swap(min, max);
  }
  return uniform_real(engine_, min, max);
}

PlayerType HeteroGenerator::next(int id) {
  const PlayerParams& pp = player_;
  const ServerParams& sp = server_;
  PlayerType type = PlayerType::from_defaults(sp);
  type.id = id;

  // Each block trades one quantity against another with one draw; a value
  // out of range abandons the trial at once (later draws are not made), as
  // rcssserver's `continue` does.
  int trial = 0;
  while (++trial <= kMaxTrials) {
    double d = delta(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max);
    type.player_speed_max = sp.player_speed_max + d;
    if (type.player_speed_max <= 0.0) continue;
    type.stamina_inc_max = sp.stamina_inc_max + d * pp.stamina_inc_max_delta_factor;
    if (type.stamina_inc_max <= 0.0) continue;

    d = delta(pp.player_decay_delta_min, pp.player_decay_delta_max);
    type.player_decay = sp.player_decay + d;
    if (type.player_decay <= 0.0) continue;
    type.inertia_moment = sp.inertia_moment + d * pp.inertia_moment_delta_factor;
    if (type.inertia_moment < 0.0) continue;

    d = delta(pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max);
    type.dash_power_rate = sp.dash_power_rate + d;
    if (type.dash_power_rate <= 0.0) continue;
    type.player_size = sp.player_size + d * pp.player_size_delta_factor;
    if (type.player_size <= 0.0) continue;

    d = delta(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
    type.dash_power_rate = sp.dash_power_rate + d;
    if (type.dash_power_rate <= 0.0) continue;
    type.stamina_inc_max = sp.stamina_inc_max + d * pp.new_stamina_inc_max_delta_factor;
    if (type.stamina_inc_max <= 0.0) continue;

    d = delta(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
    type.kickable_margin = sp.kickable_margin + d;
    if (type.kickable_margin <= 0.0) continue;
    type.kick_rand = sp.kick_rand + d * pp.kick_rand_delta_factor;
    if (type.kick_rand < 0.0) continue;

    d = delta(pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
    type.extra_stamina = sp.extra_stamina + d;
    if (type.extra_stamina < 0.0) continue;
    type.effort_max = sp.effort_init + d * pp.effort_max_delta_factor;
    type.effort_min = sp.effort_min + d * pp.effort_min_delta_factor;
    if (type.effort_max <= 0.0) continue;
    if (type.effort_min <= 0.0) continue;

    d = delta(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max);
    type.kick_power_rate = sp.kick_power_rate + d;
    type.foul_detect_probability =
        sp.foul_detect_probability + d * pp.foul_detect_probability_delta_factor;

    type.catchable_area_l_stretch =
        delta(pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);

    const double real_speed_max =
        (sp.maxpower * type.dash_power_rate * type.effort_max) / (1.0 - type.player_decay);
    if (sp.player_speed_max_min - kEpsilon < real_speed_max &&
        real_speed_max < type.player_speed_max + kEpsilon) {
      break;
    }
  }
  last_trials_ = trial;
  if (trial > kMaxTrials) {
    type = PlayerType::from_defaults(sp);
    type.id = id;
  }
  return type;
}

std::vector<PlayerType> generate_player_types(const PlayerParams& player,
                                              const ServerParams& server, int seed) {
  std::vector<PlayerType> types;
  if (player.player_types <= 0) {
    return types;
  }
  types.reserve(static_cast<std::size_t>(player.player_types));
  types.push_back(PlayerType::from_defaults(server));
  HeteroGenerator generator(player, server, seed);
  for (int id = 1; id < player.player_types; ++id) {
    types.push_back(generator.next(id));
  }
  return types;
}

}  // namespace hamr::rcss::params
