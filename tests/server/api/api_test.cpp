#include "server/api/api.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <zlib.h>

#include <boost/beast/http/field.hpp>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <tuple>

#include "server/api/history_csv_source.hpp"
#include "server/api/openapi_document.hpp"
#include "server/app/manager.hpp"
#include "server/net/event_hub.hpp"
#include "server/net/responses.hpp"
#include "server/net/router.hpp"
#include "server/store/recorder.hpp"
#include "server/store/telemetry_writer.hpp"
#include "tests/server/store/two_teams.hpp"

namespace hamr::server::api {
namespace {

namespace http = boost::beast::http;
using nlohmann::json;

constexpr const char* kToken = "secret-token";

// The API over a real Manager whose database holds one match a previous
// manager left running (so it is aborted at start-up) with telemetry of
// robot left-4 and two tasks, 1 awarded and 2 completed. No process is
// started by these tests.
class ApiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "hamr-api-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    db_ = (dir_ / "hamr.db").string();
    seed_database();
    open_manager();
  }

  void TearDown() override {
    api_.reset();
    manager_.reset();
    std::filesystem::remove_all(dir_);
  }

  // Stops the manager, runs `seed` on the database and opens a new manager
  // over it, as SetUp does.
  void reseed(const std::function<store::Result<void>(store::Recorder&)>& seed) {
    api_.reset();
    manager_.reset();
    {
      auto writer = store::TelemetryWriter::open(db_);
      ASSERT_TRUE(writer) << writer.error().message;
      auto seeded = (*writer)->call(seed).get();
      ASSERT_TRUE(seeded) << seeded.error().message;
    }
    open_manager();
  }

  // A manager over the test's database (no simulator or agent to run) and
  // its API, reads needing no token.
  void open_manager() {
    app::ManagerOptions options;
    options.db_path = db_;
    options.data_dir = dir_ / "data";
    options.sim_path = dir_ / "no-sim";
    options.agent_path = dir_ / "no-agent";
    options.threads = 1;
    auto manager = app::Manager::open(options, hub_);
    ASSERT_TRUE(manager) << manager.error();
    manager_ = std::move(*manager);
    make_api(false);
  }

  void make_api(bool token_for_reads) {
    api_ = std::make_unique<Api>(*manager_, ApiOptions{kToken, token_for_reads});
    router_ = net::Router();
    api_->install(router_);
  }

  void seed_database() {
    auto writer = store::TelemetryWriter::open(db_);
    ASSERT_TRUE(writer) << writer.error().message;
    auto seeded = (*writer)->call([](store::Recorder& recorder) -> store::Result<void> {
      auto match = store::testing::two_teams("HAMR", "hamr", "Reactive", "reactive");
      match.config = {{"left", {{"name", "HAMR"}}}};
      auto id = recorder.create_match(match);
      if (!id) {
        return tl::make_unexpected(id.error());
      }
      if (auto added = recorder.add_robot(*id, {{"left", 4}, "HAMR", false}); !added) {
        return added;
      }
      for (const char* line : {
               R"({"cycle":12,"event":"utility","robot":4,"target":3,"team":"HAMR","utility":75.0,"what":"task","wire":75})",
               R"({"cycle":12,"event":"bid","own":false,"robot":4,"task":3,"team":"HAMR","unum":6,"utility":80})",
               R"({"cycle":12,"event":"say","kind":"bid","layer":"coordinator","robot":4,"team":"HAMR","text":"c4Bid375"})",
               R"({"cycle":13,"event":"blocked","kind":"ball_status","layer":"coordinator","robot":4,"team":"HAMR","text":"d49494949"})",
               R"({"assignees":[6],"cycle":32,"event":"award","reassigned":false,"robot":4,"self":false,"task":3,"team":"HAMR"})",
               R"({"cycle":40,"event":"replan","layer":"deliberator","reason":"deadline","robot":4,"team":"HAMR"})"}) {
        if (auto ingested = recorder.ingest(*id, "left-4", line); !ingested) {
          return tl::make_unexpected(ingested.error());
        }
      }
      for (int task = 1; task <= 2; ++task) {
        store::NewTask row;
        row.side = "left";
        row.kind = "intercept";
        row.created_cycle = 20;
        if (auto created = recorder.create_task(*id, row); !created) {
          return tl::make_unexpected(created.error());
        }
      }
      for (const char* line : {
               R"({"assignees":[4],"cycle":33,"event":"task_state","from":"bidding","reassigned":false,"reason":"awarded","robot":4,"task":1,"team":"HAMR","to":"awarded"})",
               R"({"assignees":[],"cycle":38,"event":"task_state","from":"underway","reassigned":false,"reason":"completed by 4","robot":4,"task":2,"team":"HAMR","to":"completed"})"}) {
        if (auto ingested = recorder.ingest(*id, "left-4", line); !ingested) {
          return tl::make_unexpected(ingested.error());
        }
      }
      return recorder.add_event(*id, {50, std::nullopt, "goal", {{"side", "left"}}});
    });
    auto result = seeded.get();
    ASSERT_TRUE(result) << result.error().message;
  }

  net::Response call(http::verb method, const std::string& target, const std::string& body = "",
                     std::optional<std::string> token = std::nullopt) const {
    net::Request request;
    request.message.method(method);
    request.message.target(target);
    request.message.version(11);
    if (token) {
      request.message.set(http::field::authorization, "Bearer " + *token);
    }
    request.message.body() = body;
    request.message.prepare_payload();
    return router_.handle(request);
  }

  static json body_of(const net::Response& response) {
    return json::parse(response.body(), nullptr, false);
  }

  static std::string code_of(const net::Response& response) {
    const auto body = body_of(response);
    return body.is_object() && body.contains("error") ? body["error"].value("code", "") : "";
  }

