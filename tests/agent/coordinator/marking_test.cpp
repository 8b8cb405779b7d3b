#include "agent/coordinator/marking.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace hamr::agent::coordinator {
namespace {

world::PlayerEstimate defender(double x, double y, int type, double stamina) {
  world::PlayerEstimate self;
  self.position = {x, y};
  self.type = type;
  self.stamina = stamina;
  self.seen_cycle = 0;
  return self;
}

constexpr double kStaminaMax = 8000.0;

TEST(MarkingTest, UtilityIsTypeTimesTenMinusDistanceAndStaminaUsed) {
  const Marking marking;
  // Type 5 → fitness 50; 3-4-5 triangle → distance 5; 2000 stamina used → 20.
  const auto self = defender(-30.0, 0.0, 5, 6000.0);
  EXPECT_DOUBLE_EQ(marking.utility(self, kStaminaMax, {-27.0, 4.0}), 25.0);
  // Cost above fitness → 0.
  EXPECT_EQ(marking.utility(self, kStaminaMax, {20.0, 0.0}), 0.0);
  // The default player type (0) is never fit to mark.
  EXPECT_EQ(marking.utility(defender(-30.0, 0.0, 0, kStaminaMax), kStaminaMax, {-30.0, 1.0}), 0.0);
  // Constants are parameters.
  const Marking custom(MarkingParams{20.0, 0.0});
  EXPECT_DOUBLE_EQ(custom.utility(self, kStaminaMax, {-27.0, 4.0}), 95.0);
}

TEST(MarkingTest, PicksTheBestUnmarkedCandidate) {
  const Marking marking;
  const auto self = defender(-30.0, 0.0, 8, kStaminaMax);
  const std::vector<MarkCandidate> candidates = {
      {9, {-40.0, 0.0}},   // 10 m → 70, but already marked
      {7, {-30.0, 20.0}},  // 20 m → 60
      {11, {-30.0, 5.0}},  // 5 m → 75, already marked
      {10, {-35.0, 0.0}},  // 5 m → 75
  };
  const std::vector<int> marked = {9, 11};
  const auto choice = marking.choose(self, kStaminaMax, candidates, marked);
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->opponent, 10);
  EXPECT_DOUBLE_EQ(choice->utility, 75.0);
  EXPECT_FALSE(choice->double_team);
}

TEST(MarkingTest, DoubleTeamsTheBestCandidateWhenAllAreCovered) {
  const Marking marking;
  const auto self = defender(-30.0, 0.0, 8, 7000.0);
  const std::vector<MarkCandidate> candidates = {
      {9, {-40.0, 0.0}},  // 10 m + 10 → 60
      {7, {-32.0, 0.0}},  // 2 m + 10 → 68
  };
  const std::vector<int> marked = {7, 9};
  const auto choice = marking.choose(self, kStaminaMax, candidates, marked);
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->opponent, 7);
  EXPECT_DOUBLE_EQ(choice->utility, 68.0);
  EXPECT_TRUE(choice->double_team);
}

TEST(MarkingTest, TiesGoToTheEarlierCandidate) {
  const Marking marking;
  const auto self = defender(0.0, 0.0, 0, kStaminaMax);  // every utility is 0
  const std::vector<MarkCandidate> candidates = {{4, {-10.0, 0.0}}, {3, {-5.0, 0.0}}};
  const auto choice = marking.choose(self, kStaminaMax, candidates, std::vector<int>{});
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->opponent, 4);
  EXPECT_EQ(choice->utility, 0.0);
}

TEST(MarkingTest, NoCandidatesNoChoice) {
  const Marking marking;
  EXPECT_FALSE(marking.choose(defender(0, 0, 3, kStaminaMax), kStaminaMax, {}, {}));
}

TEST(MarkingTest, ContestedTargetGoesToTheHigherUtilityThenTheLowerNumber) {
  const std::vector<UtilityMessage> claims = {
      {100, 3, 9, 40},  // robot 3 wants 9 at 40
      {100, 6, 7, 55},  // robot 6 wants 7 at 55
      {100, 5, 9, 40},  // our own message echoed back is ignored
  };
  EXPECT_TRUE(Marking::yields(5, 9, 40, claims));    // tie, 3 < 5
  EXPECT_FALSE(Marking::yields(2, 9, 40, claims));   // tie, 2 < 3
  EXPECT_FALSE(Marking::yields(5, 9, 41, claims));   // better utility
  EXPECT_TRUE(Marking::yields(5, 7, 54, claims));
  EXPECT_FALSE(Marking::yields(5, 11, 1, claims));   // nobody else wants 11
  EXPECT_FALSE(Marking::yields(3, 9, 40, claims));   // robot 3 itself keeps it
}

TEST(MarkingTest, CandidatesAreFreshOpponentsInOurHalfNearestOurGoalFirst) {
  world::WorldState world;
  world.cycle = 100;
  const auto see = [&world](int unum, double x, double y, int cycle) {
    world.opponents[static_cast<std::size_t>(unum - 1)].position = {x, y};
    world.opponents[static_cast<std::size_t>(unum - 1)].seen_cycle = cycle;
  };
  see(9, -40.0, 0.0, 99);   // 12.5 m from goal
  see(7, -45.0, 10.0, 95);  // 12.5 m from goal, lower number → first on tie
  see(11, -20.0, 0.0, 100);
  see(10, 5.0, 0.0, 100);   // their half
  see(8, -30.0, 0.0, 80);   // too old
  const auto candidates = Marking::candidates(world, 10);
  ASSERT_EQ(candidates.size(), 3U);
  EXPECT_EQ(candidates[0].opponent, 7);
  EXPECT_EQ(candidates[1].opponent, 9);
  EXPECT_EQ(candidates[2].opponent, 11);
  EXPECT_EQ(candidates[2].position, Eigen::Vector2d(-20.0, 0.0));
}

}  // namespace
}  // namespace hamr::agent::coordinator
