// hamrctl's `experiment` commands: the API call each one makes, and what
// `experiment run --wait` prints while it follows an experiment on the
// stream (a scripted transport; the clock advances a fixed step a call).
#include "cli/experiment_commands.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/app.hpp"
#include "cli/command_line.hpp"
#include "tests/cli/fake_terminal.hpp"
#include "tests/cli/fake_transport.hpp"

namespace hamr::cli {
namespace {

using nlohmann::json;
using testing::FakeTransport;
using testing::json_response;

Invocation experiment_invocation(const std::vector<std::string>& args) {
  auto parsed = parse_command_line(args, [](const std::string&) { return std::nullopt; });
  EXPECT_TRUE(parsed.has_value()) << (parsed ? "" : parsed.error().text);
  return parsed ? *parsed : Invocation{};
}

std::string experiment_usage(const std::vector<std::string>& args) {
  auto parsed = parse_command_line(args, [](const std::string&) { return std::nullopt; });
  EXPECT_FALSE(parsed.has_value());
  if (parsed) {
    return "";
  }
  EXPECT_EQ(parsed.error().code, ExitCode::Usage);
  return parsed.error().text;
}

TEST(ExperimentCommandLine, RunPostsThePlanWithTheOverridesGiven) {
  const auto only_plan = experiment_invocation({"experiment", "run", "--plan", "aa"});
  EXPECT_EQ(only_plan.request.method, "POST");
  EXPECT_EQ(only_plan.request.target, "/api/v1/experiments");
  EXPECT_EQ(json::parse(*only_plan.request.body), json({{"plan", "aa"}}));
  EXPECT_EQ(only_plan.view, View::Experiment);
  EXPECT_EQ(only_plan.experiment.action, ExperimentOptions::Action::Created);
  EXPECT_FALSE(only_plan.experiment.wait);

  const auto all = experiment_invocation({"experiment", "run", "--plan", "thesis-ch5", "--games", "30",
                             "--parallel", "2", "--half-time", "300", "--seed", "7", "--wait"});
  EXPECT_EQ(json::parse(*all.request.body),
            json({{"plan", "thesis-ch5"}, {"games", 30}, {"parallel", 2}, {"half_time", 300},
                  {"seed", 7}}));
  EXPECT_TRUE(all.experiment.wait);
}

TEST(ExperimentCommandLine, RunRefusesOutOfRangeOptionsAndNeedsAPlan) {
  EXPECT_NE(experiment_usage({"experiment", "run"}).find("--plan NAME or --plan-file FILE"),
            std::string::npos);
  EXPECT_NE(experiment_usage({"experiment", "run", "--plan", "aa", "--plan-file", "p.json"})
                .find("excludes"),
            std::string::npos);
  for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
           {"--games", "0"}, {"--games", "1001"}, {"--parallel", "0"}, {"--parallel", "17"},
           {"--half-time", "0"}, {"--seed", "-1"}, {"--seed", "2147483648"}}) {
    SCOPED_TRACE(option + " " + value);
    EXPECT_NE(experiment_usage({"experiment", "run", "--plan", "aa", option, value}).find(option),
              std::string::npos);
  }
}

