// hamrctl end to end without the network: arguments in, a scripted
// transport answering, text and exit status out.
#include "cli/app.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/watch/terminal_keys.hpp"
#include "tests/cli/fake_terminal.hpp"
#include "tests/cli/fake_transport.hpp"

namespace hamr::cli {
namespace {

using testing::FakeTransport;
using testing::json_response;

constexpr const char* kRunningMatch =
    R"({"id":1,"status":"running","left":{"name":"HAMR","architecture":"hamr","score":0},)"
    R"("right":{"name":"Reactive","architecture":"reactive","score":0},"cycle":0,)"
    R"("play_mode":"before_kick_off"})";

std::string frame(int cycle) {
  return R"({"type":"frame","match":1,"cycle":)" + std::to_string(cycle) +
         R"(,"play_mode":"play_on","score":{"left":0,"right":0},"ball":{"x":0,"y":0},)"
         R"("players":[{"side":"left","unum":2,"x":-10.0,"y":0.0,"goalie":false}]})";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

class AppTest : public ::testing::Test {
 protected:
  // The stored history a replay reads beside its frames, empty unless given.
  void route_history(const std::string& tasks = "[]", const std::string& bids = "[]",
                     const std::string& awards = "[]", const std::string& events = "[]") {
    const auto list = [](const std::string& items) {
      const auto parsed = nlohmann::json::parse(items);
      return json_response(200, nlohmann::json{{"items", parsed}, {"total", parsed.size()}}.dump());
    };
    script_.routes["/api/v1/matches/1/tasks"] = list(tasks);
    script_.routes["/api/v1/matches/1/bids"] = list(bids);
    script_.routes["/api/v1/matches/1/awards"] = list(awards);
    script_.routes["/api/v1/matches/1/events"] = list(events);
  }

  // The targets asked for that start with `prefix`, in order.
  std::vector<std::string> targets(const std::string& prefix) const {
    std::vector<std::string> out;
    for (const auto& request : script_.requests) {
      if (request.target.rfind(prefix, 0) == 0) out.push_back(request.target);
    }
    return out;
  }

  ExitCode run(const std::vector<std::string>& args) {
    App::Hooks hooks;
    hooks.transport = [this](const net::Url& url, const std::optional<std::string>& token,
                             std::chrono::milliseconds timeout) -> std::unique_ptr<net::Transport> {
      url_ = url;
      token_ = token;
      timeout_ = timeout;
      return std::make_unique<FakeTransport>(script_);
    };
    hooks.environment = [this](const std::string& name) -> std::optional<std::string> {
      const auto it = environment_.find(name);
      return it == environment_.end() ? std::nullopt : std::optional<std::string>(it->second);
    };
    hooks.out_is_terminal = terminal_;
    if (keys_) {
      hooks.open_keys = [this]() -> std::unique_ptr<watch::KeyReader> {
        return std::make_unique<ScriptedKeys>(*this);
      };
    }
    hooks.local_token_files = local_token_files_;
    hooks.clock = [this] {
      const auto now = now_;
      now_ += tick_;
      return now;
    };
    hooks.sleep = [this](std::chrono::steady_clock::duration wait) {
      slept_.push_back(std::chrono::duration_cast<std::chrono::milliseconds>(wait));
      now_ += wait;
    };
    App app(std::move(hooks), out_, err_);
    return app.run(args);
  }

  // Keys pressed during a replay: each at the time given (the test's clock).
  struct Press {
    std::chrono::milliseconds at;
    char key;
  };
  // Answers wait() from presses_ on the test's clock.
  class ScriptedKeys final : public watch::KeyReader {
   public:
    explicit ScriptedKeys(AppTest& test) : test_(test) {}
    std::optional<char> wait(std::chrono::steady_clock::duration timeout) override {
      const auto until = test_.now_ + timeout;
      if (!test_.presses_.empty() &&
          std::chrono::steady_clock::time_point{} + test_.presses_.front().at <= until) {
        const auto press = test_.presses_.front();
        test_.presses_.erase(test_.presses_.begin());
        test_.now_ = std::max(test_.now_, std::chrono::steady_clock::time_point{} + press.at);
        return press.key;
      }
      test_.now_ = until;
      return std::nullopt;
    }

   private:
    AppTest& test_;
  };

  bool keys_ = false;
  std::vector<Press> presses_;
  FakeTransport::Script script_;
  std::map<std::string, std::string> environment_;
  bool terminal_ = false;
  std::vector<std::string> local_token_files_;
  std::chrono::steady_clock::time_point now_{};
  std::chrono::milliseconds tick_{0};
  std::vector<std::chrono::milliseconds> slept_;
  std::ostringstream out_;
  std::ostringstream err_;
  std::optional<net::Url> url_;
  std::optional<std::string> token_;
  std::chrono::milliseconds timeout_{0};
};

TEST_F(AppTest, HealthIsOneReadableLine) {
  script_.responses.push_back(
      json_response(200, R"({"status":"ok","version":"0.1.0","matches_running":2})"));
  EXPECT_EQ(run({"health"}), ExitCode::Ok);
  EXPECT_EQ(out_.str(), "manager ok, version 0.1.0, 2 matches running\n");
  EXPECT_EQ(err_.str(), "");
  ASSERT_EQ(script_.requests.size(), 1U);
  EXPECT_EQ(script_.requests[0], (net::ApiRequest{"GET", "/api/v1/health", std::nullopt}));
  EXPECT_EQ(url_, (net::Url{"127.0.0.1", 8080, ""}));
  EXPECT_EQ(timeout_, std::chrono::milliseconds(10000));
}

TEST_F(AppTest, JsonPrintsTheBodyAsItCame) {
  script_.responses.push_back(json_response(201, kRunningMatch));
  EXPECT_EQ(run({"--json", "match", "start", "--players", "2"}), ExitCode::Ok);
  EXPECT_EQ(out_.str(), std::string(kRunningMatch) + "\n");
  EXPECT_EQ(script_.requests[0].method, "POST");
}

TEST_F(AppTest, ApiErrorsGoToStderrWithTheirExitCode) {
  struct Case {
    int status;
    const char* body;
    ExitCode code;
    const char* printed;
  };
  const Case cases[] = {
      {404, R"({"error":{"code":"match.not_found","message":"no match 42"}})", ExitCode::NotFound,
       "error: match.not_found: no match 42\n"},
      {400,
       R"({"error":{"code":"request.invalid","message":"bad match","details":[{"field":"left.name","message":"too long"}]}})",
       ExitCode::Refused, "error: request.invalid: bad match\n  left.name: too long\n"},
      {409, R"({"error":{"code":"task.limit","message":"no task id left"}})", ExitCode::Refused,
       "error: task.limit: no task id left\n"},
      {401, R"({"error":{"code":"auth.required","message":"token needed"}})", ExitCode::Auth,
       "error: auth.required: token needed\n  pass the manager's token: --token TOKEN, "
       "HAMR_TOKEN=TOKEN or --token-file FILE (a manager writes it to <db dir>/hamr-token; "
       "scripts/run's is data/hamr-token, which hamrctl run from the repository reads by "
       "itself)\n"},
      {503, R"({"error":{"code":"server.busy","message":"no free port block"}})",
       ExitCode::ServerError, "error: server.busy: no free port block\n"},
      {405, R"({"error":{"code":"method.not_allowed","message":"GET only"}})", ExitCode::Other,
       "error: method.not_allowed: GET only\n"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.status);
    out_.str("");
    err_.str("");
    script_.responses.push_back(json_response(c.status, c.body));
    EXPECT_EQ(run({"match", "show", "42"}), c.code);
    EXPECT_EQ(err_.str(), c.printed);
    EXPECT_EQ(out_.str(), "");
  }
}

TEST_F(AppTest, MatchLogAndHistoryExportSaveTheBodyToAFile) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hamrctl-app-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto rcg = (dir / "one.rcg.gz").string();
  script_.responses.push_back(net::ApiResponse{200, "application/octet-stream", "GZIPPED"});
  EXPECT_EQ(run({"match", "log", "1", "-o", rcg}), ExitCode::Ok);
  EXPECT_EQ(script_.requests.back().target, "/api/v1/matches/1/log.rcg");
  EXPECT_EQ(script_.download_gzip.back(), true);
  EXPECT_EQ(out_.str(), "saved match 1's log.rcg to " + rcg + " (7 bytes, gzip)\n");
  std::ifstream in(rcg, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "GZIPPED");

  out_.str("");
  const auto csv = (dir / "messages.csv").string();
  script_.responses.push_back(net::ApiResponse{200, "text/csv", "cycle,robot\r\n1,left-1\r\n"});
  EXPECT_EQ(run({"history", "export", "1", "--what", "messages", "--robot", "left-1", "-o", csv}),
            ExitCode::Ok);
  EXPECT_EQ(script_.requests.back().target,
            "/api/v1/matches/1/messages?format=csv&robot=left-1");
  EXPECT_EQ(script_.download_gzip.back(), false);
  EXPECT_EQ(out_.str(), "saved match 1's messages to " + csv + " (23 bytes)\n");

  script_.responses.push_back(json_response(
      404, R"({"error":{"code":"log.not_found","message":"match 2 has no RCG game log"}})"));
  EXPECT_EQ(run({"match", "log", "2", "--rcl", "-o", (dir / "two.rcl").string()}),
            ExitCode::NotFound);
  EXPECT_EQ(script_.requests.back().target, "/api/v1/matches/2/log.rcl");
  EXPECT_EQ(err_.str(), "error: log.not_found: match 2 has no RCG game log\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "two.rcl"));
  std::filesystem::remove_all(dir);
}

TEST_F(AppTest, MatchDeleteSaysSoAndARunningMatchIsRefused) {
  script_.responses.push_back(net::ApiResponse{204, "", ""});
  EXPECT_EQ(run({"match", "delete", "3"}), ExitCode::Ok);
  EXPECT_EQ(script_.requests.back(), (net::ApiRequest{"DELETE", "/api/v1/matches/3", std::nullopt}));
  EXPECT_EQ(out_.str(), "match 3 deleted\n");
  script_.responses.push_back(json_response(
      409, R"({"error":{"code":"match.running","message":"match 4 is running: stop it first"}})"));
  EXPECT_EQ(run({"match", "delete", "4"}), ExitCode::Refused);
  EXPECT_EQ(err_.str(), "error: match.running: match 4 is running: stop it first\n");
}

// Issue 13: --wait follows the match on the stream with a progress line
// (cycle, score, ETA on the injected clock), then prints the summary.
TEST_F(AppTest, MatchStartWaitShowsProgressThenTheSummary) {
  tick_ = std::chrono::seconds(1);
  script_.responses.push_back(json_response(
      201, R"({"id":5,"status":"starting","left":{"name":"HAMR","architecture":"hamr"},)"
           R"("right":{"name":"Reactive","architecture":"reactive"},)"
           R"("config":{"server":{"half_time":10,"seed":7}}})"));
  script_.responses.push_back(json_response(
      200, R"({"match":5,"status":"finished","score":{"left":2,"right":1},"cycles":200,)"
           R"("messages":{"left":{},"right":{}},"tasks":{"injected":0},"kills":[],)"
           R"("agreement":{},"telemetry":{"stored":10,"dropped":0}})"));
  const auto framed = [](int cycle, int left) {
    return R"({"type":"frame","match":5,"cycle":)" + std::to_string(cycle) +
           R"(,"play_mode":"play_on","score":{"left":)" + std::to_string(left) +
           R"(,"right":0},"ball":{"x":0,"y":0},"players":[]})";
  };
  script_.stream_messages = {R"({"type":"status","match":5,"status":"running","cycle":0,"score":{"left":0,"right":0}})",
                             framed(20, 0), framed(40, 0), framed(100, 1), framed(101, 1),
                             R"({"type":"status","match":5,"status":"finished","cycle":200,"score":{"left":2,"right":1}})"};
  EXPECT_EQ(run({"match", "start", "--half-time", "10", "--wait"}), ExitCode::Ok);
  EXPECT_EQ(script_.stream_targets, std::vector<std::string>{"/api/v1/stream?match=5&telemetry="});
  ASSERT_EQ(script_.requests.size(), 2U);
  EXPECT_EQ(script_.requests[1].target, "/api/v1/matches/5/summary");
  const auto text = out_.str();
  EXPECT_EQ(text.rfind("match 5 starting: HAMR (hamr) vs Reactive (reactive), seed 7\n", 0), 0U)
      << text;
  // 20 cycles a second on the clock: at cycle 40, 160 to go is 8 s.
  EXPECT_NE(text.find("cycle 40/200 (0:04)  HAMR 0 : 0 Reactive  ETA 0:08\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("cycle 100/200 (0:10)  HAMR 1 : 0 Reactive  ETA"), std::string::npos) << text;
  EXPECT_EQ(text.find("cycle 101/200"), std::string::npos) << "one line a tenth when not a terminal";
  EXPECT_NE(text.find("cycle 200/200 (0:20)  HAMR 2 : 1 Reactive  ETA 0:00\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("match      5  finished"), std::string::npos) << text;

  // A match that fails: its summary, and exit 1.
  out_.str("");
  script_.requests.clear();
  script_.responses.push_back(json_response(201, R"({"id":6,"status":"starting"})"));
  script_.responses.push_back(json_response(200, R"({"match":6,"status":"failed"})"));
  script_.stream_messages = {R"({"type":"status","match":6,"status":"failed","cycle":0})"};
  EXPECT_EQ(run({"match", "start", "--wait"}), ExitCode::Other);
}

// On a terminal the progress line is redrawn in place and erased to its
// end, so a shorter line (the ETA from "-" to a time and back) leaves nothing.
TEST_F(AppTest, MatchStartWaitRedrawsItsProgressLineInPlaceOnATerminal) {
  terminal_ = true;
  tick_ = App::kRedrawInterval;
  script_.responses.push_back(json_response(
      201, R"({"id":7,"status":"starting","left":{"name":"LongTeamNameX"},)"
           R"("right":{"name":"R"},"config":{"server":{"half_time":10}}})"));
  script_.responses.push_back(json_response(200, R"({"match":7,"status":"finished"})"));
  script_.stream_messages = {
      R"({"type":"frame","match":7,"cycle":150,"score":{"left":11,"right":0}})",
      R"({"type":"frame","match":7,"cycle":160,"score":{"left":11,"right":0}})",
      R"({"type":"status","match":7,"status":"finished","cycle":200,"score":{"left":1,"right":0}})"};
  EXPECT_EQ(run({"match", "start", "--wait"}), ExitCode::Ok);
  testing::FakeTerminal screen;
  screen.feed(out_.str());
  const auto text = screen.screen();
  EXPECT_NE(text.find("\ncycle 200/200 (0:20)  LongTeamNameX 1 : 0 R  ETA 0:00\nmatch "),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("cycle 160"), std::string::npos) << text;
}

TEST_F(AppTest, NoManagerIsExitSix) {
  script_.responses.push_back(tl::make_unexpected(
      net::TransportError{net::TransportError::Kind::Connect,
                          "cannot connect to 127.0.0.1:8080: Connection refused",
                          {}}));
  EXPECT_EQ(run({"match", "list"}), ExitCode::Unreachable);
  EXPECT_EQ(err_.str(), "error: cannot connect to 127.0.0.1:8080: Connection refused\n");
}

TEST_F(AppTest, UsageErrorsMakeNoCall) {
  EXPECT_EQ(run({"robot", "kill", "1", "goalie"}), ExitCode::Usage);
  EXPECT_TRUE(script_.requests.empty());
  EXPECT_NE(err_.str().find("left-N or right-N"), std::string::npos) << err_.str();
}

TEST_F(AppTest, HelpGoesToStdout) {
  EXPECT_EQ(run({"--help"}), ExitCode::Ok);
  EXPECT_NE(out_.str().find("Exit status:"), std::string::npos);
  EXPECT_EQ(err_.str(), "");
}

TEST_F(AppTest, AnswerThatIsNotJsonIsExitOne) {
  script_.responses.push_back(net::ApiResponse{200, "text/html", "<html>"});
  EXPECT_EQ(run({"match", "list"}), ExitCode::Other);
  EXPECT_NE(err_.str().find("not JSON"), std::string::npos);
}

TEST_F(AppTest, TextBodiesArePrintedAsTheyAre) {
  script_.responses.push_back(net::ApiResponse{200, "text/plain", "line 1\nline 2"});
  EXPECT_EQ(run({"robot", "log", "1", "left-2", "--tail", "2"}), ExitCode::Ok);
  EXPECT_EQ(out_.str(), "line 1\nline 2\n");
}

TEST_F(AppTest, TokenFromTheEnvironmentOrAFile) {
  environment_["HAMR_TOKEN"] = "env-token";
  environment_["HAMR_URL"] = "http://10.0.0.1:9000";
  script_.responses.push_back(json_response(200, R"({"status":"ok"})"));
  EXPECT_EQ(run({"health"}), ExitCode::Ok);
  EXPECT_EQ(token_, "env-token");
  EXPECT_EQ(url_, (net::Url{"10.0.0.1", 9000, ""}));

  environment_.clear();
  const auto path = std::filesystem::path(::testing::TempDir()) / "hamrctl-app-test-token";
  std::ofstream(path) << "file-token\n";
  script_.responses.push_back(json_response(200, R"({"status":"ok"})"));
  EXPECT_EQ(run({"--token-file", path.string(), "health"}), ExitCode::Ok);
  EXPECT_EQ(token_, "file-token");
  std::filesystem::remove(path);

  EXPECT_EQ(run({"--token-file", path.string(), "health"}), ExitCode::Usage);
  EXPECT_NE(err_.str().find("cannot read token file"), std::string::npos);
}

// Issue 13: a manager on this machine is reached without a token option:
// its token file is read, but never sent to another host.
TEST_F(AppTest, ALocalManagersTokenFileIsFoundForLoopbackOnly) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "hamrctl-local-token";
  std::ofstream(path) << "local-token\n";
  local_token_files_ = {(std::filesystem::path(::testing::TempDir()) / "missing").string(),
                        path.string()};
  script_.responses.push_back(json_response(200, R"({"status":"ok"})"));
  EXPECT_EQ(run({"--url", "127.0.0.1:18080", "health"}), ExitCode::Ok);
  EXPECT_EQ(url_, (net::Url{"127.0.0.1", 18080, ""}));
  EXPECT_EQ(token_, "local-token");
  script_.responses.push_back(json_response(200, R"({"status":"ok"})"));
  EXPECT_EQ(run({"--url", "http://10.0.0.1:8080", "health"}), ExitCode::Ok);
  EXPECT_EQ(token_, std::nullopt);
  script_.responses.push_back(json_response(200, R"({"status":"ok"})"));
  EXPECT_EQ(run({"--token", "given", "health"}), ExitCode::Ok);
  EXPECT_EQ(token_, "given");
  std::filesystem::remove(path);
}

TEST_F(AppTest, WatchPlainStopsAfterTheFramesAsked) {
  script_.responses.push_back(json_response(200, kRunningMatch));
  script_.stream_messages = {frame(1), frame(2), frame(3)};
  EXPECT_EQ(run({"watch", "1", "--frames", "2"}), ExitCode::Ok);
  ASSERT_EQ(script_.stream_targets.size(), 1U);
  EXPECT_EQ(script_.stream_targets[0], "/api/v1/stream?match=1");
  const auto text = out_.str();
  // The first frame is drawn at once; the clock stands still, so the
  // second draw is the final one.
  EXPECT_EQ(count(text, "match 1  running  HAMR 0 : 0 Reactive"), 2U) << text;
  EXPECT_NE(text.find("cycle 2 (0:00)"), std::string::npos);
  EXPECT_EQ(text.find("cycle 3"), std::string::npos);
  EXPECT_EQ(text.find('\x1b'), std::string::npos);
}

TEST_F(AppTest, WatchRedrawsAtMostTenTimesASecond) {
  tick_ = std::chrono::milliseconds(50);
  script_.responses.push_back(json_response(200, kRunningMatch));
  for (int cycle = 1; cycle <= 5; ++cycle) {
    script_.stream_messages.push_back(frame(cycle));
  }
  EXPECT_EQ(run({"watch", "1", "--frames", "5", "--plain"}), ExitCode::Ok);
  // Frames 1..4 arrive 50 ms apart: drawn at 0 ms and 100 ms; frame 5 ends it.
  const auto text = out_.str();
  EXPECT_EQ(count(text, "match 1  running"), 3U) << text;
  EXPECT_NE(text.find("cycle 1 (0:00)"), std::string::npos);
  EXPECT_NE(text.find("cycle 3 (0:00)"), std::string::npos);
  EXPECT_NE(text.find("cycle 5 (0:00)"), std::string::npos);
  EXPECT_EQ(text.find("cycle 2 (0:00)"), std::string::npos);
}

TEST_F(AppTest, WatchEndsWhenTheMatchIsFinal) {
  script_.responses.push_back(json_response(200, kRunningMatch));
  script_.stream_messages = {
      frame(1),
      R"({"type":"status","match":1,"status":"finished","score":{"left":1,"right":0},"cycle":60})",
      frame(2)};
  EXPECT_EQ(run({"watch", "1", "--plain"}), ExitCode::Ok);
  EXPECT_NE(out_.str().find("match 1  finished  HAMR 1 : 0 Reactive"), std::string::npos);
}

TEST_F(AppTest, WatchLostConnectionIsExitSix) {
  script_.responses.push_back(json_response(200, kRunningMatch));
  script_.stream_messages = {frame(1)};
  EXPECT_EQ(run({"watch", "1", "--plain"}), ExitCode::Unreachable);
  EXPECT_EQ(err_.str(), "error: closed by the manager\n");
}

TEST_F(AppTest, WatchOfAFinishedMatchDrawsItOnce) {
  std::string finished = kRunningMatch;
  finished.replace(finished.find("running"), 7, "finished");
  script_.responses.push_back(json_response(200, finished));
  EXPECT_EQ(run({"watch", "1"}), ExitCode::Ok);
  EXPECT_TRUE(script_.stream_targets.empty());
  EXPECT_EQ(count(out_.str(), "match 1  finished"), 1U);
}

// Issue 13: watch of a match that is over replays its stored frames, page
// by page, paced at --speed times 10 cycles a second.
TEST_F(AppTest, WatchOfAFinishedMatchReplaysItsFramesAtTheSpeedAsked) {
  std::string finished = kRunningMatch;
  finished.replace(finished.find("running"), 7, "finished");
  finished.replace(finished.find(R"("cycle":0)"), 9, R"("cycle":300)");
  script_.responses.push_back(json_response(200, finished));
  script_.responses.push_back(json_response(
      200, R"({"match":1,"from":0,"to":299,"next":300,"frames":[)" + frame(0) + "," + frame(1) +
               "," + frame(2) + "]}"));
  script_.responses.push_back(
      json_response(200, R"({"match":1,"from":300,"to":599,"next":null,"frames":[)" + frame(300) + "]}"));
  route_history();
  EXPECT_EQ(run({"watch", "1", "--plain", "--speed", "4"}), ExitCode::Ok) << err_.str();
  EXPECT_TRUE(script_.stream_targets.empty());
  EXPECT_EQ(targets("/api/v1/matches/1/frames"),
            (std::vector<std::string>{"/api/v1/matches/1/frames?from=0&to=299",
                                      "/api/v1/matches/1/frames?from=300&to=599"}));
  // 4 x 10 cycles a second: 25 ms a cycle, waited before each frame.
  EXPECT_EQ(slept_, (std::vector<std::chrono::milliseconds>{std::chrono::milliseconds(25),
                                                            std::chrono::milliseconds(25),
                                                            std::chrono::milliseconds(7450)}));
  const auto text = out_.str();
  // Drawn at cycle 0, at cycle 300 (7.5 s later) and once at the end.
  EXPECT_EQ(count(text, "match 1  finished"), 3U) << text;
  EXPECT_NE(text.find("cycle 0 (0:00)"), std::string::npos);
  EXPECT_NE(text.find("cycle 300 (0:30)"), std::string::npos);
  EXPECT_EQ(text.find("cycle 1 (0:00)"), std::string::npos);
  EXPECT_EQ(text.find("no field frame yet"), std::string::npos);
}

TEST_F(AppTest, WatchReplayStopsAfterTheFramesAskedAndPrintsJsonLines) {
  std::string finished = kRunningMatch;
  finished.replace(finished.find("running"), 7, "stopped");
  finished.replace(finished.find(R"("cycle":0)"), 9, R"("cycle":80)");
  script_.responses.push_back(json_response(200, finished));
  script_.responses.push_back(json_response(
      200, R"({"match":1,"from":0,"to":299,"next":null,"frames":[)" + frame(0) + "," + frame(1) +
               "," + frame(2) + "]}"));
  EXPECT_EQ(run({"watch", "1", "--frames", "2", "--json"}), ExitCode::Ok) << err_.str();
  EXPECT_EQ(out_.str(), nlohmann::json::parse(frame(0)).dump() + "\n" + nlohmann::json::parse(frame(1)).dump() + "\n");
  // 1 x: 100 ms a cycle.
  EXPECT_EQ(slept_, std::vector<std::chrono::milliseconds>{std::chrono::milliseconds(100)});
}

TEST_F(AppTest, WatchReplayOfAMatchWithoutAGameLogSaysSo) {
  std::string finished = kRunningMatch;
  finished.replace(finished.find("running"), 7, "finished");
  finished.replace(finished.find(R"("cycle":0)"), 9, R"("cycle":80)");
  script_.responses.push_back(json_response(200, finished));
  script_.responses.push_back(json_response(
      404, R"({"error":{"code":"log.not_found","message":"match 1 has no RCG game log"}})"));
  route_history();
  EXPECT_EQ(run({"watch", "1", "--plain"}), ExitCode::NotFound);
  EXPECT_NE(err_.str().find("match 1 has no RCG game log"), std::string::npos) << err_.str();
  EXPECT_EQ(run({"watch", "1", "--speed", "0"}), ExitCode::Usage);
}

// Issue 13: the replay's coordination lines follow the replayed cycle,
// from the stored history: each bid once, each award once, the lifecycle
// the manager applied, and the robots' process events in words.
TEST_F(AppTest, WatchReplayShowsTheStoredCoordinationUpToEachFrame) {
  std::string finished = kRunningMatch;
  finished.replace(finished.find("running"), 7, "finished");
  finished.replace(finished.find(R"("cycle":0)"), 9, R"("cycle":30)");
  script_.responses.push_back(json_response(200, finished));
  script_.responses.push_back(json_response(
      200, R"({"match":1,"from":0,"to":299,"next":null,"frames":[)" + frame(10) + "," + frame(20) +
               "," + frame(30) + "]}"));
  route_history(
      R"([{"id":1}])",
      R"([{"cycle":12,"robot":"left-2","task":1,"bidder":2,"utility":40.0,"own":true},)"
      R"({"cycle":12,"robot":"left-3","task":1,"bidder":2,"utility":40.0,"own":false},)"
      R"({"cycle":13,"robot":"left-2","task":1,"bidder":2,"utility":42.5,"own":true}])",
      R"([{"cycle":14,"robot":"left-2","task":1,"assignees":[2],"reassigned":false},)"
      R"({"cycle":14,"robot":"left-3","task":1,"assignees":[2],"reassigned":false}])",
      R"([{"cycle":25,"robot":"left-3","kind":"robot_killed","data":{"code":null,"signal":9}}])");
  script_.routes["/api/v1/matches/1/tasks/1"] = json_response(
      200, R"({"id":1,"events":[)"
           R"({"cycle":11,"robot":"left-2","to":"bidding","reason":"bidding","applied":true},)"
           R"({"cycle":11,"robot":"left-3","to":"bidding","reason":"bidding","applied":true},)"
           R"({"cycle":14,"robot":"left-2","to":"awarded","reason":"awarded","applied":true},)"
           R"({"cycle":16,"robot":"left-3","to":"failed","reason":"x","applied":false}]})");
  EXPECT_EQ(run({"watch", "1", "--plain", "--speed", "100"}), ExitCode::Ok) << err_.str();
  const auto text = out_.str();
  const auto at_10 = text.substr(0, text.find("cycle 20 (0:02)"));
  EXPECT_NE(at_10.find("no auction activity yet"), std::string::npos) << text;
  const auto last = text.substr(text.rfind("match 1  finished"));
  EXPECT_EQ(last.substr(last.find("o ball\n") + 7),
            "   11 left-2   task   1 - -> bidding (bidding)\n"
            "   12 left-2   bid    task 1 by 2 utility 40.0 (own)\n"
            "   13 left-2   bid    task 1 by 2 utility 42.5 (own)\n"
            "   14 left-2   task   1 bidding -> awarded (awarded)\n"
            "   14 left-2   award  task 1 to 2\n"
            "   25 left-3   robot  killed by signal 9 (requested)\n\n")
      << text;
  // A process event kind each, then one window of bids and awards.
  EXPECT_EQ(targets("/api/v1/matches/1/bids"),
            std::vector<std::string>{"/api/v1/matches/1/bids?from=0&to=299&limit=1000&offset=0"});
  EXPECT_EQ(targets("/api/v1/matches/1/events").size(), 4U);
}

// Issue 13: seek by event: --from-event starts at the Nth goal, kill or
// task award; an event the match does not have is said in words (exit 3).
TEST_F(AppTest, WatchReplayStartsAtTheEventAsked) {
  std::string finished = kRunningMatch;
  finished.replace(finished.find("running"), 7, "finished");
  finished.replace(finished.find(R"("cycle":0)"), 9, R"("cycle":900)");
  script_.responses.push_back(json_response(200, finished));
  script_.responses.push_back(json_response(
      200, R"({"match":1,"from":640,"to":939,"next":null,"frames":[)" + frame(640) + "]}"));
  route_history(R"([{"id":1,"awarded_cycle":700},{"id":2,"awarded_cycle":640},{"id":3,"awarded_cycle":null}])");
  script_.routes["/api/v1/matches/1/tasks/1"] = json_response(200, R"({"id":1,"events":[]})");
  script_.routes["/api/v1/matches/1/tasks/2"] = json_response(200, R"({"id":2,"events":[]})");
  script_.routes["/api/v1/matches/1/tasks/3"] = json_response(200, R"({"id":3,"events":[]})");
  EXPECT_EQ(run({"watch", "1", "--plain", "--from-event", "award"}), ExitCode::Ok) << err_.str();
  EXPECT_EQ(targets("/api/v1/matches/1/frames"),
            std::vector<std::string>{"/api/v1/matches/1/frames?from=640&to=939"});
  // The history from the window before the first frame (its last lines).
  EXPECT_EQ(targets("/api/v1/matches/1/bids"),
            std::vector<std::string>{"/api/v1/matches/1/bids?from=600&to=899&limit=1000&offset=0"});
  EXPECT_NE(out_.str().find("cycle 640 (1:04)"), std::string::npos);

  script_.responses.push_back(json_response(200, finished));
  script_.routes["/api/v1/matches/1/events"] = json_response(
      200, R"({"items":[{"cycle":300,"kind":"goal"}],"total":1})");
  err_.str("");
  EXPECT_EQ(run({"watch", "1", "--plain", "--from-event", "goal:2"}), ExitCode::NotFound);
  EXPECT_EQ(err_.str(), "error: match 1 has 1 goal: there is no goal 2\n");
  err_.str("");
  EXPECT_EQ(run({"watch", "1", "--from-event", "corner"}), ExitCode::Usage);
  EXPECT_NE(err_.str().find("corner is not goal, kill or award"), std::string::npos) << err_.str();
  EXPECT_EQ(run({"watch", "1", "--from-event", "kill", "--from", "3"}), ExitCode::Usage);
}

// Issue 13: on a terminal the replay takes keys: space pauses, s speeds
// up, ] jumps to the next event (here the kill at cycle 250), q quits.
TEST_F(AppTest, WatchReplayOnATerminalPausesSpeedsUpSeeksAndQuitsByKey) {
  terminal_ = true;
  keys_ = true;
  std::string finished = kRunningMatch;
  finished.replace(finished.find("running"), 7, "finished");
  finished.replace(finished.find(R"("cycle":0)"), 9, R"("cycle":400)");
  script_.responses.push_back(json_response(200, finished));
  route_history();
  script_.routes["/api/v1/matches/1/events"] = json_response(
      200, R"({"items":[{"cycle":250,"kind":"robot_killed","robot":"left-2","data":{"signal":9}}],"total":1})");
  std::string page = R"({"match":1,"from":0,"to":299,"next":null,"frames":[)";
  for (int cycle = 0; cycle < 10; ++cycle) page += frame(cycle) + ",";
  page.back() = ']';
  script_.responses.push_back(json_response(200, page + "}"));
  script_.responses.push_back(json_response(
      200, R"({"match":1,"from":250,"to":549,"next":null,"frames":[)" + frame(250) + "," + frame(251) + "]}"));
  using std::chrono::milliseconds;
  // Cycle 1 is due at 100 ms: a pause at 150 ms holds cycle 2 until the
  // play at 1150 ms; then 4x (25 ms a cycle); then the next event.
  presses_ = {{milliseconds(150), ' '}, {milliseconds(1150), ' '}, {milliseconds(1160), 's'},
              {milliseconds(1200), ']'}, {milliseconds(5000), 'q'}};
  EXPECT_EQ(run({"watch", "1"}), ExitCode::Ok) << err_.str();
  const auto text = out_.str();
  EXPECT_NE(text.find("replay: paused at 1x  space play"), std::string::npos) << text;
  EXPECT_NE(text.find("replay: playing at 4x  space pause"), std::string::npos) << text;
  // Seeking to the kill reads frames from its cycle, and the screen shows it.
  EXPECT_EQ(targets("/api/v1/matches/1/frames"),
            (std::vector<std::string>{"/api/v1/matches/1/frames?from=0&to=299",
                                      "/api/v1/matches/1/frames?from=250&to=549"}));
  EXPECT_NE(text.find("cycle 251 (0:25)"), std::string::npos) << text;
  EXPECT_EQ(text.find("cycle 9 (0:00)"), std::string::npos) << "the seek left cycles 4..9 unplayed";
  // At the end it waits, paused, until q.
  EXPECT_NE(text.rfind("replay: paused at 4x"), std::string::npos);
  EXPECT_TRUE(presses_.empty());
}

TEST_F(AppTest, WatchOnATerminalRedrawsInPlaceInColour) {
  terminal_ = true;
  script_.responses.push_back(json_response(200, kRunningMatch));
  script_.stream_messages = {frame(1)};
  EXPECT_EQ(run({"watch", "1", "--frames", "1"}), ExitCode::Ok);
  EXPECT_EQ(out_.str().rfind("\x1b[H", 0), 0U);
  EXPECT_NE(out_.str().find("\x1b[1;33m2\x1b[0m"), std::string::npos);
}

// Issue 13: a line that gets shorter on a redraw ("before_kick_off" then
// "play_on") must not leave the end of the longer one on screen. The whole
// output, fed to a terminal, shows what the last redraw alone shows.
TEST_F(AppTest, WatchInPlaceClearsWhatAShorterLineLeaves) {
  terminal_ = true;
  tick_ = App::kRedrawInterval;
  const auto framed = [](int cycle, const char* mode) {
    return R"({"type":"frame","match":1,"cycle":)" + std::to_string(cycle) +
           R"(,"play_mode":")" + mode +
           R"(","score":{"left":0,"right":0},"ball":{"x":0,"y":0},"players":[]})";
  };
  script_.responses.push_back(json_response(200, kRunningMatch));
  script_.stream_messages = {framed(12345, "before_kick_off"), framed(9, "play_on")};
  EXPECT_EQ(run({"watch", "1", "--frames", "2", "--no-color"}), ExitCode::Ok);
  const auto text = out_.str();
  testing::FakeTerminal whole;
  whole.feed(text);
  testing::FakeTerminal last;
  last.feed(text.substr(text.rfind("\x1b[H")));
  EXPECT_EQ(whole.screen(), last.screen());
  EXPECT_EQ(whole.screen().find("kick_off"), std::string::npos) << whole.screen();
}

TEST_F(AppTest, WatchNoColorRedrawsInPlaceWithoutColour) {
  terminal_ = true;
  script_.responses.push_back(json_response(200, kRunningMatch));
  script_.stream_messages = {frame(1)};
  EXPECT_EQ(run({"watch", "1", "--frames", "1", "--no-color"}), ExitCode::Ok);
  EXPECT_EQ(out_.str().rfind("\x1b[H", 0), 0U);
  EXPECT_EQ(out_.str().find("\x1b[1;"), std::string::npos);
}

TEST_F(AppTest, WatchJsonPrintsTheStreamAsJsonLines) {
  script_.responses.push_back(json_response(200, kRunningMatch));
  script_.stream_messages = {frame(1), frame(2)};
  EXPECT_EQ(run({"watch", "1", "--frames", "2", "--json"}), ExitCode::Ok);
  EXPECT_EQ(out_.str(), frame(1) + "\n" + frame(2) + "\n");
}

TEST_F(AppTest, WatchOfAnUnknownMatchIsNotFound) {
  script_.responses.push_back(
      json_response(404, R"({"error":{"code":"match.not_found","message":"no match 9"}})"));
  EXPECT_EQ(run({"watch", "9"}), ExitCode::NotFound);
  EXPECT_TRUE(script_.stream_targets.empty());
}

}  // namespace
}  // namespace hamr::cli