  std::filesystem::path dir_;
  std::string db_;
  net::EventHub hub_;
  std::unique_ptr<app::Manager> manager_;
  std::unique_ptr<Api> api_;
  net::Router router_;
};

// A request target for a route pattern with its parameters filled in.
std::string concrete(std::string pattern, const std::string& id = "1") {
  for (const auto& [name, value] : {std::pair{std::string("{id}"), id},
                                    std::pair{std::string("{robot}"), std::string("left-4")},
                                    std::pair{std::string("{task}"), std::string("1")}}) {
    if (const auto at = pattern.find(name); at != std::string::npos) {
      pattern.replace(at, name.size(), value);
    }
  }
  return pattern;
}

TEST_F(ApiTest, HealthNeedsNoToken) {
  make_api(true);
  const auto response = call(http::verb::get, "/api/v1/health");
  EXPECT_EQ(response.result(), http::status::ok);
  EXPECT_EQ(body_of(response).dump(), R"({"matches_running":0,"status":"ok","version":"0.1.0"})");
  EXPECT_EQ(call(http::verb::get, "/api/v1/openapi.json").result(), http::status::ok);
}

TEST_F(ApiTest, OpenApiDocumentDescribesExactlyTheRoutes) {
  const auto document = json::parse(openapi_document());
  ASSERT_EQ(document.value("openapi", ""), "3.0.3");
  std::set<std::pair<std::string, std::string>> routes;
  for (const auto& route : api_->routes()) {
    routes.emplace(route.pattern, std::string(http::to_string(route.method)));
  }
  routes.emplace("/api/v1/stream", "GET");
  std::set<std::pair<std::string, std::string>> documented;
  for (const auto& [path, operations] : document["paths"].items()) {
    for (const auto& [method, operation] : operations.items()) {
      std::string upper = method;
      for (auto& c : upper) {
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      }
      documented.emplace(path, upper);
      EXPECT_TRUE(operation.contains("responses")) << path << " " << method;
    }
  }
  EXPECT_EQ(routes, documented);
  const auto served = call(http::verb::get, "/api/v1/openapi.json");
  EXPECT_EQ(served[http::field::content_type], "application/json");
  EXPECT_EQ(json::parse(served.body()), document);
}

TEST_F(ApiTest, EveryMutatingCallNeedsTheRightToken) {
  int checked = 0;
  for (const auto& route : api_->routes()) {
    if (route.access != Access::Write) {
      continue;
    }
    ++checked;
    const auto target = concrete(route.pattern);
    const auto missing = call(route.method, target, "{}");
    EXPECT_EQ(missing.result(), http::status::unauthorized) << target;
    EXPECT_EQ(code_of(missing), "auth.required") << target;
    const auto wrong = call(route.method, target, "{}", std::string("guess"));
    EXPECT_EQ(wrong.result(), http::status::unauthorized) << target;
    EXPECT_EQ(code_of(wrong), "auth.invalid") << target;
  }
  EXPECT_EQ(checked, 10);
}

// Issue 9: a token that was given is checked even where none is needed, so
// a client with a stale or mistyped token learns it at once.
TEST_F(ApiTest, AWrongTokenIsRefusedEvenWhereNoneIsNeeded) {
  for (const auto& route : api_->routes()) {
    if (route.access == Access::Write) {
      continue;
    }
    const auto wrong = call(route.method, concrete(route.pattern), "", std::string("guess"));
    EXPECT_EQ(wrong.result(), http::status::unauthorized) << route.pattern;
    EXPECT_EQ(code_of(wrong), "auth.invalid") << route.pattern;
    EXPECT_NE(call(route.method, concrete(route.pattern), "", std::string(kToken)).result(),
              http::status::unauthorized)
        << route.pattern;
  }
  net::Request upgrade;
  upgrade.message.method(http::verb::get);
  upgrade.message.target("/api/v1/stream?match=1&token=guess");
  const auto refused = api_->upgrade(upgrade);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().result(), http::status::unauthorized);
  EXPECT_EQ(code_of(refused.error()), "auth.invalid");
}

TEST_F(ApiTest, ReadsNeedTheTokenOnlyWhenNotBoundToLoopback) {
  EXPECT_EQ(call(http::verb::get, "/api/v1/matches").result(), http::status::ok);
  make_api(true);
  for (const auto& route : api_->routes()) {
    if (route.access == Access::Read) {
      EXPECT_EQ(code_of(call(route.method, concrete(route.pattern))), "auth.required")
          << route.pattern;
    }
  }
  EXPECT_EQ(call(http::verb::get, "/api/v1/matches", "", std::string(kToken)).result(),
            http::status::ok);
}

TEST_F(ApiTest, BadJsonWrongTypesAndOversizedBodies) {
  const auto bad = call(http::verb::post, "/api/v1/matches", "{\"left\":", std::string(kToken));
  EXPECT_EQ(bad.result(), http::status::bad_request);
  EXPECT_EQ(code_of(bad), "request.bad_json");
  const auto typed =
      call(http::verb::post, "/api/v1/matches", R"({"left":{"players":"3"}})", std::string(kToken));
  EXPECT_EQ(typed.result(), http::status::bad_request);
  EXPECT_EQ(body_of(typed)["error"]["details"].dump(),
            R"([{"field":"left.players","message":"must be an integer, not string"}])");
  const auto task = call(http::verb::post, "/api/v1/matches/1/tasks", R"({"kind":7})",
                         std::string(kToken));
  EXPECT_EQ(code_of(task), "request.invalid");
  const std::string huge(1024 * 1024 + 1, ' ');
  const auto large = call(http::verb::post, "/api/v1/matches", huge, std::string(kToken));
  EXPECT_EQ(large.result(), http::status::payload_too_large);
  EXPECT_EQ(code_of(large), "request.too_large");
  const auto query = call(http::verb::get, "/api/v1/matches?limit=5000");
  EXPECT_EQ(code_of(query), "request.invalid");
}