TEST(ExperimentCommandLine, ListShowStopReport) {
  const auto list = experiment_invocation({"experiment", "list", "--limit", "5", "--offset", "10"});
  EXPECT_EQ(list.request.target, "/api/v1/experiments?limit=5&offset=10");
  EXPECT_EQ(list.experiment.action, ExperimentOptions::Action::List);
  EXPECT_EQ(experiment_invocation({"experiment", "list"}).request.target, "/api/v1/experiments");

  const auto plans = experiment_invocation({"experiment", "plans"});
  EXPECT_EQ(plans.request, (net::ApiRequest{"GET", "/api/v1/experiment-plans", std::nullopt}));
  EXPECT_EQ(plans.experiment.action, ExperimentOptions::Action::Plans);

  const auto show = experiment_invocation({"experiment", "show", "3"});
  EXPECT_EQ(show.request, (net::ApiRequest{"GET", "/api/v1/experiments/3", std::nullopt}));
  EXPECT_EQ(show.experiment.action, ExperimentOptions::Action::Details);

  const auto stop = experiment_invocation({"experiment", "stop", "3"});
  EXPECT_EQ(stop.request, (net::ApiRequest{"POST", "/api/v1/experiments/3/stop", std::nullopt}));
  EXPECT_EQ(stop.experiment.action, ExperimentOptions::Action::Stopping);

  const auto table = experiment_invocation({"experiment", "report", "3"});
  EXPECT_EQ(table.request.target, "/api/v1/experiments/3/report");
  EXPECT_EQ(table.view, View::Experiment);
  EXPECT_EQ(table.experiment.action, ExperimentOptions::Action::Report);
  const auto as_json = experiment_invocation({"experiment", "report", "3", "--format", "json"});
  EXPECT_EQ(as_json.request.target, "/api/v1/experiments/3/report");
  EXPECT_EQ(as_json.view, View::Text);
  const auto csv = experiment_invocation({"experiment", "report", "3", "--format", "csv"});
  EXPECT_EQ(csv.request.target, "/api/v1/experiments/3/report.csv");
  EXPECT_EQ(csv.view, View::Text);

  const auto html = experiment_invocation({"experiment", "report", "3", "--format", "html"});
  EXPECT_EQ(html.request.target, "/api/v1/experiments/3/report.html");
  EXPECT_EQ(html.view, View::Text);

  EXPECT_NE(experiment_usage({"experiment", "report", "3", "--format", "pdf"}).find("--format"),
            std::string::npos);
  EXPECT_NE(experiment_usage({"experiment", "show", "0"}).find("experiment"), std::string::npos);
  EXPECT_NE(experiment_usage({"experiment"}).find("subcommand"), std::string::npos);
}

TEST(ExperimentCommandLine, ImportPostsTheBundlesAsAbsolutePaths) {
  const auto into = experiment_invocation(
      {"experiment", "import", "/data/shard-0", "/data/shard-1", "--experiment", "5"});
  EXPECT_EQ(into.request.method, "POST");
  EXPECT_EQ(into.request.target, "/api/v1/experiments/import");
  EXPECT_EQ(json::parse(*into.request.body),
            json({{"bundles", {"/data/shard-0", "/data/shard-1"}}, {"experiment", 5}}));
  EXPECT_EQ(into.view, View::Experiment);
  EXPECT_EQ(into.experiment.action, ExperimentOptions::Action::Imported);
  // A relative path is taken from where hamrctl runs.
  const auto here = experiment_invocation({"experiment", "import", "bundles/./shard-0"});
  EXPECT_EQ(json::parse(*here.request.body),
            json({{"bundles", {(std::filesystem::current_path() / "bundles/shard-0").string()}}}));
  EXPECT_NE(experiment_usage({"experiment", "import"}).find("bundles"), std::string::npos);
  EXPECT_NE(experiment_usage({"experiment", "import", "/b", "--experiment", "0"})
                .find("--experiment"),
            std::string::npos);
}

