#include "server/api/match_request.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/server/api/error_details.hpp"

namespace hamr::server::api {
namespace {

using nlohmann::json;

TEST(MatchRequestTest, EmptyBodyGetsTheContractDefaults) {
  auto config = parse_match_request(json::object(), 77);
  ASSERT_TRUE(config) << config.error().message;
  EXPECT_EQ(config->kind, match::ServerKind::Embedded);
  EXPECT_TRUE(config->synch_mode);
  EXPECT_EQ(config->half_time, 300);
  EXPECT_EQ(config->seed, 77U);
  EXPECT_EQ(config->left.name, "HAMR");
  EXPECT_EQ(config->left.architecture, match::Architecture::Hamr);
  EXPECT_EQ(config->left.players, 11);
  EXPECT_EQ(config->right.name, "Reactive");
  EXPECT_EQ(config->right.architecture, match::Architecture::Reactive);
  EXPECT_EQ(config->right.players, 11);
  EXPECT_FALSE(config->left.formation);
  EXPECT_TRUE(config->left.coach);
  EXPECT_TRUE(config->right.coach);
}

TEST(MatchRequestTest, TheOnlineCoachIsOnUnlessTheTeamTurnsItOff) {
  auto config =
      parse_match_request(json::parse(R"({"left":{"name":"A","options":{"coach":false}}})"), 1);
  ASSERT_TRUE(config) << config.error().message;
  EXPECT_FALSE(config->left.coach);
  EXPECT_TRUE(config->right.coach);
  const json stored = config_to_json(*config);
  EXPECT_EQ(stored["left"]["options"], json::parse(R"({"coach":false})"));
  EXPECT_EQ(stored["right"]["options"], json::object());
  auto again = parse_match_request(stored, 1);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_FALSE(again->left.coach);
  auto bad = parse_match_request(json::parse(R"({"left":{"options":{"coach":"no"}}})"), 1);
  ASSERT_FALSE(bad);
  EXPECT_EQ(fields(bad.error()), std::vector<std::string>{"left.options.coach"});
}

TEST(MatchRequestTest, NormalisedConfigCarriesTheChosenSeed) {
  auto config = parse_match_request(
      json::parse(R"({"server":{"half_time":20,"options":{"server::audio_cut_dist":200}},
                      "left":{"name":"A","players":3,"options":{"formation":"4-3-3",
                      "comm_layers":["coordinator","deliberator"]}},
                      "right":{"name":"B","architecture":"hamr","players":3}})"),
      5);
  ASSERT_TRUE(config) << config.error().message;
  EXPECT_EQ(config_to_json(*config).dump(),
            R"({"left":{"architecture":"hamr","name":"A","options":{"comm_layers":)"
            R"(["coordinator","deliberator"],"formation":"4-3-3"},"players":3},)"
            R"("right":{"architecture":"hamr","name":"B","options":{},"players":3},)"
            R"("server":{"half_time":20,"kind":"embedded","options":)"
            R"({"server::audio_cut_dist":"200"},"seed":5,"synch_mode":true}})");
  auto again = parse_match_request(config_to_json(*config), 9);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(config_to_json(*again), config_to_json(*config));
  auto external = parse_match_request(
      json::parse(R"({"server":{"kind":"external","host":"10.0.0.2","port":6500}})"), 1);
  ASSERT_TRUE(external);
  auto external_again = parse_match_request(config_to_json(*external), 1);
  ASSERT_TRUE(external_again) << external_again.error().message;
  EXPECT_EQ(external_again->port, 6500);
}

TEST(MatchRequestTest, CollectsEveryFieldError) {
  auto config = parse_match_request(
      json::parse(R"({"server":{"half_time":0,"seed":-1,"synch_mode":"yes","kind":"other"},
                      "left":{"name":"way-too-long-team-name","architecture":"subsumption","players":12},
                      "right":{"name":"bad name!","players":"three"}})"),
      1);
  ASSERT_FALSE(config);
  EXPECT_EQ(config.error().status, 400U);
  EXPECT_EQ(config.error().code, "request.invalid");
  const auto names = fields(config.error());
  for (const char* field : {"server.kind", "server.synch_mode", "server.half_time", "server.seed",
                            "left.name", "left.architecture", "left.players", "right.name",
                            "right.players"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), field), names.end()) << field;
  }
  EXPECT_EQ(message_of(config.error(), "left.name"), "must be 1-15 characters of [A-Za-z0-9_-]");
  EXPECT_EQ(message_of(config.error(), "server.synch_mode"), "must be a boolean, not string");
  EXPECT_EQ(message_of(config.error(), "right.players"), "must be an integer, not string");
}

