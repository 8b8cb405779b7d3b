#include "sim/physics/stamina.hpp"

#include <gtest/gtest.h>

namespace hamr::sim::physics {
namespace {

class StaminaTest : public ::testing::Test {
 protected:
  rcss::params::ServerParams params_;
  rcss::params::PlayerType type_ = rcss::params::PlayerType::from_defaults(params_);
  world::Player player_;
};

TEST_F(StaminaTest, RecoversByStaminaIncMaxFromCapacity) {
  player_.stamina = 7900.0;
  update_stamina(params_, type_, player_);
  EXPECT_DOUBLE_EQ(player_.stamina, 7945.0);
  EXPECT_DOUBLE_EQ(player_.capacity, 130555.0);
  EXPECT_DOUBLE_EQ(player_.recovery, 1.0);
  EXPECT_DOUBLE_EQ(player_.effort, 1.0);
}

TEST_F(StaminaTest, NeverExceedsStaminaMax) {
  player_.stamina = 7990.0;
  update_stamina(params_, type_, player_);
  EXPECT_DOUBLE_EQ(player_.stamina, 8000.0);
  EXPECT_DOUBLE_EQ(player_.capacity, 130590.0);
}

TEST_F(StaminaTest, BelowDecreaseThresholdRecoveryAndEffortFall) {
  player_.stamina = 2400.0;  // exactly recover_dec_thr·stamina_max
  update_stamina(params_, type_, player_);
  EXPECT_DOUBLE_EQ(player_.recovery, 0.998);
  EXPECT_DOUBLE_EQ(player_.effort, 0.995);
  EXPECT_DOUBLE_EQ(player_.stamina, 2400.0 + 0.998 * 45.0);
}

TEST_F(StaminaTest, RecoveryAndEffortStopAtTheirMinimum) {
  player_.stamina = 100.0;
  player_.recovery = 0.501;
  player_.effort = 0.601;
  update_stamina(params_, type_, player_);
  EXPECT_DOUBLE_EQ(player_.recovery, 0.5);
  EXPECT_DOUBLE_EQ(player_.effort, 0.6);
}

TEST_F(StaminaTest, EffortRisesAboveIncreaseThreshold) {
  player_.stamina = 4800.0;
  player_.effort = 0.8;
  player_.recovery = 0.7;
  update_stamina(params_, type_, player_);
  EXPECT_DOUBLE_EQ(player_.effort, 0.81);
  EXPECT_DOUBLE_EQ(player_.recovery, 0.7);  // recovery never rises
  EXPECT_DOUBLE_EQ(player_.stamina, 4800.0 + 0.7 * 45.0);
}

TEST_F(StaminaTest, EmptyCapacityStopsRecovery) {
  player_.stamina = 5000.0;
  player_.capacity = 10.0;
  update_stamina(params_, type_, player_);
  EXPECT_DOUBLE_EQ(player_.stamina, 5010.0);
  EXPECT_DOUBLE_EQ(player_.capacity, 0.0);
  update_stamina(params_, type_, player_);
  EXPECT_DOUBLE_EQ(player_.stamina, 5010.0);
}

TEST_F(StaminaTest, NegativeCapacityParameterMeansUnlimited) {
  params_.stamina_capacity = -1.0;
  player_.stamina = 5000.0;
  player_.capacity = 0.0;
  update_stamina(params_, type_, player_);
  EXPECT_DOUBLE_EQ(player_.stamina, 5045.0);
  EXPECT_DOUBLE_EQ(player_.capacity, 0.0);
}

}  // namespace
}  // namespace hamr::sim::physics