TEST_F(ApiTest, UnknownIdsAreNotFoundOnEveryMatchEndpoint) {
  for (const auto& route : api_->routes()) {
    if (route.pattern.find("{id}") == std::string::npos) {
      continue;
    }
    if (route.pattern.starts_with("/api/v1/experiments/")) {
      for (const char* id : {"999", "abc", "0"}) {
        const auto response =
            call(route.method, concrete(route.pattern, id), "{}", std::string(kToken));
        EXPECT_EQ(response.result(), http::status::not_found) << route.pattern << " " << id;
        EXPECT_EQ(code_of(response), "experiment.not_found") << route.pattern << " " << id;
      }
      continue;
    }
    const bool task_body = route.pattern.ends_with("/tasks");
    for (const char* id : {"999", "abc", "0"}) {
      const auto response =
          call(route.method, concrete(route.pattern, id),
               task_body ? R"({"side":"left","kind":"intercept"})" : "{}", std::string(kToken));
      EXPECT_EQ(response.result(), http::status::not_found) << route.pattern << " " << id;
      EXPECT_EQ(code_of(response), "match.not_found") << route.pattern << " " << id;
    }
  }
  EXPECT_EQ(code_of(call(http::verb::post, "/api/v1/matches/1/robots/left-9/kill", "",
                         std::string(kToken))),
            "robot.not_found");
  EXPECT_EQ(code_of(call(http::verb::post, "/api/v1/matches/1/robots/keeper/kill", "",
                         std::string(kToken))),
            "robot.not_found");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/tasks/7")), "task.not_found");
  EXPECT_EQ(code_of(call(http::verb::delete_, "/api/v1/matches/1/tasks/7", "",
                         std::string(kToken))),
            "task.not_found");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/tasks/100")), "task.not_found");
}

// The experiments list takes paging only, every problem at once; a plan
// body that is not JSON is bad_json like any other.
TEST_F(ApiTest, ExperimentRequestsAreValidatedBeforeAnythingRuns) {
  const auto bad = call(http::verb::get, "/api/v1/experiments?limit=0&offset=-1&status=x");
  EXPECT_EQ(bad.result(), http::status::bad_request);
  const auto refused = body_of(bad);
  std::vector<std::string> names;
  for (const auto& detail : refused["error"]["details"]) {
    names.push_back(detail.value("field", ""));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"limit", "offset", "status"})) << refused.dump();
  const auto empty = body_of(call(http::verb::get, "/api/v1/experiments?limit=5"));
  EXPECT_EQ(empty.value("total", -1), 0);
  EXPECT_EQ(empty.value("limit", -1), 5);
  EXPECT_EQ(code_of(call(http::verb::post, "/api/v1/experiments", "{plan", std::string(kToken))),
            "request.bad_json");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/experiments/1/report?x=1")),
            "request.invalid");
}

// The ready-made plans are documents a create takes as they are: the
// thesis' chapter V is 8 arms of 30 games, 240 in all.
TEST_F(ApiTest, ExperimentPlansListsTheReadyMadePlansAsDocuments) {
  const auto response = call(http::verb::get, "/api/v1/experiment-plans");
  EXPECT_EQ(response.result(), http::status::ok);
  const auto body = body_of(response);
  std::vector<std::string> names;
  for (const auto& plan : body["plans"]) {
    names.push_back(plan.value("name", ""));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"aa", "robustness", "thesis-ch5"}));
  const auto& thesis = body["plans"][2];
  ASSERT_EQ(thesis["arms"].size(), 8U);
  int games = 0;
  for (const auto& arm : thesis["arms"]) {
    games += arm.value("games", 0);
  }
  EXPECT_EQ(games, 240);
  EXPECT_EQ(thesis["studied"], "HAMR");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/experiment-plans?name=aa")),
            "request.invalid");
}

TEST_F(ApiTest, UnknownRoutesAndMethods) {
  const auto missing = call(http::verb::get, "/api/v1/nothing");
  EXPECT_EQ(missing.result(), http::status::not_found);
  EXPECT_EQ(code_of(missing), "route.not_found");
  const auto method = call(http::verb::put, "/api/v1/matches", "", std::string(kToken));
  EXPECT_EQ(method.result(), http::status::method_not_allowed);
  EXPECT_EQ(code_of(method), "method.not_allowed");
}

TEST_F(ApiTest, MatchLeftRunningIsAbortedAndCannotBeCommanded) {
  EXPECT_EQ(manager_->aborted_at_start(), 1);
  const auto match = body_of(call(http::verb::get, "/api/v1/matches/1"));
  EXPECT_EQ(match.value("status", ""), "aborted");
  const auto list = body_of(call(http::verb::get, "/api/v1/matches?status=aborted&team=HAMR"));
  EXPECT_EQ(list.value("total", -1), 1);
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches?status=running")).value("total", -1), 0);
  for (const char* target : {"/api/v1/matches/1/stop", "/api/v1/matches/1/robots/left-4/kill",
                             "/api/v1/matches/1/robots/left-4/restart"}) {
    const auto response = call(http::verb::post, target, "", std::string(kToken));
    EXPECT_EQ(response.result(), http::status::conflict) << target;
    EXPECT_EQ(code_of(response), "match.not_running") << target;
  }
  const auto task = call(http::verb::post, "/api/v1/matches/1/tasks",
                         R"({"side":"left","kind":"intercept"})", std::string(kToken));
  EXPECT_EQ(code_of(task), "match.not_running");
  const auto robots = body_of(call(http::verb::get, "/api/v1/matches/1/robots"));
  ASSERT_EQ(robots["items"].size(), 1U);
  EXPECT_EQ(robots["items"][0].value("id", ""), "left-4");
}