TEST(ExperimentCommandLine, PlanFileIsReadIntoTheBodyBesideTheOverrides) {
  const auto path = std::string(::testing::TempDir()) + "hamrctl-plan-" +
                    std::to_string(::getpid()) + ".json";
  const json plan = {{"name", "mine"},
                     {"studied", "HAMR"},
                     {"arms",
                      {{{"games", 2},
                        {"left", {{"name", "HAMR"}, {"players", 3}}},
                        {"right", {{"name", "R"}, {"architecture", "reactive"}}}}}}};
  std::ofstream(path) << plan.dump(2);
  auto invocation =
      experiment_invocation({"experiment", "run", "--plan-file", path, "--parallel", "2"});
  EXPECT_EQ(invocation.experiment.plan_file, path);
  ASSERT_TRUE(load_plan_file(invocation).has_value());
  EXPECT_EQ(json::parse(*invocation.request.body), json({{"plan", plan}, {"parallel", 2}}));

  std::ofstream(path) << "[1, 2]";
  auto not_object = experiment_invocation({"experiment", "run", "--plan-file", path});
  const auto refused = load_plan_file(not_object);
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().find("not a JSON object"), std::string::npos) << refused.error();
  std::remove(path.c_str());
  auto missing = experiment_invocation({"experiment", "run", "--plan-file", path});
  ASSERT_FALSE(load_plan_file(missing).has_value());
  EXPECT_NE(load_plan_file(missing).error().find("cannot be read"), std::string::npos);

  // Any other command is left as it is.
  auto show = experiment_invocation({"experiment", "show", "3"});
  EXPECT_TRUE(load_plan_file(show).has_value());
  EXPECT_FALSE(show.request.body.has_value());
}

json experiment_object(const std::string& status, int finished, int running) {
  return {{"id", 4},
          {"name", "aa"},
          {"status", status},
          {"studied", "HAMR"},
          {"seed", 7},
          {"parallel", 2},
          {"error", nullptr},
          {"plan",
           {{"arms",
             {{{"name", "hamr-vs-hamr"},
               {"left", {{"name", "HAMR"}, {"architecture", "hamr"}}},
               {"right", {{"name", "HAMR-B"}, {"architecture", "hamr"}}}}}}}},
          {"progress",
           {{"games", 4},
            {"pending", 4 - finished - running},
            {"running", running},
            {"finished", finished},
            {"failed", 0},
            {"stopped", 0}}}};
}

std::string experiment_message(const std::string& status, int finished, int running, int experiment = 4) {
  json object = experiment_object(status, finished, running);
  return json({{"type", "experiment"},
               {"experiment", experiment},
               {"status", status},
               {"progress", object["progress"]}})
      .dump();
}

std::string report_body(const std::string& status) {
  json experiment = experiment_object(status, 4, 0);
  return json({{"experiment", experiment},
               {"statistic", "goal_diff"},
               {"arms",
                {{{"arm", 0}, {"name", "hamr-vs-hamr"}, {"n", 4}, {"mean", 0.5}, {"sd", 1.0}}}},
               {"comparisons", json::array()}})
      .dump();
}

class ExperimentRunTest : public ::testing::Test {
 protected:
  ExitCode run(const std::vector<std::string>& args) {
    App::Hooks hooks;
    hooks.transport = [this](const net::Url&, const std::optional<std::string>&,
                             std::chrono::milliseconds) -> std::unique_ptr<net::Transport> {
      return std::make_unique<FakeTransport>(script_);
    };
    hooks.environment = [](const std::string&) { return std::nullopt; };
    hooks.out_is_terminal = terminal_;
    hooks.clock = [this] {
      const auto now = now_;
      now_ += std::chrono::seconds(10);
      return now;
    };
    App app(std::move(hooks), out_, err_);
    return app.run(args);
  }

  FakeTransport::Script script_;
  bool terminal_ = false;
  std::chrono::steady_clock::time_point now_{};
  std::ostringstream out_;
  std::ostringstream err_;
};

TEST_F(ExperimentRunTest, WithoutWaitPrintsTheCreatedExperiment) {
  script_.responses.push_back(json_response(201, experiment_object("running", 0, 2).dump()));
  EXPECT_EQ(run({"experiment", "run", "--plan", "aa", "--games", "4"}), ExitCode::Ok);
  EXPECT_EQ(out_.str(), "experiment 4 aa running: 4 games in 1 arm, 2 at a time, seed 7\n");
  EXPECT_TRUE(script_.stream_targets.empty());
}

