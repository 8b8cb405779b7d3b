#include "agent/sequencer/formation.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::sequencer {
namespace {

TEST(FormationTest, NamesRoundTrip) {
  for (const auto kind : {FormationKind::F424, FormationKind::F442, FormationKind::F433,
                          FormationKind::F334, FormationKind::F244, FormationKind::Kickoff}) {
    EXPECT_EQ(formation_from_string(to_string(kind)), kind);
    EXPECT_EQ(Formation::of(kind).kind(), kind);
  }
  EXPECT_EQ(to_string(FormationKind::F442), "4-4-2");
  EXPECT_FALSE(formation_from_string("4-5-1"));
}

TEST(FormationTest, TablesHaveTheirLines) {
  // Count defenders (x < −30), midfielders (−30 ≤ x < 0) and forwards.
  const auto lines = [](FormationKind kind) {
    std::array<int, 3> count{};
    for (int unum = 2; unum <= 11; ++unum) {
      const double x = Formation::of(kind).base(unum).x();
      ++count[x < -30.0 ? 0 : (x < 0.0 ? 1 : 2)];
    }
    return count;
  };
  EXPECT_EQ(lines(FormationKind::F424), (std::array<int, 3>{4, 2, 4}));
  EXPECT_EQ(lines(FormationKind::F442), (std::array<int, 3>{4, 4, 2}));
  EXPECT_EQ(lines(FormationKind::F433), (std::array<int, 3>{4, 3, 3}));
  EXPECT_EQ(lines(FormationKind::F334), (std::array<int, 3>{3, 3, 4}));
  EXPECT_EQ(lines(FormationKind::F244), (std::array<int, 3>{2, 4, 4}));
}

TEST(FormationTest, HomeShiftsWithTheBall) {
  const Formation& f442 = Formation::of(FormationKind::F442);
  EXPECT_EQ(f442.base(2), Eigen::Vector2d(-36, -20));
  EXPECT_EQ(f442.home(2, {20, 10}, 30.0), Eigen::Vector2d(-26, -17.5));
  EXPECT_EQ(f442.home(1, {20, 10}, 30.0), Eigen::Vector2d(-50, 1));
  const Formation& f433 = Formation::of(FormationKind::F433);
  EXPECT_EQ(f433.home(10, {40, 0}, 35.0), Eigen::Vector2d(27, 0));
  // Forwards stay a metre onside.
  EXPECT_EQ(f433.home(10, {40, 0}, 20.0), Eigen::Vector2d(19, 0));
  // Nobody leaves the pitch's usable width.
  EXPECT_DOUBLE_EQ(Formation::of(FormationKind::F244).home(7, {0, 34}, 0.0).y(), 32.0);
}

TEST(FormationTest, DefendingCloseToOurGoalTheBlockStaysBetweenBallAndGoal) {
  const Formation& f442 = Formation::of(FormationKind::F442);
  // Ball at (−40, −10): the back line would drop to the −48 floor, 8 m
  // behind the ball; it stays 6 m behind it instead, and the whole block
  // shifts half the ball's y towards it.
  EXPECT_EQ(f442.home(3, {-40, -10}, 0.0), Eigen::Vector2d(-46, -12));
  EXPECT_EQ(f442.home(4, {-40, -10}, 0.0), Eigen::Vector2d(-46, 2));
  // Midfielders keep the ordinary shift in x.
  EXPECT_EQ(f442.home(7, {-40, -10}, 0.0), Eigen::Vector2d(-37, -12));
  // Ball at −10 (our half, not deep): only the y shift differs.
  EXPECT_EQ(f442.home(3, {-10, 8}, 0.0), Eigen::Vector2d(-43, -3));
}

TEST(FormationTest, KickoffStaysInOurHalfOutsideTheCircle) {
  const Formation& kickoff = Formation::of(FormationKind::Kickoff);
  for (int unum = 1; unum <= 11; ++unum) {
    const Eigen::Vector2d at = kickoff.home(unum, {10, 10}, 0.0);
    EXPECT_EQ(at, kickoff.base(unum));
    EXPECT_LT(at.x(), 0.0) << unum;
    EXPECT_GT(at.norm(), 9.15) << unum;
  }
}

}  // namespace
}  // namespace hamr::agent::sequencer