// Issue 9: a finished match showed its tasks underway and an aborted one
// bidding; DELETE on one answered 202 with a new completed→cancelled event.
TEST_F(ApiTest, TasksOfAMatchThatIsOverEndedWithItAndCannotBeCancelled) {
  const auto open = body_of(call(http::verb::get, "/api/v1/matches/1/tasks/1"));
  EXPECT_EQ(open.value("status", ""), "expired") << open.dump();
  EXPECT_EQ(open.value("end_reason", ""), "match aborted");
  EXPECT_EQ(open.value("final", false), true);
  EXPECT_EQ(open["events"].back().value("reason", ""), "match aborted");
  EXPECT_TRUE(open["events"].back()["robot"].is_null());
  const auto completed = body_of(call(http::verb::get, "/api/v1/matches/1/tasks/2"));
  EXPECT_EQ(completed.value("status", ""), "completed");
  EXPECT_EQ(completed.value("end_reason", ""), "completed by 4");
  for (const char* target : {"/api/v1/matches/1/tasks/1", "/api/v1/matches/1/tasks/2"}) {
    const auto response = call(http::verb::delete_, target, "", std::string(kToken));
    EXPECT_EQ(response.result(), http::status::conflict) << target;
    EXPECT_EQ(code_of(response), "match.not_running") << target;
  }
  const auto after = body_of(call(http::verb::get, "/api/v1/matches/1/tasks/2"));
  EXPECT_EQ(after["events"].size(), 1U) << after.dump();
  const auto summary = body_of(call(http::verb::get, "/api/v1/matches/1/summary"));
  EXPECT_EQ(summary["tasks"].value("expired", -1), 1);
  EXPECT_EQ(summary["tasks"].value("completed", -1), 1);
  EXPECT_EQ(summary["tasks"].value("cancelled", -1), 0);
}

// Issue 9: an aborted match's events went to cycle 61 and the match said 14.
TEST_F(ApiTest, AnAbortedMatchLastsToItsLastRecordedCycle) {
  // Telemetry of left-4 reaches cycle 40, the goal event cycle 50.
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches/1")).value("cycle", -1), 50);
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches/1/summary")).value("cycles", -1), 50);
  const auto aborted = body_of(call(http::verb::get, "/api/v1/matches/1/events?kind=match_aborted"));
  ASSERT_EQ(aborted.value("total", -1), 1);
  EXPECT_EQ(aborted["items"][0].value("cycle", -1), 50);
}

TEST_F(ApiTest, HistoryWithFiltersAndCsv) {
  const auto utilities = body_of(call(http::verb::get, "/api/v1/matches/1/utilities?robot=left-4"));
  ASSERT_EQ(utilities.value("total", -1), 1) << utilities.dump();
  EXPECT_EQ(utilities["items"][0].value("utility", 0.0), 75.0);
  const auto bids = body_of(call(http::verb::get, "/api/v1/matches/1/bids?from=13"));
  EXPECT_EQ(bids.value("total", -1), 0);
  const auto blocked =
      body_of(call(http::verb::get, "/api/v1/matches/1/messages?direction=blocked"));
  ASSERT_EQ(blocked.value("total", -1), 1);
  EXPECT_EQ(blocked["items"][0].value("kind", ""), "ball_status");
  const auto goals = body_of(call(http::verb::get, "/api/v1/matches/1/events?kind=goal"));
  EXPECT_EQ(goals.value("total", -1), 1);
  const auto awards = body_of(call(http::verb::get, "/api/v1/matches/1/awards?limit=1&offset=0"));
  EXPECT_EQ(awards.value("limit", -1), 1);
  const auto csv = call(http::verb::get, "/api/v1/matches/1/bids?format=csv&limit=100");
  EXPECT_EQ(csv.result(), http::status::ok);
  EXPECT_EQ(csv[http::field::content_type], "text/csv; charset=utf-8");
  EXPECT_EQ(csv.body().substr(0, csv.body().find("\r\n")), "cycle,robot,task,bidder,utility,own");
  const auto summary = body_of(call(http::verb::get, "/api/v1/matches/1/summary"));
  EXPECT_EQ(summary.value("match", 0), 1);
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/events?from=9&to=3")),
            "request.invalid");
  // Messages per side and layer of a window of cycles (a replay's traffic panel).
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches/1/message-counts?to=12")),
            json::parse(R"({"match":1,"from":0,"to":12,"messages":{
              "left":{"coordinator":{"sent":1,"heard":0,"blocked":0}},"right":{}}})"));
  const auto later = body_of(call(http::verb::get, "/api/v1/matches/1/message-counts?from=13"));
  EXPECT_EQ(later.value("to", -1), 1012);
  EXPECT_EQ(later["messages"]["left"]["coordinator"],
            json::parse(R"({"sent":0,"heard":0,"blocked":1})"));
  for (const char* bad : {"from=9&to=3", "from=0&to=1000", "from=-1", "cycle=3"}) {
    EXPECT_EQ(code_of(call(http::verb::get, std::string("/api/v1/matches/1/message-counts?") + bad)),
              "request.invalid")
        << bad;
  }
}

