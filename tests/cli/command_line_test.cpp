// Every hamrctl command maps to the API call the contract names: method,
// target with its query, and the JSON body built from the options.
#include "cli/command_line.hpp"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

namespace hamr::cli {
namespace {

using nlohmann::json;

Environment environment_of(std::map<std::string, std::string> values) {
  return [values](const std::string& name) -> std::optional<std::string> {
    const auto it = values.find(name);
    if (it == values.end()) {
      return std::nullopt;
    }
    return it->second;
  };
}

Invocation parse_ok(const std::vector<std::string>& args,
                    const Environment& environment = environment_of({})) {
  auto parsed = parse_command_line(args, environment);
  EXPECT_TRUE(parsed.has_value()) << (parsed ? "" : parsed.error().text);
  return parsed ? *parsed : Invocation{};
}

ParseStop parse_stop(const std::vector<std::string>& args) {
  auto parsed = parse_command_line(args, environment_of({}));
  EXPECT_FALSE(parsed.has_value());
  return parsed ? ParseStop{} : parsed.error();
}

void expect_request(const std::vector<std::string>& args, const std::string& method,
                    const std::string& target, const std::optional<json>& body = std::nullopt) {
  SCOPED_TRACE(::testing::PrintToString(args));
  const auto invocation = parse_ok(args);
  EXPECT_EQ(invocation.request.method, method);
  EXPECT_EQ(invocation.request.target, target);
  if (body) {
    ASSERT_TRUE(invocation.request.body.has_value());
    EXPECT_EQ(json::parse(*invocation.request.body), *body);
  } else {
    EXPECT_FALSE(invocation.request.body.has_value());
  }
}

TEST(CommandLineTest, MatchStartWithoutOptionsPostsAnEmptyObject) {
  expect_request({"match", "start"}, "POST", "/api/v1/matches", json::object());
  EXPECT_EQ(parse_ok({"match", "start"}).view, View::MatchCreated);
}

TEST(CommandLineTest, MatchStartPutsEveryOptionInTheBody) {
  expect_request(
      {"match",
       "start",
       "--left-name",
       "HAMR",
       "--left-arch",
       "hamr",
       "--right-name",
       "Reactive",
       "--right-arch",
       "reactive",
       "--players",
       "2",
       "--seed",
       "7",
       "--half-time",
       "30",
       "--realtime",
       "--option",
       "server::goal_width=20",
       "--option",
       "server::drop_ball_time=100",
       "--left-formation",
       "4-3-3",
       "--left-comm",
       "coordinator",
       "deliberator"},
      "POST", "/api/v1/matches",
      json{{"server",
            {{"synch_mode", false},
             {"half_time", 30},
             {"seed", 7},
             {"options", {{"server::goal_width", "20"}, {"server::drop_ball_time", "100"}}}}},
           {"left",
            {{"name", "HAMR"},
             {"architecture", "hamr"},
             {"players", 2},
             {"options",
              {{"formation", "4-3-3"}, {"comm_layers", {"coordinator", "deliberator"}}}}}},
           {"right", {{"name", "Reactive"}, {"architecture", "reactive"}, {"players", 2}}}});
}

TEST(CommandLineTest, MatchStartSidePlayersOverrideBoth) {
  expect_request({"match", "start", "--players", "3", "--right-players", "5"}, "POST",
                 "/api/v1/matches", json{{"left", {{"players", 3}}}, {"right", {{"players", 5}}}});
}

// Issue 12: a side may be a named team of the manager's teams file.
TEST(CommandLineTest, MatchStartNamesATeamOfTheTeamsFile) {
  expect_request({"match", "start", "--right", "helios"}, "POST", "/api/v1/matches",
                 json{{"right", {{"team", "helios"}}}});
  expect_request({"match", "start", "--left", "helios", "--left-name", "HELIOS-B", "--right",
                  "helios", "--players", "5"},
                 "POST", "/api/v1/matches",
                 json{{"left", {{"team", "helios"}, {"name", "HELIOS-B"}, {"players", 5}}},
                      {"right", {{"team", "helios"}, {"players", 5}}}});
  const auto stop = parse_stop({"match", "start", "--right", "helios", "--right-arch", "lma"});
  EXPECT_EQ(stop.code, ExitCode::Usage);
  EXPECT_NE(stop.text.find("helios is a team of the manager's teams file"), std::string::npos)
      << stop.text;
}

TEST(CommandLineTest, MatchListFiltersTheMatchesOfExternalTeams) {
  expect_request({"match", "list", "--architecture", "command"}, "GET",
                 "/api/v1/matches?architecture=command");
}

TEST(CommandLineTest, TeamListGetsTheNamedTeams) {
  expect_request({"team", "list"}, "GET", "/api/v1/teams");
  EXPECT_EQ(parse_ok({"team", "list"}).view, View::TeamList);
}

TEST(CommandLineTest, MatchStartServerKinds) {
  expect_request({"match", "start", "--rcssserver", "/usr/bin/rcssserver"}, "POST",
                 "/api/v1/matches",
                 json{{"server", {{"kind", "rcssserver"}, {"binary", "/usr/bin/rcssserver"}}}});
  expect_request({"match", "start", "--external", "10.0.0.2:6000"}, "POST", "/api/v1/matches",
                 json{{"server", {{"kind", "external"}, {"host", "10.0.0.2"}, {"port", 6000}}}});
}

TEST(CommandLineTest, MatchStartRefusesBadServerOptions) {
  EXPECT_EQ(parse_stop({"match", "start", "--rcssserver", "x", "--external", "h:1"}).code,
            ExitCode::Usage);
  EXPECT_EQ(parse_stop({"match", "start", "--external", "nohost"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"match", "start", "--external", "h:70000"}).code, ExitCode::Usage);
  const auto stop = parse_stop({"match", "start", "--option", "server::x"});
  EXPECT_EQ(stop.code, ExitCode::Usage);
  EXPECT_NE(stop.text.find("NAME=VALUE"), std::string::npos);
  EXPECT_EQ(parse_stop({"match", "start", "--players", "12"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"match", "start", "--left-arch", "trilearn"}).code, ExitCode::Usage);
}

TEST(CommandLineTest, MatchListQueryHasOnlyTheGivenFilters) {
  expect_request({"match", "list"}, "GET", "/api/v1/matches");
  expect_request(
      {"match", "list", "--status", "running", "--team", "HAMR 2", "--architecture", "hamr",
       "--limit", "5", "--offset", "10"},
      "GET", "/api/v1/matches?status=running&team=HAMR%202&architecture=hamr&limit=5&offset=10");
  EXPECT_EQ(parse_stop({"match", "list", "--limit", "0"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"match", "list", "--status", "done"}).code, ExitCode::Usage);
}

TEST(CommandLineTest, MatchShowAndStop) {
  expect_request({"match", "show", "4"}, "GET", "/api/v1/matches/4");
  expect_request({"match", "stop", "4"}, "POST", "/api/v1/matches/4/stop");
  EXPECT_EQ(parse_ok({"match", "stop", "4"}).view, View::MatchStopping);
  EXPECT_EQ(parse_stop({"match", "show", "x"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"match", "show", "0"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"match", "show"}).code, ExitCode::Usage);
}

TEST(CommandLineTest, RobotCommands) {
  expect_request({"robot", "list", "2"}, "GET", "/api/v1/matches/2/robots");
  expect_request({"robot", "kill", "2", "left-7"}, "POST", "/api/v1/matches/2/robots/left-7/kill");
  expect_request({"robot", "restart", "2", "right-11"}, "POST",
                 "/api/v1/matches/2/robots/right-11/restart");
  expect_request({"robot", "log", "2", "left-1"}, "GET", "/api/v1/matches/2/robots/left-1/log");
  expect_request({"robot", "log", "2", "left-1", "--tail", "20"}, "GET",
                 "/api/v1/matches/2/robots/left-1/log?tail=20");
  EXPECT_EQ(parse_ok({"robot", "log", "2", "left-1"}).view, View::Text);
}

TEST(CommandLineTest, RobotIdsAreCheckedBeforeAnyCall) {
  for (const char* bad : {"left-0", "left-12", "middle-3", "left", "left-", "left-07", "7"}) {
    SCOPED_TRACE(bad);
    EXPECT_EQ(parse_stop({"robot", "kill", "2", bad}).code, ExitCode::Usage);
  }
}

TEST(CommandLineTest, TaskInjectBodies) {
  expect_request({"task", "inject", "1", "--side", "left", "--kind", "mark", "--unum", "9"}, "POST",
                 "/api/v1/matches/1/tasks",
                 json{{"side", "left"}, {"kind", "mark"}, {"params", {{"unum", 9}}}});
  expect_request({"task",  "inject",     "1",      "--side",     "right", "--kind",
                  "guard", "--x",        "-30.5",  "--y",        "4",     "--radius",
                  "6",     "--priority", "2",      "--deadline", "300",   "--robots-needed",
                  "2",     "--robot",    "right-4"},
                 "POST", "/api/v1/matches/1/tasks",
                 json{{"side", "right"},
                      {"kind", "guard"},
                      {"params", {{"x", -30.5}, {"y", 4.0}, {"radius", 6.0}}},
                      {"priority", 2},
                      {"deadline_cycles", 300},
                      {"robots_needed", 2},
                      {"robot", "right-4"}});
  expect_request(
      {"task", "inject", "1", "--side", "left", "--kind", "goto", "--x", "1", "--y", "2"}, "POST",
      "/api/v1/matches/1/tasks",
      json{{"side", "left"}, {"kind", "goto"}, {"params", {{"x", 1.0}, {"y", 2.0}}}});
  expect_request(
      {"task", "inject", "1", "--side", "left", "--kind", "formation", "--name", "4-3-3"}, "POST",
      "/api/v1/matches/1/tasks",
      json{{"side", "left"}, {"kind", "formation"}, {"params", {{"name", "4-3-3"}}}});
  expect_request({"task", "inject", "1", "--side", "left", "--kind", "intercept"}, "POST",
                 "/api/v1/matches/1/tasks",
                 json{{"side", "left"}, {"kind", "intercept"}, {"params", json::object()}});
}

TEST(CommandLineTest, TaskInjectNeedsTheParametersOfItsKind) {
  const std::vector<std::string> base = {"task", "inject", "1", "--side", "left", "--kind"};
  const auto with = [&](std::vector<std::string> extra) {
    auto args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return parse_stop(args);
  };
  EXPECT_NE(with({"mark"}).text.find("needs --unum"), std::string::npos);
  EXPECT_NE(with({"pass_to"}).text.find("needs --unum"), std::string::npos);
  EXPECT_NE(with({"goto", "--x", "1"}).text.find("needs --x and --y"), std::string::npos);
  EXPECT_NE(with({"guard", "--x", "1", "--y", "1"}).text.find("needs --radius"), std::string::npos);
  EXPECT_NE(with({"play", "--unum", "3"}).text.find("needs --name"), std::string::npos);
  EXPECT_NE(with({"intercept", "--unum", "3"}).text.find("does not belong"), std::string::npos);
  EXPECT_NE(with({"mark", "--unum", "3", "--robot", "right-2"}).text.find("not on side left"),
            std::string::npos);
  EXPECT_EQ(with({"dance"}).code, ExitCode::Usage);
}

// Issue 13: the side comes from the robot, as the API takes it.
TEST(CommandLineTest, TaskInjectTakesTheSideFromTheRobot) {
  expect_request({"task", "inject", "1", "--robot", "left-3", "--kind", "intercept"}, "POST",
                 "/api/v1/matches/1/tasks",
                 json{{"kind", "intercept"}, {"params", json::object()}, {"robot", "left-3"}});
  EXPECT_NE(parse_stop({"task", "inject", "1", "--kind", "intercept"}).text.find(
                "needs --side, or --robot"),
            std::string::npos);
}

// Issue 13: ranges in the option's units, not CLI11's 0 to 1.8e308.
TEST(CommandLineTest, RangesAreSaidInTheOptionsUnits) {
  const auto half = parse_stop({"match", "start", "--half-time", "0"});
  EXPECT_EQ(half.code, ExitCode::Usage);
  EXPECT_NE(half.text.find("--half-time: 0 is not 1..3600 seconds"), std::string::npos) << half.text;
  EXPECT_EQ(half.text.find("179769"), std::string::npos) << half.text;
  EXPECT_NE(parse_stop({"match", "show", "0"}).text.find("0 is not 1 or more"), std::string::npos);
  EXPECT_NE(parse_stop({"robot", "log", "1", "left-1", "--tail", "0"}).text.find("1..10000 lines"),
            std::string::npos);
}

TEST(CommandLineTest, TaskListShowCancel) {
  expect_request({"task", "list", "3"}, "GET", "/api/v1/matches/3/tasks");
  expect_request({"task", "list", "3", "--side", "left", "--status", "awarded"}, "GET",
                 "/api/v1/matches/3/tasks?side=left&status=awarded");
  expect_request({"task", "show", "3", "5"}, "GET", "/api/v1/matches/3/tasks/5");
  expect_request({"task", "cancel", "3", "5"}, "DELETE", "/api/v1/matches/3/tasks/5");
}

TEST(CommandLineTest, HistoryKindsAndFilters) {
  for (const char* kind : {"events", "utilities", "bids", "awards", "messages"}) {
    SCOPED_TRACE(kind);
    expect_request({"history", "6", kind}, "GET", std::string("/api/v1/matches/6/") + kind);
    EXPECT_EQ(parse_ok({"history", "6", kind}).history_kind, kind);
  }
  expect_request(
      {"history", "6", "messages", "--robot", "left-4", "--from", "100", "--to", "200", "--kind",
       "bid", "--direction", "blocked", "--limit", "50", "--offset", "50", "--csv"},
      "GET",
      "/api/v1/matches/6/messages?robot=left-4&from=100&to=200&kind=bid&direction="
      "blocked&limit=50&offset=50&format=csv");
  EXPECT_EQ(parse_ok({"history", "6", "bids", "--csv"}).view, View::Text);
  EXPECT_EQ(parse_ok({"history", "6", "bids"}).view, View::History);
  EXPECT_EQ(parse_stop({"history", "6", "goals"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"history", "6", "events", "--from", "9", "--to", "3"}).code,
            ExitCode::Usage);
  EXPECT_EQ(parse_stop({"history", "6", "bids", "--direction", "sent"}).code, ExitCode::Usage);
}

TEST(CommandLineTest, HistoryExportAndMatchLogAreDownloads) {
  const auto exported = parse_ok({"history", "export", "6", "--what", "messages", "--direction",
                                  "heard", "--from", "10", "-o", "m.csv"});
  EXPECT_EQ(exported.view, View::Download);
  EXPECT_EQ(exported.request.target, "/api/v1/matches/6/messages?format=csv&from=10&direction=heard");
  EXPECT_EQ(exported.download.path, "m.csv");
  EXPECT_EQ(parse_stop({"history", "export", "6", "--what", "messages"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"history", "export", "6", "--what", "bids", "--direction", "sent", "-o",
                        "b.csv"}).code,
            ExitCode::Usage);
  EXPECT_EQ(parse_stop({"history", "6"}).code, ExitCode::Usage);
  const auto log = parse_ok({"match", "log", "4"});
  EXPECT_EQ(log.request.target, "/api/v1/matches/4/log.rcg");
  EXPECT_EQ(log.download.path, "match-4.rcg");
  EXPECT_FALSE(log.download.gzip);
  const auto rcl = parse_ok({"match", "log", "4", "--rcl", "--output", "x.rcl.gz"});
  EXPECT_EQ(rcl.request.target, "/api/v1/matches/4/log.rcl");
  EXPECT_TRUE(rcl.download.gzip);
}

TEST(CommandLineTest, SummaryHealthWatch) {
  expect_request({"summary", "8"}, "GET", "/api/v1/matches/8/summary");
  expect_request({"health"}, "GET", "/api/v1/health");
  const auto watch = parse_ok({"watch", "8", "--frames", "5", "--plain"});
  EXPECT_EQ(watch.view, View::Watch);
  EXPECT_EQ(watch.request.target, "/api/v1/matches/8");
  EXPECT_EQ(watch.watch.match, 8);
  EXPECT_EQ(watch.watch.frames, 5);
  EXPECT_TRUE(watch.watch.plain);
  EXPECT_FALSE(watch.watch.no_color);
}

TEST(CommandLineTest, GlobalOptionsGoBeforeOrAfterTheCommand) {
  const auto before =
      parse_ok({"--url", "http://10.1.1.1:9000", "--json", "--timeout", "2.5", "health"});
  EXPECT_EQ(before.globals.url, "http://10.1.1.1:9000");
  EXPECT_TRUE(before.globals.json);
  EXPECT_EQ(before.globals.timeout, std::chrono::milliseconds(2500));
  const auto after = parse_ok({"match", "list", "--json", "--token", "abc"});
  EXPECT_TRUE(after.globals.json);
  EXPECT_EQ(after.globals.token, "abc");
  EXPECT_EQ(parse_stop({"--url", "https://x", "health"}).code, ExitCode::Usage);
}

TEST(CommandLineTest, TokenComesFromOptionThenEnvironmentThenFile) {
  const auto env = environment_of({{"HAMR_TOKEN", "from-env"}, {"HAMR_URL", "http://h:1"}});
  EXPECT_EQ(parse_ok({"--token", "flag", "--token-file", "f", "health"}, env).globals.token,
            "flag");
  const auto from_env = parse_ok({"--token-file", "f", "health"}, env);
  EXPECT_EQ(from_env.globals.token, "from-env");
  EXPECT_FALSE(from_env.globals.token_file.has_value());
  EXPECT_EQ(from_env.globals.url, "http://h:1");
  const auto from_file = parse_ok({"--token-file", "f", "health"});
  EXPECT_FALSE(from_file.globals.token.has_value());
  EXPECT_EQ(from_file.globals.token_file, "f");
  EXPECT_EQ(parse_ok({"--url", "http://o:2", "health"}, env).globals.url, "http://o:2");
}

TEST(CommandLineTest, HelpIsNotAnErrorAndListsExitCodes) {
  const auto help = parse_stop({"--help"});
  EXPECT_EQ(help.code, ExitCode::Ok);
  EXPECT_NE(help.text.find("6  cannot connect"), std::string::npos);
  const auto sub = parse_stop({"task", "inject", "--help"});
  EXPECT_EQ(sub.code, ExitCode::Ok);
  EXPECT_NE(sub.text.find("--robots-needed"), std::string::npos);
}

TEST(CommandLineTest, UnknownOrMissingCommandsAreUsageErrors) {
  EXPECT_EQ(parse_stop({}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"dance"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"match"}).code, ExitCode::Usage);
  EXPECT_EQ(parse_stop({"match", "list", "--bogus"}).code, ExitCode::Usage);
}

}  // namespace
}  // namespace hamr::cli