TEST_F(ExperimentRunTest, WaitFollowsTheStreamToTheEndThenPrintsTheReport) {
  script_.responses.push_back(json_response(201, experiment_object("running", 0, 0).dump()));
  script_.responses.push_back(json_response(200, experiment_object("running", 0, 2).dump()));
  script_.responses.push_back(json_response(200, report_body("finished")));
  script_.stream_messages = {
      R"({"type":"status","match":9,"status":"running"})",
      experiment_message("running", 1, 2, 5),  // another experiment's
      experiment_message("running", 1, 2),
      experiment_message("running", 2, 2),
      experiment_message("running", 4, 0),
      experiment_message("finished", 4, 0),
  };
  EXPECT_EQ(run({"experiment", "run", "--plan", "aa", "--wait"}), ExitCode::Ok) << err_.str();
  ASSERT_EQ(script_.stream_targets, std::vector<std::string>{"/api/v1/stream"});
  ASSERT_EQ(script_.requests.size(), 3U);
  EXPECT_EQ(script_.requests[1].target, "/api/v1/experiments/4");
  EXPECT_EQ(script_.requests[2].target, "/api/v1/experiments/4/report");
  const std::string text = out_.str();
  // The clock moves 10 s a reading: one game over 10 s after the wait
  // began, 3 left; then 2 over after 20 s, 2 left.
  EXPECT_NE(text.find("experiment 4: [....................] 0 of 4 games done, 2 running, 2 "
                      "pending, ETA -\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("experiment 4: [#####...............] 1 of 4 games done, 2 running, 1 "
                      "pending, ETA 30s\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("[##########..........] 2 of 4 games done, 2 running, 0 pending, ETA 20s\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("] 4 of 4 games done, 0 running, 0 pending, ETA 0s\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("experiment 4 aa finished (4 of 4 games done, 0 running, 0 pending)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("hamr-vs-hamr  4  0.50  1.00"), std::string::npos) << text;
  EXPECT_TRUE(err_.str().empty()) << err_.str();
}

TEST_F(ExperimentRunTest, OnATerminalTheProgressLineIsRedrawnInPlace) {
  terminal_ = true;
  script_.responses.push_back(json_response(201, experiment_object("running", 0, 0).dump()));
  script_.responses.push_back(json_response(200, experiment_object("running", 0, 2).dump()));
  script_.responses.push_back(json_response(200, report_body("finished")));
  script_.stream_messages = {experiment_message("running", 2, 2), experiment_message("finished", 4, 0)};
  EXPECT_EQ(run({"experiment", "run", "--plan", "aa", "--wait"}), ExitCode::Ok);
  testing::FakeTerminal screen;
  screen.feed(out_.str());
  std::istringstream shown(screen.screen());
  std::vector<std::string> lines;
  for (std::string line; std::getline(shown, line);) {
    lines.push_back(line);
  }
  ASSERT_GE(lines.size(), 2U) << screen.screen();
  EXPECT_EQ(lines[0], "experiment 4 aa running: 4 games in 1 arm, 2 at a time, seed 7");
  EXPECT_EQ(lines[1],
            "experiment 4: [####################] 4 of 4 games done, 0 running, 0 pending, ETA 0s");
}

TEST_F(ExperimentRunTest, AFailedExperimentExitsOtherWithItsError) {
  script_.responses.push_back(json_response(201, experiment_object("running", 0, 0).dump()));
  json failed = experiment_object("failed", 0, 0);
  failed["error"] = "no port block free";
  script_.responses.push_back(json_response(200, failed.dump()));
  json report = json::parse(report_body("failed"));
  report["experiment"]["error"] = "no port block free";
  script_.responses.push_back(json_response(200, report.dump()));
  EXPECT_EQ(run({"experiment", "run", "--plan", "aa", "--wait"}), ExitCode::Other);
  EXPECT_EQ(err_.str(), "error: experiment 4 failed: no port block free\n");
}

TEST_F(ExperimentRunTest, ABrokenStreamIsUnreachable) {
  script_.responses.push_back(json_response(201, experiment_object("running", 0, 0).dump()));
  script_.responses.push_back(json_response(200, experiment_object("running", 0, 2).dump()));
  script_.stream_messages = {experiment_message("running", 1, 2)};
  EXPECT_EQ(run({"experiment", "run", "--plan", "aa", "--wait"}), ExitCode::Unreachable);
  EXPECT_NE(err_.str().find("closed by the manager"), std::string::npos) << err_.str();
}

TEST_F(ExperimentRunTest, JsonWaitPrintsTheMessagesAndTheReportAsJsonLines) {
  script_.responses.push_back(json_response(201, experiment_object("running", 0, 0).dump()));
  script_.responses.push_back(json_response(200, experiment_object("running", 0, 2).dump()));
  script_.responses.push_back(json_response(200, report_body("finished")));
  script_.stream_messages = {experiment_message("running", 2, 2, 5), experiment_message("finished", 4, 0)};
  EXPECT_EQ(run({"--json", "experiment", "run", "--plan", "aa", "--wait"}), ExitCode::Ok);
  std::istringstream lines(out_.str());
  std::vector<json> parsed;
  for (std::string line; std::getline(lines, line);) {
    parsed.push_back(json::parse(line));
  }
  ASSERT_EQ(parsed.size(), 3U) << out_.str();
  EXPECT_EQ(parsed[0]["id"], 4);
  EXPECT_EQ(parsed[1]["type"], "experiment");
  EXPECT_EQ(parsed[1]["status"], "finished");
  EXPECT_EQ(parsed[2]["statistic"], "goal_diff");
}

TEST_F(ExperimentRunTest, ReportFormatsTableAndCsv) {
  script_.responses.push_back(json_response(200, report_body("finished")));
  EXPECT_EQ(run({"experiment", "report", "4"}), ExitCode::Ok);
  EXPECT_NE(out_.str().find("no arm reproduces a configuration"), std::string::npos) << out_.str();
  out_.str("");
  script_.responses.push_back(
      net::ApiResponse{200, "text/csv; charset=utf-8", "experiment,arm,arm_name\r\n4,0,hamr-vs-hamr\r\n"});
  EXPECT_EQ(run({"experiment", "report", "4", "--format", "csv"}), ExitCode::Ok);
  EXPECT_EQ(out_.str(), "experiment,arm,arm_name\r\n4,0,hamr-vs-hamr\r\n");
}

TEST_F(ExperimentRunTest, ReportAsHtmlWritesThePageAsServed) {
  const std::string page = "<!DOCTYPE html>\n<html><body><svg></svg></body></html>\n";
  script_.responses.push_back(net::ApiResponse{200, "text/html; charset=utf-8", page});
  EXPECT_EQ(run({"experiment", "report", "4", "--format", "html"}), ExitCode::Ok);
  ASSERT_EQ(script_.requests.size(), 1U);
  EXPECT_EQ(script_.requests[0].target, "/api/v1/experiments/4/report.html");
  EXPECT_EQ(out_.str(), page);
}

TEST_F(ExperimentRunTest, AnUnreadablePlanFileIsAUsageErrorAndNothingIsSent) {
  EXPECT_EQ(run({"experiment", "run", "--plan-file", "/nonexistent/plan.json"}), ExitCode::Usage);
  EXPECT_EQ(err_.str(), "error: --plan-file /nonexistent/plan.json: cannot be read\n");
  EXPECT_TRUE(script_.requests.empty());
}

TEST_F(ExperimentRunTest, StopOfAnExperimentThatIsOverIsRefused) {
  script_.responses.push_back(json_response(
      409, R"({"error":{"code":"experiment.not_running","message":"experiment 4 is finished"}})"));
  EXPECT_EQ(run({"experiment", "stop", "4"}), ExitCode::Refused);
  EXPECT_NE(err_.str().find("experiment.not_running"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace hamr::cli