// The history page's plots read these (a 68836-cycle match's plot counted
// only the first 200000 of its 344108 sent messages when it paged the
// lists): every row in the bin of its cycle, one call however long the match.
TEST_F(ApiTest, SeriesCountEveryMessageAndTakeEachRobotsBestPerBin) {
  reseed([](store::Recorder& recorder) -> store::Result<void> {
    auto id = recorder.create_match(store::testing::two_teams("HAMR", "hamr", "Reactive", "reactive"));  // 2
    if (!id) return tl::make_unexpected(id.error());
    for (const auto& [robot, team] : {std::pair{store::RobotId{"left", 4}, "HAMR"},
                                      std::pair{store::RobotId{"right", 2}, "Reactive"}}) {
      if (auto added = recorder.add_robot(*id, {robot, team, false}); !added) return added;
    }
    const auto say = [](const char* event, const char* layer) {
      return json{{"event", event}, {"kind", "bid"}, {"layer", layer}, {"text", "t"}};
    };
    const auto utility = [](int target, double value) {
      return json{{"event", "utility"}, {"what", "task"}, {"target", target}, {"utility", value},
                  {"wire", 0}};
    };
    const json heard{{"event", "heard"}, {"kind", "bid"}, {"from", 6}, {"text", "t"},
                     {"decoded", true}};
    const std::tuple<const char*, int, json> lines[] = {
        {"left-4", 0, say("say", "coordinator")},    {"left-4", 2, say("say", "coordinator")},
        {"left-4", 3, say("say", "coordinator")},    {"left-4", 3, say("blocked", "coordinator")},
        {"left-4", 3, heard},                        {"right-2", 5, say("say", "deliberator")},
        {"left-4", 2499, say("say", "coordinator")}, {"left-4", 2, utility(1, 10.0)},
        {"left-4", 2, utility(2, 40.0)},             {"left-4", 3, utility(2, 20.0)},
        {"right-2", 5, utility(9, -1.5)},            {"left-4", 2499, utility(1, 7.0)},
    };
    for (auto [robot, cycle, line] : lines) {
      line.update({{"cycle", cycle}, {"robot", robot[0] == 'l' ? 4 : 2}, {"team", "HAMR"}});
      auto ingested = recorder.ingest(*id, robot, line.dump());
      if (!ingested) return tl::make_unexpected(ingested.error());
      if (!*ingested) return tl::make_unexpected(store::StoreError{"bad line", line.dump()});
    }
    return recorder.update_match(*id, {.status = "finished", .cycle = 2500});
  });
  // Width 3 is the narrowest for 2501 cycles (bins 0..833).
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches/2/message-series?width=3")),
            json::parse(R"({"match":2,"width":3,"direction":"sent","items":[
    {"bin":0,"cycle_from":0,"cycle_to":2,"side":"left","layer":"coordinator","count":2},
    {"bin":1,"cycle_from":3,"cycle_to":5,"side":"left","layer":"coordinator","count":1},
    {"bin":1,"cycle_from":3,"cycle_to":5,"side":"right","layer":"deliberator","count":1},
    {"bin":833,"cycle_from":2499,"cycle_to":2501,"side":"left","layer":"coordinator","count":1}
  ]})"));
  EXPECT_EQ(body_of(call(http::verb::get,
                         "/api/v1/matches/2/message-series?width=3&direction=blocked"))["items"],
            json::parse(R"([
    {"bin":1,"cycle_from":3,"cycle_to":5,"side":"left","layer":"coordinator","count":1}])"));
  EXPECT_EQ(body_of(call(http::verb::get,
                         "/api/v1/matches/2/message-series?width=3&direction=heard"))["items"],
            json::parse(R"([
    {"bin":1,"cycle_from":3,"cycle_to":5,"side":"left","layer":"none","count":1}])"));
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches/2/utility-series?width=3")),
            json::parse(R"({"match":2,"width":3,"items":[
    {"bin":0,"cycle_from":0,"cycle_to":2,"robot":"left-4","best":40.0},
    {"bin":1,"cycle_from":3,"cycle_to":5,"robot":"left-4","best":20.0},
    {"bin":1,"cycle_from":3,"cycle_to":5,"robot":"right-2","best":-1.5},
    {"bin":833,"cycle_from":2499,"cycle_to":2501,"robot":"left-4","best":7.0}]})"));
  // By default the console's 120 bins: 21 cycles each for cycles 0..2500.
  const auto whole = body_of(call(http::verb::get, "/api/v1/matches/2/message-series"));
  EXPECT_EQ(whole["width"], 21);
  std::int64_t sent = 0;
  for (const auto& item : whole["items"]) sent += item["count"].get<std::int64_t>();
  EXPECT_EQ(sent, body_of(call(http::verb::get,
                               "/api/v1/matches/2/messages?direction=sent&limit=1"))["total"]);
  EXPECT_EQ(whole["items"].back()["bin"], 119);
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches/2/utility-series"))["width"], 21);

  const auto narrow = body_of(call(http::verb::get, "/api/v1/matches/2/message-series?width=2"));
  EXPECT_EQ(narrow["error"]["details"], json::parse(R"([{"field":"width",
    "message":"must be at least 3: at most 1000 bins of cycles 0..2500"}])"));
  for (const char* bad :
       {"message-series?width=0", "message-series?width=x", "message-series?width=",
        "message-series?direction=said", "message-series?from=0", "utility-series?width=2",
        "utility-series?width=-3", "utility-series?direction=sent"}) {
    const auto refused = call(http::verb::get, std::string("/api/v1/matches/2/") + bad);
    EXPECT_EQ(refused.result(), http::status::bad_request) << bad;
    EXPECT_EQ(code_of(refused), "request.invalid") << bad;
  }
  for (const char* unknown : {"message-series?width=3", "utility-series?width=3"}) {
    EXPECT_EQ(code_of(call(http::verb::get, std::string("/api/v1/matches/9/") + unknown)),
              "match.not_found")
        << unknown;
  }
}

