#include "sim/physics/model.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace hamr::sim::physics::model {
namespace {

constexpr double kPi = std::numbers::pi;

class ModelTest : public ::testing::Test {
 protected:
  rcss::params::ServerParams params_;
  rcss::params::PlayerType type_ = rcss::params::PlayerType::from_defaults(params_);
};

TEST_F(ModelTest, DashDirectionRateFollowsSideAndBackRates) {
  EXPECT_DOUBLE_EQ(dash_direction_rate(params_, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(dash_direction_rate(params_, 90.0), 0.4);
  EXPECT_DOUBLE_EQ(dash_direction_rate(params_, -90.0), 0.4);
  EXPECT_DOUBLE_EQ(dash_direction_rate(params_, 180.0), 0.7);
  EXPECT_DOUBLE_EQ(dash_direction_rate(params_, 45.0), 0.4 + 0.6 * 0.5);
  EXPECT_DOUBLE_EQ(dash_direction_rate(params_, 135.0), 0.7 - 0.3 * 0.5);
}

TEST_F(ModelTest, DashClampsPowerAndRoundsDirection) {
  EXPECT_DOUBLE_EQ(clamp_dash_power(params_, -50.0), 0.0);
  EXPECT_DOUBLE_EQ(clamp_dash_power(params_, 150.0), 100.0);
  EXPECT_DOUBLE_EQ(clamp_dash_direction(params_, 33.6), 34.0);
  EXPECT_DOUBLE_EQ(clamp_dash_direction(params_, -270.0), -180.0);
}

TEST_F(ModelTest, TurnIsReducedBySpeed) {
  EXPECT_NEAR(turn_angle(params_, type_, 90.0, 0.0), kPi / 2.0, 1e-12);
  EXPECT_NEAR(turn_angle(params_, type_, 90.0, 0.5), (kPi / 2.0) / 3.5, 1e-12);
  EXPECT_NEAR(turn_angle(params_, type_, 500.0, 0.0), kPi, 1e-12);
}

TEST_F(ModelTest, KickPowerFallsWithAngleAndDistance) {
  EXPECT_NEAR(kick_effective_power(type_, 100.0, 0.0, 0.0), 2.7, 1e-12);
  // Ball 0.115 m beyond the contact distance, straight ahead.
  EXPECT_NEAR(kick_effective_power(type_, 100.0, 0.0, 0.115), 2.7 * (1.0 - 0.25 * 0.115 / 0.7),
              1e-12);
  // Ball behind the player: a quarter less.
  EXPECT_NEAR(kick_effective_power(type_, 100.0, kPi, 0.0), 2.7 * 0.75, 1e-12);
}

TEST_F(ModelTest, KickNoiseRadius) {
  // pos_rate 0.5, speed_rate 0.5 + 0.5·1/(3·0.94).
  const double speed_rate = 0.5 + 0.5 * (1.0 / (3.0 * 0.94));
  EXPECT_NEAR(kick_noise_radius(params_, type_, 100.0, 0.0, 0.0, 1.0), 0.1 * (0.5 + speed_rate),
              1e-12);
  EXPECT_NEAR(kick_noise_radius(params_, type_, 50.0, kPi, 0.7, 0.0), 0.05 * (1.0 + 0.5), 1e-12);
}

TEST_F(ModelTest, TackleFailureProbability) {
  EXPECT_NEAR(tackle_failure_probability(params_, {1.0, 0.0}, 6.0), std::pow(0.5, 6), 1e-12);
  EXPECT_NEAR(tackle_failure_probability(params_, {1.0, 0.625}, 6.0), 2.0 * std::pow(0.5, 6),
              1e-12);
  EXPECT_NEAR(tackle_failure_probability(params_, {1.0, 0.0}, 10.0), std::pow(0.5, 10), 1e-12);
  // Behind the player with tackle_back_dist 0: never.
  EXPECT_GE(tackle_failure_probability(params_, {-0.5, 0.0}, 6.0), 1.0);
  EXPECT_GE(tackle_failure_probability(params_, {2.1, 0.0}, 6.0), 1.0);
}

TEST_F(ModelTest, TacklePowerFallsLinearlyToTheBack) {
  EXPECT_NEAR(tackle_effective_power(params_, 0.0, 0.0), 2.7, 1e-12);
  EXPECT_NEAR(tackle_effective_power(params_, kPi / 2.0, 0.0), 1.35, 1e-12);
  EXPECT_NEAR(tackle_effective_power(params_, kPi, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(tackle_effective_power(params_, 0.0, kPi / 2.0), 2.7 * 0.75, 1e-12);
}

TEST_F(ModelTest, CatchZonesOfTheDefaultGoalie) {
  EXPECT_DOUBLE_EQ(catch_probability(params_, type_, {1.0, 0.4}), 1.0);
  EXPECT_DOUBLE_EQ(catch_probability(params_, type_, {1.2, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(catch_probability(params_, type_, {1.3, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(catch_probability(params_, type_, {0.5, 0.6}), 0.0);
  EXPECT_DOUBLE_EQ(catch_probability(params_, type_, {-0.1, 0.0}), 0.0);
  EXPECT_FALSE(in_catchable_area(params_, type_, {1.21, 0.0}));
}

TEST_F(ModelTest, CatchProbabilityFallsBetweenStretchedRectangles) {
  type_.catchable_area_l_stretch = 1.3;  // l_max 1.56, l_min 0.84
  EXPECT_DOUBLE_EQ(catch_probability(params_, type_, {0.8, 0.0}), 1.0);
  EXPECT_NEAR(catch_probability(params_, type_, {1.2, 0.0}), 0.5, 1e-12);
  EXPECT_NEAR(catch_probability(params_, type_, {1.5, 0.0}), 1.0 - (1.5 - 0.84) / 0.72, 1e-12);
  EXPECT_TRUE(in_catchable_area(params_, type_, {1.5, 0.0}));
  EXPECT_DOUBLE_EQ(catch_probability(params_, type_, {1.6, 0.0}), 0.0);
}

TEST_F(ModelTest, NormalizeAngle) {
  EXPECT_NEAR(normalize_angle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(normalize_angle(-5.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(normalize_angle(0.5), 0.5, 1e-15);
}

}  // namespace
}  // namespace hamr::sim::physics::model
