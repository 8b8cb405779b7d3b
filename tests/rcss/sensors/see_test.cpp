#include "rcss/sensors/see.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "rcss/sexpr/document.hpp"
#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::sensors {
namespace {

tl::expected<See, SensorError> see(std::string_view text) {
  sexpr::Document document;
  auto value = document.read_one(text);
  EXPECT_TRUE(value) << text;
  return parse_see(*value);
}

std::string kind_name(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::Flag:
      return "flag";
    case ObjectKind::Goal:
      return "goal";
    case ObjectKind::Ball:
      return "ball";
    case ObjectKind::Player:
      return "player";
    case ObjectKind::Line:
      return "line";
  }
  return "?";
}

// Compact text of one object: only the fields the message carried.
std::string render(const SeenObject& o) {
  std::string out = kind_name(o.kind) + (o.close ? "(close)" : "") + "[" + o.name + "]";
  if (o.team) {
    out += " team=" + *o.team;
  }
  if (o.unum) {
    out += fmt::format(" unum={}", *o.unum);
  }
  if (o.goalie) {
    out += " goalie";
  }
  auto field = [&](const char* name, const std::optional<double>& value) {
    if (value) {
      out += fmt::format(" {}={}", name, *value);
    }
  };
  field("dist", o.distance);
  field("dir", o.direction);
  field("dchg", o.dist_change);
  field("dirchg", o.dir_change);
  field("body", o.body_direction);
  field("head", o.head_direction);
  field("point", o.point_direction);
  if (o.tackling) {
    out += " t";
  }
  if (o.kicking) {
    out += " k";
  }
  return out;
}

std::string render(const See& s) {
  std::string out = fmt::format("time={}\n", s.time);
  for (const auto& object : s.objects) {
    out += render(object) + "\n";
  }
  return out;
}

TEST(SeeTest, ReadsTheRealV19Example) {
  auto parsed = see(
      "(see 0 ((f c) 10 0 0 0) ((f r t) 70.8 -29) ((f r b) 70.8 29) ((f g r b) 62.8 6) "
      "((g r) 62.8 0) ((f g r t) 62.8 -6) ((f p r b) 50.4 24) ((f p r c) 46.1 0) "
      "((f r b 30) 73.7 24) ((b) 1 0 0 0) ((p \"TeamA\" 2) 11 27 0 0 90 90) "
      "((p \"TeamB\" 1 goalie) 14.9 0 0 0 180 180) ((l r) 62.8 90))");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(render(*parsed),
            "time=0\n"
            "flag[f c] dist=10 dir=0 dchg=0 dirchg=0\n"
            "flag[f r t] dist=70.8 dir=-29\n"
            "flag[f r b] dist=70.8 dir=29\n"
            "flag[f g r b] dist=62.8 dir=6\n"
            "goal[g r] dist=62.8 dir=0\n"
            "flag[f g r t] dist=62.8 dir=-6\n"
            "flag[f p r b] dist=50.4 dir=24\n"
            "flag[f p r c] dist=46.1 dir=0\n"
            "flag[f r b 30] dist=73.7 dir=24\n"
            "ball[b] dist=1 dir=0 dchg=0 dirchg=0\n"
            "player[p] team=TeamA unum=2 dist=11 dir=27 dchg=0 dirchg=0 body=90 head=90\n"
            "player[p] team=TeamB unum=1 goalie dist=14.9 dir=0 dchg=0 dirchg=0 body=180 "
            "head=180\n"
            "line[l r] dist=62.8 dir=90\n");
}

TEST(SeeTest, ReadsEveryPlayerForm) {
  auto parsed = see(
      "(see 42 ((p \"T\" 3) 5.5 -10 0.11 -2.3 45 30 -60 t) ((p \"T\" 4) 5 1 0 0 0 0 k) "
      "((p \"T\") 25 12) ((p \"T\") 25 12 -90) ((p) 55 3) ((P) 1.2 -170) "
      "((p \"Opp\" 9 goalie) 8.2 4 0 0 10 20 -30))");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(render(*parsed),
            "time=42\n"
            "player[p] team=T unum=3 dist=5.5 dir=-10 dchg=0.11 dirchg=-2.3 body=45 head=30 "
            "point=-60 t\n"
            "player[p] team=T unum=4 dist=5 dir=1 dchg=0 dirchg=0 body=0 head=0 k\n"
            "player[p] team=T dist=25 dir=12\n"
            "player[p] team=T dist=25 dir=12 point=-90\n"
            "player[p] dist=55 dir=3\n"
            "player(close)[P] dist=1.2 dir=-170\n"
            "player[p] team=Opp unum=9 goalie dist=8.2 dir=4 dchg=0 dirchg=0 body=10 head=20 "
            "point=-30\n");
}

TEST(SeeTest, ReadsCloseObjectsAndLowQuality) {
  auto parsed = see(
      "(see 7 ((B) 0.5 180) ((F) 2.9 -120) ((G) 1.1 95) ((f c) -12) ((b) 3) ((p \"A\" 1) 40) "
      "((l b) 90) ((b) 4.25379 12 -0.12 0.3))");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(render(*parsed),
            "time=7\n"
            "ball(close)[B] dist=0.5 dir=180\n"
            "flag(close)[F] dist=2.9 dir=-120\n"
            "goal(close)[G] dist=1.1 dir=95\n"
            "flag[f c] dir=-12\n"
            "ball[b] dir=3\n"
            "player[p] team=A unum=1 dir=40\n"
            "line[l b] dir=90\n"
            "ball[b] dist=4.25379 dir=12 dchg=-0.12 dirchg=0.3\n");
}

TEST(SeeTest, ReadsLongNamesOfOldVersions) {
  auto parsed = see("(see 3 ((flag c) 10 0) ((goal r) 50 2) ((ball) 3 4) ((player Opp 2) 5 6) "
                    "((line t) 20 -80))");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(render(*parsed),
            "time=3\n"
            "flag[flag c] dist=10 dir=0\n"
            "goal[goal r] dist=50 dir=2\n"
            "ball[ball] dist=3 dir=4\n"
            "player[player] team=Opp unum=2 dist=5 dir=6\n"
            "line[line t] dist=20 dir=-80\n");
}

TEST(SeeTest, AcceptsAnEmptyView) {
  auto parsed = see("(see 12)");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->time, 12);
  EXPECT_TRUE(parsed->objects.empty());
}

TEST(SeeTest, RefusesMalformedObjects) {
  for (const char* text : {
           "(see)",
           "(see x)",
           "(see 1.5 ((b) 1 2))",
           "(sense_body 0)",
           "(see 0 (b) 1 2)",
           "(see 0 ((b)))",
           "(see 0 ((b) 1 2 3))",
           "(see 0 ((f c) 1 2 3 4 5))",
           "(see 0 ((x) 1 2))",
           "(see 0 ((f) 1 2))",
           "(see 0 ((b c) 1 2))",
           "(see 0 ((B x) 1 2))",
           "(see 0 ((p \"T\" 0) 1 2))",
           "(see 0 ((p \"T\" 2 keeper) 1 2))",
           "(see 0 ((p \"T\" 2) 1 2 3 4 5 6 7 8))",
           "(see 0 ((b) 1 2 x))",
           "(see 0 ((f \"c\") 1 2))",
           "(see 0 (() 1 2))",
       }) {
    sexpr::Document document;
    auto value = document.read_one(text);
    ASSERT_TRUE(value) << text;
    EXPECT_FALSE(parse_see(*value)) << text;
  }
}

}  // namespace
}  // namespace hamr::rcss::sensors