TEST_F(ApiTest, RobotLogTail) {
  std::filesystem::create_directories(dir_ / "data" / "matches" / "1");
  std::ofstream(dir_ / "data" / "matches" / "1" / "left-4.log") << "one\ntwo\nthree\n";
  const auto log = call(http::verb::get, "/api/v1/matches/1/robots/left-4/log?tail=2");
  EXPECT_EQ(log.result(), http::status::ok);
  EXPECT_EQ(log[http::field::content_type], "text/plain; charset=utf-8");
  EXPECT_EQ(log.body(), "two\nthree\n");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/robots/left-4/log?tail=0")),
            "request.invalid");
}

// The whole body of a response, streamed or not.
std::string drained(const net::Response& response) {
  if (!response.body().source) return response.body();
  std::string all;
  for (;;) {
    auto piece = response.body().source->next();
    if (!piece) {
      ADD_FAILURE() << piece.error();
      return all;
    }
    if (piece->empty()) return all;
    all.append(piece->data(), piece->size());
  }
}

std::string gunzipped(const std::string& compressed) {
  z_stream stream{};
  EXPECT_EQ(inflateInit2(&stream, 15 + 16), Z_OK);
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  stream.avail_in = static_cast<uInt>(compressed.size());
  std::string out(1 << 20, '\0');
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(inflate(&stream, Z_FINISH), Z_STREAM_END);
  out.resize(out.size() - stream.avail_out);
  inflateEnd(&stream);
  return out;
}

TEST_F(ApiTest, GameLogIsStreamedFromTheMatchFolderGzipWhenAccepted) {
  const auto folder = dir_ / "data" / "matches" / "1";
  std::filesystem::create_directories(folder);
  std::string rcg = "ULG5\n";
  for (int cycle = 0; cycle < 3000; ++cycle) rcg += "(show " + std::to_string(cycle) + " ((b) 0 0 0 0))\n";
  std::ofstream(folder / "HAMR-vs-Reactive.rcg", std::ios::binary) << rcg;
  std::ofstream(folder / "incomplete.rcg", std::ios::binary) << "ULG5\n";
  auto get = [this](const std::string& target, const char* encoding) {
    net::Request request;
    request.message.method(http::verb::get);
    request.message.target(target);
    request.message.version(11);
    if (encoding) request.message.set(http::field::accept_encoding, encoding);
    return router_.handle(request);
  };
  const auto plain = get("/api/v1/matches/1/log.rcg", nullptr);
  ASSERT_EQ(plain.result(), http::status::ok);
  ASSERT_NE(plain.body().source, nullptr) << "the log is streamed, not read into the response";
  EXPECT_EQ(plain[http::field::content_type], "application/octet-stream");
  EXPECT_EQ(plain[http::field::content_length], std::to_string(rcg.size()));
  EXPECT_EQ(plain[http::field::content_disposition], "attachment; filename=\"match-1.rcg\"");
  EXPECT_EQ(drained(plain), rcg);

  const auto gzip = get("/api/v1/matches/1/log.rcg", "br, gzip");
  ASSERT_EQ(gzip.result(), http::status::ok);
  EXPECT_EQ(gzip[http::field::content_encoding], "gzip");
  EXPECT_TRUE(gzip.chunked());
  const auto compressed = drained(gzip);
  EXPECT_LT(compressed.size(), rcg.size() / 4);
  EXPECT_EQ(gunzipped(compressed), rcg);

  // Only the log still being written: sent as it is so far, chunked.
  std::filesystem::remove(folder / "HAMR-vs-Reactive.rcg");
  const auto growing = get("/api/v1/matches/1/log.rcg", nullptr);
  EXPECT_TRUE(growing.chunked());
  EXPECT_EQ(drained(growing), "ULG5\n");
}

TEST_F(ApiTest, CsvWithoutLimitIsTheWholeListStreamedChunked) {
  const auto page = call(http::verb::get, "/api/v1/matches/1/events?format=csv&limit=1000");
  ASSERT_EQ(page.result(), http::status::ok);
  EXPECT_EQ(page.body().source, nullptr);
  const auto whole = call(http::verb::get, "/api/v1/matches/1/events?format=csv");
  ASSERT_EQ(whole.result(), http::status::ok);
  EXPECT_TRUE(whole.chunked());
  EXPECT_EQ(whole[http::field::content_type], "text/csv; charset=utf-8");
  EXPECT_EQ(drained(whole), page.body());
  // One row a chunk: the header and every row, in order, as the page has them.
  auto source = HistoryCsvSource::start(*manager_, 1, store::HistoryKind::Events, {}, 0, 1);
  ASSERT_TRUE(source);
  net::Response one_by_one = net::stream_response(http::status::ok, *source, "text/csv");
  EXPECT_EQ(drained(one_by_one), page.body());
  EXPECT_EQ(std::count(page.body().begin(), page.body().end(), '\n'), 4);  // header + 3 events
  const auto skipped = call(http::verb::get, "/api/v1/matches/1/events?format=csv&offset=2");
  EXPECT_EQ(drained(skipped), page.body().substr(0, page.body().find("\r\n") + 2) +
                                  page.body().substr(page.body().rfind("\r\n", page.body().size() - 3) + 2));
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/9/events?format=csv")),
            "match.not_found");
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches/1/events")).value("limit", 0), 100);
}

TEST_F(ApiTest, DeleteRemovesAMatchThatIsOverWithItsFolder) {
  const auto folder = dir_ / "data" / "matches" / "1";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "left-4.log") << "log\n";
  EXPECT_EQ(call(http::verb::delete_, "/api/v1/matches/1").result(), http::status::unauthorized);
  EXPECT_EQ(code_of(call(http::verb::delete_, "/api/v1/matches/1?force=1", "", kToken)),
            "request.invalid");
  const auto deleted = call(http::verb::delete_, "/api/v1/matches/1", "", kToken);
  EXPECT_EQ(deleted.result(), http::status::no_content);
  EXPECT_EQ(deleted.body(), "");
  EXPECT_FALSE(std::filesystem::exists(folder));
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1")), "match.not_found");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/messages")), "match.not_found");
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches")).value("total", -1), 0);
  EXPECT_EQ(code_of(call(http::verb::delete_, "/api/v1/matches/1", "", kToken)), "match.not_found");
}