TEST(MatchRequestTest, TeamNamesMustDiffer) {
  auto config = parse_match_request(json::parse(R"({"left":{"name":"X"},"right":{"name":"X"}})"), 1);
  ASSERT_FALSE(config);
  EXPECT_EQ(fields(config.error()), std::vector<std::string>{"right.name"});
}

TEST(MatchRequestTest, BodyMustBeAnObjectWithKnownFields) {
  auto array = parse_match_request(json::array(), 1);
  ASSERT_FALSE(array);
  EXPECT_EQ(message_of(array.error(), "body"), "must be an object, not array");
  auto unknown = parse_match_request(json::parse(R"({"lefty":{},"left":{"colour":"red"}})"), 1);
  ASSERT_FALSE(unknown);
  EXPECT_EQ(fields(unknown.error()), (std::vector<std::string>{"lefty", "left.colour"}));
}

TEST(MatchRequestTest, ServerOptionsAreScalarServerOrPlayerKeys) {
  auto config = parse_match_request(
      json::parse(R"({"server":{"options":{"server::x":1,"player::y":true,"server::port":6000,
                      "coach::z":1,"server::Bad":1,"server::w":[1]}}})"),
      1);
  ASSERT_FALSE(config);
  EXPECT_EQ(fields(config.error()),
            (std::vector<std::string>{"server.options.coach::z", "server.options.server::Bad",
                                      "server.options.server::port", "server.options.server::w"}));
  EXPECT_EQ(message_of(config.error(), "server.options.server::port"), "is set by the manager");
}

// Issue 9: a token holder could make the simulator write its logs, read its
// landmarks or run its team commands wherever they chose.
TEST(MatchRequestTest, PathValuedServerOptionsAreRefused) {
  auto config = parse_match_request(
      json::parse(R"({"server":{"options":{"server::game_log_dir":"/anywhere",
                      "server::text_log_dir":"/tmp","server::keepaway_log_dir":"/tmp",
                      "server::landmark_file":"/etc/passwd","server::team_l_start":"sh x",
                      "server::game_log_fixed_name":"../../x","server::game_log_dated":true}}})"),
      1);
  ASSERT_FALSE(config);
  EXPECT_EQ(fields(config.error()),
            (std::vector<std::string>{
                "server.options.server::game_log_dir", "server.options.server::game_log_fixed_name",
                "server.options.server::keepaway_log_dir", "server.options.server::landmark_file",
                "server.options.server::team_l_start", "server.options.server::text_log_dir"}));
  EXPECT_EQ(message_of(config.error(), "server.options.server::landmark_file"),
            "names a file, folder or program: the manager owns the match folder");
}

TEST(MatchRequestTest, RcssserverNeedsAnExecutableBinary) {
  auto missing = parse_match_request(json::parse(R"({"server":{"kind":"rcssserver"}})"), 1);
  ASSERT_FALSE(missing);
  EXPECT_EQ(fields(missing.error()), std::vector<std::string>{"server.binary"});
  const auto plain = std::filesystem::temp_directory_path() /
                     ("hamr-not-executable-" + std::to_string(::getpid()));
  std::ofstream(plain) << "not a program\n";
  std::filesystem::permissions(plain, std::filesystem::perms::owner_read |
                                          std::filesystem::perms::owner_write);
  auto not_executable = parse_match_request(
      json{{"server", {{"kind", "rcssserver"}, {"binary", plain.string()}}}}, 1);
  std::filesystem::remove(plain);
  ASSERT_FALSE(not_executable);
  EXPECT_EQ(fields(not_executable.error()), std::vector<std::string>{"server.binary"});
  auto fine =
      parse_match_request(json::parse(R"({"server":{"kind":"rcssserver","binary":"/bin/sh"}})"), 1);
  ASSERT_TRUE(fine) << fine.error().message;
  EXPECT_EQ(fine->binary, "/bin/sh");
}

