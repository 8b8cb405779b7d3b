#include "agent/sequencer/formation.hpp"

#include <gtest/gtest.h>

#include <vector>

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
  // Ball at (−40, −10): the back line stands 6 m behind it, its players
  // 8 m apart around 0.5·ball.y = −5.
  EXPECT_EQ(f442.home(2, {-40, -10}, 0.0), Eigen::Vector2d(-46, -17));
  EXPECT_EQ(f442.home(3, {-40, -10}, 0.0), Eigen::Vector2d(-46, -9));
  EXPECT_EQ(f442.home(4, {-40, -10}, 0.0), Eigen::Vector2d(-46, -1));
  EXPECT_EQ(f442.home(5, {-40, -10}, 0.0), Eigen::Vector2d(-46, 7));
  // Midfielders keep the ordinary x shift and close in: 0.75 of their base
  // width (−7) plus 0.5·ball.y.
  EXPECT_EQ(f442.home(7, {-40, -10}, 0.0), Eigen::Vector2d(-37, -10.25));
  // In their half the back line keeps the ordinary shift too.
  EXPECT_EQ(f442.home(3, {10, 8}, 30.0), Eigen::Vector2d(-33, -5));
  // The forwards drop back with 0.8 of the ball's x: 5 − 32 = −27, just
  // upfield of the block; in their half with the ordinary 0.5.
  EXPECT_EQ(f442.home(10, {-40, -10}, 0.0), Eigen::Vector2d(-27, -11));
  EXPECT_EQ(f442.home(10, {10, 8}, 30.0), Eigen::Vector2d(10, -6));
}

// The back line with the ball anywhere in our half: one flat line, goal side
// of the ball, stepping up as the ball goes up and never on the goal area,
// its players evenly spaced and none further than 3 m inside the goal's far
// post from the line's far end.
TEST(FormationTest, InOurHalfTheBackLineIsOneFlatLineThatStepsWithTheBall) {
  for (const auto kind : {FormationKind::F442, FormationKind::F433, FormationKind::F334,
                          FormationKind::F244, FormationKind::F424}) {
    const Formation& formation = Formation::of(kind);
    std::vector<int> line;
    for (int unum = 2; unum <= Formation::kPlayers; ++unum) {
      if (formation.base(unum).x() <= -30.0) {
        line.push_back(unum);
      }
    }
    ASSERT_GE(line.size(), 2U) << to_string(kind);
    double previous_x = -1e9;
    for (double bx = -50.0; bx < 0.0; bx += 2.5) {
      for (double by = -30.0; by <= 30.0; by += 5.0) {
        const Eigen::Vector2d ball(bx, by);
        std::vector<Eigen::Vector2d> spots;
        for (const int unum : line) {
          spots.push_back(formation.home(unum, ball, 0.0));
        }
        const double x = spots.front().x();
        for (std::size_t i = 0; i < spots.size(); ++i) {
          EXPECT_DOUBLE_EQ(spots[i].x(), x);
          if (i > 0) {
            EXPECT_NEAR(spots[i].y() - spots[i - 1].y(), spots[1].y() - spots[0].y(), 1e-9);
            EXPECT_GE(spots[i].y() - spots[i - 1].y(), 8.0 - 1e-9);
          }
        }
        EXPECT_GE(x, -47.0);
        EXPECT_LE(x, std::max(-47.0, bx - 6.0));
        EXPECT_LE(spots.front().y(), std::max(-4.0, 0.5 * by) + 1e-9);
        EXPECT_GE(spots.back().y(), std::min(4.0, 0.5 * by) - 1e-9);
        if (by == 0.0) {
          EXPECT_GE(x, previous_x);
          previous_x = x;
        }
      }
    }
  }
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