// --keep-days at start-up and then on the manager's (here explicit) clock:
// matches that ended before the window go with their folders.
TEST_F(ApiTest, RetentionDeletesMatchesThatEndedBeforeTheWindow) {
  manager_.reset();
  api_.reset();
  {
    auto writer = store::TelemetryWriter::open(db_);
    ASSERT_TRUE(writer) << writer.error().message;
    for (const char* ended : {"2026-01-01T00:00:00Z", "2026-01-09T00:00:00Z"}) {
      auto created = (*writer)->call([ended](store::Recorder& recorder) -> store::Result<void> {
        auto id = recorder.create_match(store::testing::two_teams("A", "hamr", "B", "hamr"));
        if (!id) return tl::make_unexpected(id.error());
        return recorder.update_match(*id, {.status = "finished", .ended_at = std::string(ended)});
      }).get();
      ASSERT_TRUE(created) << created.error().message;
    }
  }
  std::filesystem::create_directories(dir_ / "data" / "matches" / "2");
  app::ManagerOptions options;
  options.db_path = db_;
  options.data_dir = dir_ / "data";
  options.sim_path = dir_ / "no-sim";
  options.agent_path = dir_ / "no-agent";
  options.threads = 1;
  options.keep_days = 7;
  std::tm tm{};
  tm.tm_year = 2026 - 1900;
  tm.tm_mday = 10;  // 2026-01-10, one day after match 3 ended, nine after match 2
  const auto jan_10 = std::chrono::system_clock::from_time_t(timegm(&tm));
  options.clock = [jan_10] { return jan_10; };
  auto manager = app::Manager::open(options, hub_);
  ASSERT_TRUE(manager) << manager.error();
  manager_ = std::move(*manager);
  make_api(false);
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/2")), "match.not_found");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "data" / "matches" / "2"));
  EXPECT_EQ(call(http::verb::get, "/api/v1/matches/3").result(), http::status::ok);
  // Match 1 ended when this test's manager aborted it (now): kept until
  // seven days after that.
  EXPECT_EQ(manager_->apply_retention(jan_10 + std::chrono::hours(24 * 20)),
            std::vector<std::int64_t>{3});
  const auto later = std::chrono::system_clock::now() + std::chrono::hours(24 * 8);
  EXPECT_EQ(manager_->apply_retention(later), std::vector<std::int64_t>{1});
}

TEST_F(ApiTest, AMissingGameLogIsLogNotFound) {
  const auto none = call(http::verb::get, "/api/v1/matches/1/log.rcg");
  EXPECT_EQ(none.result(), http::status::not_found);
  EXPECT_EQ(code_of(none), "log.not_found");
  EXPECT_NE(body_of(none)["error"].value("message", "").find("match 1 has no RCG game log"),
            std::string::npos);
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/log.rcl")), "log.not_found");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/7/log.rcg")), "match.not_found");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/log.rcg?tail=3")), "request.invalid");
}

