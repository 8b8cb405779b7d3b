#include "agent/controller/action.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::controller {
namespace {

using rcss::commands::Catch;
using rcss::commands::ChangeView;
using rcss::commands::Dash;
using rcss::commands::Kick;
using rcss::commands::Move;
using rcss::commands::PointTo;
using rcss::commands::Say;
using rcss::commands::Tackle;
using rcss::commands::Turn;
using rcss::commands::TurnNeck;
using rcss::commands::ViewQuality;
using rcss::commands::ViewWidth;

TEST(ActionTest, EmptyActionRendersNothing) {
  const Action action;
  EXPECT_TRUE(action.empty());
  EXPECT_EQ(action.to_rcss(), "");
  for (const Channel channel : kChannels) {
    EXPECT_FALSE(action.has(channel)) << to_string(channel);
  }
}

TEST(ActionTest, RendersEveryChannelInChannelOrder) {
  Action action;
  action.say = Say{"eBj403-33"};
  action.point = PointTo{PointTo::Target{10.5, -20}};
  action.view = ChangeView{ViewWidth::Wide, ViewQuality::High};
  action.neck = TurnNeck{30};
  action.body = Dash{80, 0};
  EXPECT_EQ(action.to_rcss(),
            "(dash 80 0)(turn_neck 30)(change_view wide high)(say \"eBj403-33\")(pointto 10.5 -20)");
  EXPECT_FALSE(action.empty());
}

TEST(ActionTest, RendersEachBodyCommand) {
  const auto render = [](BodyCommand command) {
    Action action;
    action.body = command;
    return action.to_rcss();
  };
  EXPECT_EQ(render(Turn{-45.25}), "(turn -45.25)");
  EXPECT_EQ(render(Kick{100, 12.5}), "(kick 100 12.5)");
  EXPECT_EQ(render(Tackle{30, std::nullopt}), "(tackle 30)");
  EXPECT_EQ(render(Tackle{-90, true}), "(tackle -90 on)");
  EXPECT_EQ(render(Catch{-15}), "(catch -15)");
  EXPECT_EQ(render(Move{-10, 0.333333333}), "(move -10 0.333333333)");
}

TEST(ActionTest, RendersViewQualityAndPointOff) {
  Action action;
  action.view = ChangeView{ViewWidth::Narrow, ViewQuality::Low};
  action.point = PointTo{};
  EXPECT_EQ(action.to_rcss(), "(change_view narrow low)(pointto off)");
}

TEST(ActionTest, TakeCopiesOneChannelAndClearsWhenSourceHasNone) {
  Action source;
  source.body = Kick{50, 0};
  source.neck = TurnNeck{10};
  Action target;
  target.view = ChangeView{};
  target.take(Channel::Body, source);
  EXPECT_EQ(target.body, source.body);
  EXPECT_FALSE(target.has(Channel::Neck));
  target.take(Channel::View, source);
  EXPECT_FALSE(target.has(Channel::View));
}

}  // namespace
}  // namespace hamr::agent::controller
