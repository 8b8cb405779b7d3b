#include "agent/coordinator/utility.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hamr::agent::coordinator {
namespace {

TEST(UtilityTest, FitnessMinusCostWhenPositive) {
  EXPECT_DOUBLE_EQ(task_utility(50.0, 12.5), 37.5);
  EXPECT_DOUBLE_EQ(task_utility(0.75, 0.5), 0.25);
}

TEST(UtilityTest, ZeroWhenCostReachesFitness) {
  EXPECT_EQ(task_utility(10.0, 10.0), 0.0);
  EXPECT_EQ(task_utility(10.0, 30.0), 0.0);
  EXPECT_EQ(task_utility(std::nan(""), 1.0), 0.0);
  EXPECT_EQ(task_utility(1.0, std::nan("")), 0.0);
}

}  // namespace
}  // namespace hamr::agent::coordinator