// A replay page of the stored RCG: frames in the stream's shape, bounded
// pages with the next cycle, every query problem at once, a clear error
// for a log that cannot be read.
TEST_F(ApiTest, FramesReplayTheStoredGameLogPageByPage) {
  const auto folder = dir_ / "data" / "matches" / "1";
  std::filesystem::create_directories(folder);
  std::string rcg = "ULG5\n(server_param (goal_width 14.02))\n(playmode 0 kick_off_l)\n"
                    "(team 0 HAMR Reactive 0 0)\n";
  for (int cycle = 0; cycle < 20; ++cycle) {
    if (cycle == 1) rcg += "(playmode 1 play_on)\n";
    if (cycle == 12) rcg += "(team 12 HAMR Reactive 1 0)\n";
    rcg += "(show " + std::to_string(cycle) + " ((b) " + std::to_string(cycle) +
           " 2 0.5 0) ((l 1) 0 0x9 -50 0 0 0 45 10 (v h 90) (s 8000 1 1 130600) "
           "(c 0 0 0 0 0 0 0 0 0 0 0)))\n";
    rcg += "(msg " + std::to_string(cycle) + " 2 \"Recv HAMR_1: (turn 10)\")\n";
  }
  std::ofstream(folder / "HAMR_1-vs-Reactive_0.rcg", std::ios::binary) << rcg;

  const auto page = body_of(call(http::verb::get, "/api/v1/matches/1/frames?from=11&to=13"));
  EXPECT_EQ(page.value("match", 0), 1);
  EXPECT_EQ(page.value("from", -1), 11);
  EXPECT_EQ(page.value("to", -1), 13);
  EXPECT_EQ(page["next"], 14);
  ASSERT_EQ(page["frames"].size(), 3U) << page.dump();
  const auto& goal = page["frames"][1];
  EXPECT_EQ(goal.value("type", ""), "frame");
  EXPECT_EQ(goal.value("match", 0), 1);
  EXPECT_EQ(goal.value("cycle", 0), 12);
  EXPECT_EQ(goal.value("play_mode", ""), "play_on");
  EXPECT_EQ(goal["score"], (nlohmann::json{{"left", 1}, {"right", 0}}));
  EXPECT_EQ(goal["ball"], (nlohmann::json{{"x", 12.0}, {"y", 2.0}, {"vx", 0.5}, {"vy", 0.0}}));
  ASSERT_EQ(goal["players"].size(), 1U);
  EXPECT_EQ(goal["players"][0].value("side", ""), "left");
  EXPECT_TRUE(goal["players"][0].value("goalie", false));
  EXPECT_EQ(goal["players"][0].value("body", 0.0), 45.0);
  EXPECT_EQ(page["frames"][0]["score"]["left"], 0);

  const auto rest = body_of(call(http::verb::get, "/api/v1/matches/1/frames?from=15"));
  EXPECT_EQ(rest.value("to", -1), 314);
  EXPECT_EQ(rest["frames"].size(), 5U);
  EXPECT_TRUE(rest["next"].is_null());

  // A sample of the match: one frame every 5 cycles, a page of at most 1000 frames.
  const auto sampled = body_of(call(http::verb::get, "/api/v1/matches/1/frames?from=0&to=19&step=5"));
  EXPECT_EQ(sampled.value("step", 0), 5);
  std::vector<int> cycles;
  for (const auto& frame : sampled["frames"]) cycles.push_back(frame.value("cycle", -1));
  EXPECT_EQ(cycles, (std::vector<int>{0, 5, 10, 15}));
  EXPECT_EQ(body_of(call(http::verb::get, "/api/v1/matches/1/frames?step=10")).value("to", -1), 2999);
  const auto wide = body_of(call(http::verb::get, "/api/v1/matches/1/frames?from=0&to=10000&step=10"));
  EXPECT_EQ(wide["error"]["details"][0].value("message", ""), "must be an integer in 0..9999");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/frames?step=0")), "request.invalid");

  const auto bad = call(http::verb::get, "/api/v1/matches/1/frames?from=-1&to=x&speed=4");
  EXPECT_EQ(bad.result(), http::status::bad_request);
  const auto refused = body_of(bad);
  std::vector<std::string> fields;
  for (const auto& detail : refused["error"]["details"]) fields.push_back(detail.value("field", ""));
  EXPECT_EQ(fields, (std::vector<std::string>{"speed", "from", "to"})) << refused.dump();
  const auto too_long = body_of(call(http::verb::get, "/api/v1/matches/1/frames?from=5&to=1005"));
  EXPECT_EQ(too_long["error"]["details"][0].value("message", ""), "must be an integer in 5..1004");

  std::ofstream(folder / "HAMR_1-vs-Reactive_0.rcg", std::ios::binary)
      << "ULG5\n(show 0 ((b) 0 0 0 0))\n(show 1 ((b) broken))\n";
  const auto corrupt = call(http::verb::get, "/api/v1/matches/1/frames?from=0&to=5");
  EXPECT_EQ(corrupt.result(), http::status::internal_server_error);
  EXPECT_EQ(code_of(corrupt), "log.unreadable");
  EXPECT_EQ(body_of(corrupt)["error"].value("message", ""),
            "the game log of match 1 cannot be replayed: line 3: bad ball");

  std::filesystem::remove(folder / "HAMR_1-vs-Reactive_0.rcg");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/1/frames")), "log.not_found");
  EXPECT_EQ(code_of(call(http::verb::get, "/api/v1/matches/7/frames")), "match.not_found");
}

TEST_F(ApiTest, StreamUpgradeSubscribesToTheMatch) {
  const auto upgrade = [this](const std::string& target) {
    net::Request request;
    request.message.method(http::verb::get);
    request.message.target(target);
    return api_->upgrade(request);
  };
  const auto subscribed = upgrade("/api/v1/stream?match=1");
  ASSERT_TRUE(subscribed);
  EXPECT_EQ(subscribed->topics, std::vector<std::string>{"match/1"});
  ASSERT_EQ(subscribed->initial.size(), 1U);
  EXPECT_EQ(*subscribed->initial[0].text,
            R"({"cycle":50,"match":1,"score":{"left":0,"right":0},"status":"aborted","type":"status"})");
  const auto all = upgrade("/api/v1/stream");
  ASSERT_TRUE(all);
  EXPECT_EQ(all->topics, std::vector<std::string>{"all"});
  EXPECT_EQ(upgrade("/api/v1/stream?match=999").error().result(), http::status::not_found);
  EXPECT_EQ(upgrade("/api/v1/stream?match=x").error().result(), http::status::bad_request);
  EXPECT_EQ(upgrade("/api/v1/elsewhere").error().result(), http::status::not_found);
  EXPECT_FALSE(subscribed->telemetry_kinds) << "every telemetry kind unless asked otherwise";
  using Kinds = std::set<std::string, std::less<>>;
  EXPECT_EQ(upgrade("/api/v1/stream?match=1&telemetry=bid,award,bid").value().telemetry_kinds,
            (Kinds{"award", "bid"}));
  EXPECT_EQ(upgrade("/api/v1/stream?match=1&telemetry=bid%2Ctelemetry_overflow").value().telemetry_kinds,
            (Kinds{"bid", "telemetry_overflow"}));
  EXPECT_EQ(upgrade("/api/v1/stream?match=1&telemetry=").value().telemetry_kinds, Kinds{});
  for (const std::string& bad : std::vector<std::string>{"bid,,award", "Bid", "bid,", "b%22d", std::string(33, 'a')}) {
    const auto refused = upgrade("/api/v1/stream?match=1&telemetry=" + bad);
    ASSERT_FALSE(refused) << bad;
    EXPECT_EQ(refused.error().result(), http::status::bad_request) << bad;
    EXPECT_EQ(body_of(refused.error())["error"]["details"][0].value("field", ""), "telemetry") << bad;
  }
  make_api(true);
  EXPECT_EQ(upgrade("/api/v1/stream?match=1").error().result(), http::status::unauthorized);
  EXPECT_TRUE(upgrade(std::string("/api/v1/stream?match=1&token=") + kToken));
}

}  // namespace
}  // namespace hamr::server::api