TEST(MatchRequestTest, ARelativeBinaryIsCheckedAndStoredAsTheRunnerWillRunIt) {
  // Issue 9: a relative binary passed the check against the manager's folder
  // and then failed to start from the match folder the server runs in.
  namespace fs = std::filesystem;
  const fs::path here = fs::current_path();
  const fs::path scratch =
      fs::temp_directory_path() / ("hamr-binary-test-" + std::to_string(::getpid()));
  fs::create_directories(scratch / "bin");
  const fs::path program = scratch / "bin" / "rcss";
  std::ofstream(program) << "#!/bin/sh\n";
  fs::permissions(program, fs::perms::owner_all);
  fs::current_path(scratch);
  const auto nested = parse_match_request(
      json{{"server", {{"kind", "rcssserver"}, {"binary", "bin/../bin/rcss"}}}}, 1);
  fs::current_path(scratch / "bin");
  const auto bare = parse_match_request(
      json{{"server", {{"kind", "rcssserver"}, {"binary", "rcss"}}}}, 1);
  fs::current_path(here);
  const auto elsewhere = parse_match_request(
      json{{"server", {{"kind", "rcssserver"}, {"binary", "bin/rcss"}}}}, 1);
  fs::remove_all(scratch);
  ASSERT_TRUE(nested) << nested.error().message;
  EXPECT_EQ(nested->binary, program.string());
  ASSERT_TRUE(bare) << bare.error().message;
  EXPECT_EQ(bare->binary, program.string());
  EXPECT_EQ(config_to_json(*bare)["server"]["binary"], program.string());
  ASSERT_FALSE(elsewhere);
  EXPECT_EQ(fields(elsewhere.error()), std::vector<std::string>{"server.binary"});
  EXPECT_EQ(message_of(elsewhere.error(), "server.binary"), "bin/rcss is not an executable file");
}

TEST(MatchRequestTest, OnlyAServerThatTakesASeedHasOne) {
  // Issue 9: rcssserver and external matches showed a seed no server took.
  const auto external = parse_match_request(json::parse(R"({"server":{"kind":"external"}})"), 9);
  ASSERT_TRUE(external) << external.error().message;
  EXPECT_FALSE(config_to_json(*external)["server"].contains("seed"));
  const auto embedded = parse_match_request(json::object(), 9);
  ASSERT_TRUE(embedded) << embedded.error().message;
  EXPECT_EQ(config_to_json(*embedded)["server"]["seed"], 9);
  const auto seeded = parse_match_request(
      json::parse(R"({"server":{"kind":"rcssserver","binary":"/bin/sh","seed":5}})"), 9);
  ASSERT_FALSE(seeded);
  EXPECT_EQ(fields(seeded.error()), std::vector<std::string>{"server.seed"});
  EXPECT_EQ(message_of(seeded.error(), "server.seed"),
            "only for kind embedded: hamr-sim takes a seed, rcssserver servers do not");
}

TEST(MatchRequestTest, HostAndPortOnlyForExternalServers) {
  auto external = parse_match_request(
      json::parse(R"({"server":{"kind":"external","host":"sim.lab","port":6100}})"), 1);
  ASSERT_TRUE(external) << external.error().message;
  EXPECT_EQ(external->host, "sim.lab");
  EXPECT_EQ(external->port, 6100);
  auto bad = parse_match_request(
      json::parse(R"({"server":{"kind":"external","host":"a b","port":70000}})"), 1);
  ASSERT_FALSE(bad);
  EXPECT_EQ(fields(bad.error()), (std::vector<std::string>{"server.port", "server.host"}));
  auto embedded = parse_match_request(json::parse(R"({"server":{"port":6100}})"), 1);
  ASSERT_FALSE(embedded);
  EXPECT_EQ(fields(embedded.error()), std::vector<std::string>{"server.port"});
}

TEST(MatchRequestTest, FormationsAndLayersMustBeKnown) {
  auto config = parse_match_request(
      json::parse(R"({"left":{"options":{"formation":"1-1-8","comm_layers":["coordinator","radio"]}}})"),
      1);
  ASSERT_FALSE(config);
  EXPECT_EQ(fields(config.error()),
            (std::vector<std::string>{"left.options.formation", "left.options.comm_layers"}));
}

}  // namespace
}  // namespace hamr::server::api
