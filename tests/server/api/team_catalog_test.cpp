#include "server/api/team_catalog.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "server/api/match_request.hpp"
#include "tests/server/api/error_details.hpp"

namespace hamr::server::api {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The canonical example of issue 12: HELIOS base's start.sh.
constexpr const char* kHelios =
    R"({"helios":{"kind":"command","name":"HELIOS","argv":["/opt/helios/start.sh","-t",)"
    R"("{team}","-h","{host}","-p","{port}"],"env":{"LD_LIBRARY_PATH":"/opt/helios/lib"}},)"
    R"("sh":{"kind":"command","argv":["/bin/sh","-c","exit 0"],"players":2},)"
    R"("muted-lma":{"name":"LMA","architecture":"lma","options":{"comm_layers":[]}}})";

TeamCatalog helios_catalog() {
  auto catalog = parse_team_catalog(json::parse(kHelios));
  EXPECT_TRUE(catalog) << catalog.error().message;
  return catalog ? *catalog : TeamCatalog{};
}

TEST(TeamCatalogTest, ListsItsTeamsWithWhetherTheirBinaryExists) {
  const auto catalog = helios_catalog();
  EXPECT_EQ(catalog.names(), (std::vector<std::string>{"helios", "muted-lma", "sh"}));
  const json listed = catalog.to_json();
  ASSERT_EQ(listed["items"].size(), 3U);
  const json& helios = listed["items"][0];
  EXPECT_EQ(helios["name"], "helios");
  EXPECT_EQ(helios["binary"], "/opt/helios/start.sh");
  EXPECT_EQ(helios["binary_exists"], false);
  EXPECT_EQ(helios["team"].dump(),
            R"({"argv":["/opt/helios/start.sh","-t","{team}","-h","{host}","-p","{port}"],)"
            R"("env":{"LD_LIBRARY_PATH":"/opt/helios/lib"},"kind":"command","name":"HELIOS",)"
            R"("players":11,"registered_as":"helios"})");
  // A hamr-agent entry runs the manager's own agent.
  EXPECT_EQ(listed["items"][1]["binary"], nullptr);
  EXPECT_EQ(listed["items"][1]["team"]["name"], "LMA");
  // The entry's name is the team name when none is given.
  EXPECT_EQ(listed["items"][2]["team"]["name"], "sh");
  EXPECT_EQ(listed["items"][2]["binary_exists"], true);
}

TEST(TeamCatalogTest, ANamedTeamPlaysInAMatchRequestWithItsSpecInline) {
  const auto catalog = helios_catalog();
  auto config = parse_match_request(json::parse(R"({"right":{"team":"helios"}})"), 3, catalog);
  ASSERT_TRUE(config) << config.error().message;
  ASSERT_TRUE(config->right.command);
  EXPECT_EQ(config->right.name, "HELIOS");
  EXPECT_EQ(config->right.players, 11);
  EXPECT_EQ(config->right.command->registered_as, "helios");
  EXPECT_EQ(config->right.command->argv.front(), "/opt/helios/start.sh");
  EXPECT_EQ(match::team_stack(config->right), "command");
  EXPECT_EQ(match::goalie_unum(config->right), std::nullopt);
  EXPECT_EQ(match::goalie_unum(config->left), match::kAgentGoalieUnum);
  // The stored config is complete: it reads back without the teams file.
  const json stored = config_to_json(*config);
  auto again = parse_match_request(stored, 3);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(config_to_json(*again), stored);
  // Name and size may be overridden, so HELIOS can play itself.
  auto both = parse_match_request(
      json::parse(R"({"left":{"team":"helios","name":"HELIOS-B","players":5},
                      "right":{"team":"helios"}})"),
      3, catalog);
  ASSERT_TRUE(both) << both.error().message;
  EXPECT_EQ(both->left.name, "HELIOS-B");
  EXPECT_EQ(both->left.players, 5);
  // A hamr-agent entry is an ordinary team.
  auto lma = parse_match_request(json::parse(R"({"right":{"team":"muted-lma"}})"), 3, catalog);
  ASSERT_TRUE(lma) << lma.error().message;
  EXPECT_FALSE(lma->right.command);
  EXPECT_EQ(lma->right.architecture, match::Architecture::Lma);
}

TEST(TeamCatalogTest, AnUnknownNameSaysWhichTeamsThereAre) {
  const auto catalog = helios_catalog();
  auto config = parse_match_request(
      json::parse(R"({"left":{"team":"cyrus","colour":"red"},"right":{"team":"helios"}})"), 3,
      catalog);
  ASSERT_FALSE(config);
  EXPECT_EQ(fields(config.error()), (std::vector<std::string>{"left.colour", "left.team"}));
  EXPECT_EQ(message_of(config.error(), "left.team"),
            "no team cyrus in the teams file (it has helios, muted-lma, sh)");
  auto none = parse_match_request(json::parse(R"({"right":{"team":"helios"}})"), 3);
  ASSERT_FALSE(none);
  EXPECT_EQ(message_of(none.error(), "right.team"),
            "no team helios (the manager was started without --teams)");
}

