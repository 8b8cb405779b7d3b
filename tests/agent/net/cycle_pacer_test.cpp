#include "agent/net/cycle_pacer.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::net {
namespace {

namespace sensors = rcss::sensors;

TEST(CyclePacerTest, RealTimeDecidesOnEverySenseBody) {
  CyclePacer pacer(false);
  EXPECT_TRUE(pacer.on_message(sensors::SenseBody{}));
  EXPECT_FALSE(pacer.on_message(sensors::See{}));
  EXPECT_FALSE(pacer.on_message(sensors::Hear{}));
  EXPECT_TRUE(pacer.on_message(sensors::SenseBody{}));
  EXPECT_FALSE(pacer.synchronous());
}

TEST(CyclePacerTest, SynchronousDecidesOnThinkOnly) {
  CyclePacer pacer(true);
  EXPECT_FALSE(pacer.on_message(sensors::SenseBody{}));
  EXPECT_FALSE(pacer.on_message(sensors::See{}));
  EXPECT_TRUE(pacer.on_message(sensors::Think{}));
  EXPECT_TRUE(pacer.synchronous());
}

TEST(CyclePacerTest, AThinkSwitchesToSynchronous) {
  CyclePacer pacer(false);
  EXPECT_TRUE(pacer.on_message(sensors::Think{}));
  EXPECT_TRUE(pacer.synchronous());
  EXPECT_FALSE(pacer.on_message(sensors::SenseBody{}));
}

}  // namespace
}  // namespace hamr::agent::net
