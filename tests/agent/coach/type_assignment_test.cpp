#include "agent/coach/type_assignment.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "rcss/params/hetero_generator.hpp"

namespace hamr::agent::coach {
namespace {

using rcss::params::PlayerParams;
using rcss::params::PlayerType;
using rcss::params::ServerParams;

const std::vector<int> kEleven = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};

// Type 0 the defaults, then types 1..n-1 whose dash_power_rate grows with
// the id (0.0048 + 0.0001·id, type 12 the default's): faster and, as the
// server's generator trades them, with less stamina recovery
// (stamina_inc_max 45 + (0.006 − rate)·6000).
std::vector<PlayerType> graded_types(const ServerParams& server, int n = 18) {
  std::vector<PlayerType> types;
  for (int id = 0; id < n; ++id) {
    PlayerType type = PlayerType::from_defaults(server);
    type.id = id;
    if (id > 0) {
      type.dash_power_rate = 0.0048 + 0.0001 * id;
      type.stamina_inc_max = 45.0 + (0.006 - type.dash_power_rate) * 6000.0;
    }
    types.push_back(type);
  }
  return types;
}

// Type i with dash_power_rate rates[i] (rates[0] should be the default's),
// stamina_inc_max traded as in graded_types.
std::vector<PlayerType> types_with_rates(const ServerParams& server,
                                         const std::vector<double>& rates) {
  std::vector<PlayerType> types;
  for (std::size_t id = 0; id < rates.size(); ++id) {
    PlayerType type = PlayerType::from_defaults(server);
    type.id = static_cast<int>(id);
    type.dash_power_rate = rates[id];
    type.stamina_inc_max = 45.0 + (0.006 - rates[id]) * 6000.0;
    types.push_back(type);
  }
  return types;
}

int type_of(const std::vector<TypeChoice>& choices, int unum) {
  for (const auto& choice : choices) {
    if (choice.unum == unum) {
      return choice.type;
    }
  }
  return -1;
}

TEST(TypeFiguresTest, TheDefaultTypeFromTheServersModel) {
  const ServerParams server;
  const TypeFigures f = figures_of(PlayerType::from_defaults(server), server);
  // 100 · 0.006 · 1 / (1 − 0.4) = 1.0, under player_speed_max 1.05.
  EXPECT_NEAR(f.top_speed, 1.0, 1e-9);
  // Ten dashes from rest: 0.6, 0.84, 0.936, … (v = 0.4·v + 0.6).
  EXPECT_NEAR(f.sprint_distance, 9.3334032384, 1e-9);
  // Holding 1.0 takes power 1.0·0.6/0.006 = 100, 45 of it recovered.
  EXPECT_NEAR(f.stamina_cost, 55.0, 1e-9);
}

TEST(TypeFiguresTest, TopSpeedIsCappedAndSoIsThePowerToHoldIt) {
  const ServerParams server;
  PlayerType fast = PlayerType::from_defaults(server);
  fast.dash_power_rate = 0.008;  // 100·0.008/0.6 = 1.33 > 1.05
  fast.stamina_inc_max = 33.0;
  const TypeFigures f = figures_of(fast, server);
  EXPECT_NEAR(f.top_speed, 1.05, 1e-9);
  // 1.05·0.6/0.008 = 78.75 of power holds the cap.
  EXPECT_NEAR(f.stamina_cost, 78.75 - 33.0, 1e-9);
  // The first dash is already 0.8; the speed never passes 1.05.
  EXPECT_GT(f.sprint_distance, figures_of(PlayerType::from_defaults(server), server)
                                   .sprint_distance);
  EXPECT_LE(f.sprint_distance, 1.05 * kSprintCycles);
}

TEST(RoleTest, RolesFollowTheFormationsTables) {
  EXPECT_EQ(role_of(1), Role::Goalie);
  for (int unum : {2, 3, 4, 5}) {
    EXPECT_EQ(role_of(unum), Role::Defender) << unum;
  }
  for (int unum : {6, 7}) {
    EXPECT_EQ(role_of(unum), Role::Midfielder) << unum;
  }
  // 8 is a midfielder in 4-4-2 only.
  for (int unum : {8, 9, 10, 11}) {
    EXPECT_EQ(role_of(unum), Role::Forward) << unum;
  }
  EXPECT_EQ(to_string(Role::Midfielder), "midfielder");
}

TEST(AssignTypesTest, ForwardsSprintDefendersNextMidfieldersLast) {
  const ServerParams server;
  const auto types = graded_types(server);
  const auto choices = assign_types(types, server, PlayerParams{}, kEleven, 1);
  ASSERT_EQ(choices.size(), 11U);
  EXPECT_EQ(choices.front(), (TypeChoice{1, 0, Role::Goalie}));
  // The fastest four (17..14) up front, the highest number first.
  EXPECT_EQ(choices[1], (TypeChoice{11, 17, Role::Forward}));
  EXPECT_EQ(type_of(choices, 10), 16);
  EXPECT_EQ(type_of(choices, 9), 15);
  EXPECT_EQ(type_of(choices, 8), 14);
  // The next four at the back.
  EXPECT_EQ(type_of(choices, 5), 13);
  EXPECT_EQ(type_of(choices, 2), 10);
  // The midfield gets the most stamina left over: the slowest rates.
  EXPECT_EQ(choices[9], (TypeChoice{7, 1, Role::Midfielder}));
  EXPECT_EQ(choices[10], (TypeChoice{6, 2, Role::Midfielder}));
}

TEST(AssignTypesTest, OnlyThePlayersOnThePitchAndPtMaxEachType) {
  const ServerParams server;
  // By speed: 3 (rate 0.0065), 0 (the default 0.006), 2, 1.
  const auto types = types_with_rates(server, {0.006, 0.005, 0.0055, 0.0065});
  PlayerParams player;
  player.pt_max = 2;
  const auto choices = assign_types(types, server, player, {1, 2, 3, 6, 9, 10, 11}, 1);
  ASSERT_EQ(choices.size(), 7U);
  EXPECT_EQ(type_of(choices, 1), 0);
  EXPECT_EQ(type_of(choices, 11), 3);
  EXPECT_EQ(type_of(choices, 10), 3);
  // Type 0's second use: it is the second fastest.
  EXPECT_EQ(type_of(choices, 9), 0);
  EXPECT_EQ(type_of(choices, 3), 2);
  EXPECT_EQ(type_of(choices, 2), 2);
  EXPECT_EQ(type_of(choices, 6), 1);
}

TEST(AssignTypesTest, WhenTypesRunOutTheRestKeepTheDefault) {
  const ServerParams server;
  const auto choices = assign_types(types_with_rates(server, {0.006, 0.0065, 0.007}), server,
                                    PlayerParams{}, kEleven, 1);
  // Types 0, 1, 2 once each: the goalie and the two front forwards.
  ASSERT_EQ(choices.size(), 3U);
  EXPECT_EQ(type_of(choices, 11), 2);
  EXPECT_EQ(type_of(choices, 10), 1);
  EXPECT_EQ(type_of(choices, 9), -1);
}

TEST(AssignTypesTest, WithManyDefaultTypesAllowedTheRestTakeTheDefault) {
  const ServerParams server;
  PlayerParams player;
  player.allow_mult_default_type = true;
  const auto choices = assign_types(types_with_rates(server, {0.006, 0.0065, 0.007}), server,
                                    player, kEleven, 1);
  ASSERT_EQ(choices.size(), 11U);
  EXPECT_EQ(type_of(choices, 11), 2);
  EXPECT_EQ(type_of(choices, 10), 1);
  EXPECT_EQ(type_of(choices, 9), 0);
  EXPECT_EQ(type_of(choices, 6), 0);
}

TEST(AssignTypesTest, AnotherGoalieNumberKeepsTheDefaultAndNumberOneDefends) {
  const ServerParams server;
  const auto choices = assign_types(graded_types(server), server, PlayerParams{}, kEleven, 5);
  EXPECT_EQ(choices.front(), (TypeChoice{5, 0, Role::Goalie}));
  const auto one = std::find_if(choices.begin(), choices.end(),
                                [](const TypeChoice& c) { return c.unum == 1; });
  ASSERT_NE(one, choices.end());
  EXPECT_EQ(one->role, Role::Defender);
}

// The rule's promises on the server's own draws (rcssserver's generator,
// several seeds): distinct types, forwards out-sprint defenders, who
// out-sprint the types nobody got, and the midfield has the lowest stamina
// cost of the types the speed picks left.
TEST(AssignTypesTest, OnGeneratedTypesTheRolesGetWhatTheRulePromises) {
  const ServerParams server;
  const PlayerParams player;
  for (int seed : {1, 7, 1797289217}) {
    rcss::params::HeteroGenerator generator(player, server, seed);
    std::vector<PlayerType> types = {PlayerType::from_defaults(server)};
    for (int id = 1; id < player.player_types; ++id) {
      types.push_back(generator.next(id));
    }
    const auto choices = assign_types(types, server, player, kEleven, 1);
    ASSERT_EQ(choices.size(), 11U) << seed;
    std::set<int> used;
    for (const auto& c : choices) {
      EXPECT_TRUE(used.insert(c.type).second) << seed << ": type " << c.type << " twice";
    }
    const auto sprint = [&](int id) { return figures_of(types[id], server).sprint_distance; };
    const auto cost = [&](int id) { return figures_of(types[id], server).stamina_cost; };
    double slowest_forward = 1e9;
    double fastest_defender = 0.0;
    double slowest_defender = 1e9;
    double worst_midfield_cost = -1e9;
    for (const auto& c : choices) {
      if (c.role == Role::Forward) {
        slowest_forward = std::min(slowest_forward, sprint(c.type));
      } else if (c.role == Role::Defender) {
        fastest_defender = std::max(fastest_defender, sprint(c.type));
        slowest_defender = std::min(slowest_defender, sprint(c.type));
      } else if (c.role == Role::Midfielder) {
        worst_midfield_cost = std::max(worst_midfield_cost, cost(c.type));
      }
    }
    EXPECT_GE(slowest_forward, fastest_defender) << seed;
    for (int id = 1; id < player.player_types; ++id) {
      if (used.count(id) == 0) {
        EXPECT_GE(slowest_defender, sprint(id)) << seed << ": type " << id;
        EXPECT_LE(worst_midfield_cost, cost(id)) << seed << ": type " << id;
      }
    }
  }
}

}  // namespace
}  // namespace hamr::agent::coach
