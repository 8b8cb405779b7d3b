#include "cli/render/team_views.hpp"

#include <gtest/gtest.h>

namespace hamr::cli::render {
namespace {

using nlohmann::json;

TEST(TeamViewsTest, ListSaysWhichBinaryIsMissing) {
  const auto list = json::parse(R"({"items":[
    {"name":"helios","binary":"/opt/helios/start.sh","binary_exists":false,
     "team":{"kind":"command","name":"HELIOS","players":11,"argv":["/opt/helios/start.sh"]}},
    {"name":"muted-lma","binary":null,"binary_exists":true,
     "team":{"name":"LMA","architecture":"lma","players":11,"options":{}}},
    {"name":"scripted","binary":"/bin/sh","binary_exists":true,
     "team":{"kind":"command","name":"Scripted","players":2,"argv":["/bin/sh"]}}]})");
  EXPECT_EQ(team_list(list),
            "NAME       TEAM      KIND     PLAYERS  BINARY\n"
            "helios     HELIOS    command       11  /opt/helios/start.sh (missing)\n"
            "muted-lma  LMA       lma           11  hamr-agent\n"
            "scripted   Scripted  command        2  /bin/sh\n");
}

TEST(TeamViewsTest, NoTeamsPointsAtTheTeamsFile) {
  EXPECT_EQ(team_list(json{{"items", json::array()}}),
            "no named teams (start hamr-manager with --teams FILE, see docs/opponents.md)\n");
}

}  // namespace
}  // namespace hamr::cli::render