TEST(TeamCatalogTest, ABadCommandSpecIsRefusedWithEveryFieldError) {
  auto config = parse_match_request(
      json::parse(R"({"left":{"kind":"command","name":"bad name!","players":12,
                      "argv":["start.sh","-p","{prot}",3],"cwd":"relative",
                      "env":{"1X":"a","OK":"{teem}","N":5},"architecture":"lma"},
                      "right":{"kind":"robots","argv":[]}})"),
      1);
  ASSERT_FALSE(config);
  EXPECT_EQ(config.error().code, "request.invalid");
  EXPECT_EQ(fields(config.error()),
            (std::vector<std::string>{"left.architecture", "left.name", "left.players",
                                      "left.argv[2]", "left.argv[3]", "left.cwd", "left.env.1X",
                                      "left.env.N", "left.env.OK", "right.kind"}));
  EXPECT_EQ(message_of(config.error(), "left.argv[2]"),
            "{prot} is not a placeholder (use {host} {port} {coach_port} {olcoach_port} {team} "
            "{log_dir})");
  EXPECT_EQ(message_of(config.error(), "right.kind"),
            "must be agents (hamr-agent robots) or command (an external team)");
  auto relative = parse_match_request(
      json::parse(R"({"right":{"kind":"command","argv":["start.sh"]}})"), 1);
  ASSERT_FALSE(relative);
  EXPECT_EQ(fields(relative.error()), std::vector<std::string>{"right.argv[0]"});
  auto missing = parse_match_request(json::parse(R"({"right":{"kind":"command"}})"), 1);
  ASSERT_FALSE(missing);
  EXPECT_EQ(fields(missing.error()), std::vector<std::string>{"right.argv"});
  auto empty = parse_match_request(json::parse(R"({"right":{"kind":"command","argv":[]}})"), 1);
  ASSERT_FALSE(empty);
  EXPECT_EQ(message_of(empty.error(), "right.argv"), "must name the program at least");
}

TEST(TeamCatalogTest, ABadTeamsDocumentNamesEveryEntrysErrors) {
  auto catalog = parse_team_catalog(json::parse(
      R"({"ok":{"kind":"command","argv":["/bin/true"]},
          "bad name":{"kind":"command","argv":["/bin/true"]},
          "helios":{"kind":"command","argv":"start.sh"},
          "alias":{"team":"helios"},
          "a.very.long.entry.name":{"kind":"command","argv":["/bin/true"]}})"));
  ASSERT_FALSE(catalog);
  EXPECT_EQ(fields(catalog.error()),
            (std::vector<std::string>{"a.very.long.entry.name.name", "alias.team", "bad name",
                                      "helios.argv"}));
  auto array = parse_team_catalog(json::array());
  ASSERT_FALSE(array);
  EXPECT_EQ(message_of(array.error(), "teams"),
            "must be an object from team name to team spec, not array");
}

class TeamsFileTest : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove(path_); }
  void write(const std::string& text) { std::ofstream(path_) << text; }
  fs::path path_ = fs::temp_directory_path() /
                   ("hamr-teams-test-" + std::to_string(::getpid()) + ".json");
};

TEST_F(TeamsFileTest, LoadsAGoodFile) {
  write(kHelios);
  auto catalog = load_team_catalog(path_);
  ASSERT_TRUE(catalog) << catalog.error();
  EXPECT_NE(catalog->find("helios"), nullptr);
}

TEST_F(TeamsFileTest, ParsingErrorsSayFileLineAndField) {
  auto missing = load_team_catalog(path_);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error(), path_.string() + ": cannot be read");
  write("{\n  \"helios\": {\n    \"kind\": \"command\",\n    \"argv\": [\"/x\",]\n  }\n}\n");
  auto syntax = load_team_catalog(path_);
  ASSERT_FALSE(syntax);
  EXPECT_EQ(syntax.error().rfind(path_.string() + ": not JSON (line 4): ", 0), 0U)
      << syntax.error();
  write(R"({"helios":{"kind":"command","argv":["start.sh"],"players":0}})");
  auto fields = load_team_catalog(path_);
  ASSERT_FALSE(fields);
  EXPECT_EQ(fields.error(),
            path_.string() + ": helios.players: must be an integer in 1..11\n" + path_.string() +
                ": helios.argv[0]: must be an absolute path (the command runs in the match "
                "folder and no PATH is searched)");
}

}  // namespace
}  // namespace hamr::server::api
