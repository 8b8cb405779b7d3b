#include "server/store/queries.hpp"

#include <map>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/store/store_fixture.hpp"

namespace hamr::server::store {
namespace {

using nlohmann::json;

class QueriesTest : public testing::StoreFixture {
 protected:
  int inject(const std::string& side, const std::string& kind = "mark") {
    NewTask task;
    task.side = side;
    task.kind = kind;
    task.params = {{"unum", 9}};
    task.created_cycle = 100;
    return writer_->call([&](Recorder& r) { return r.create_task(match_, task); }).get().value();
  }
  void task_state(const std::string& robot, int cycle, int task, const char* to, json assignees) {
    emit(robot, cycle, {{"event", "task_state"}, {"task", task}, {"from", nullptr}, {"to", to},
                        {"assignees", assignees}, {"reassigned", false}, {"reason", ""}});
  }
};

TEST_F(QueriesTest, MatchObjectHasTheContractShape) {
  auto row = queries_->match(match_);
  ASSERT_TRUE(row) << row.error().message;
  EXPECT_EQ(*row, json::parse(R"({
    "id":1,"status":"starting","created_at":"2026-12-15T02:00:00Z","started_at":null,
    "ended_at":null,"config":{"left":{"name":"HAMR"},"right":{"name":"Reactive"},"seed":7},
    "left":{"name":"HAMR","architecture":"hamr","score":0},
    "right":{"name":"Reactive","architecture":"reactive","score":0},
    "cycle":0,"play_mode":"before_kick_off","error":null,
    "ports":{"player":6000,"trainer":6001,"coach":6002}})"));
  auto missing = queries_->match(42);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error(), (StoreError{kMatchNotFound, "no match 42"}));
}

// Configs are parsed once and kept per match: a warm cache must still give
// every match its own.
TEST_F(QueriesTest, ListAndMatchGiveEachMatchItsOwnConfig) {
  create_match("Alpha", "reactive", "Beta", "reactive", 1);
  ASSERT_TRUE(queries_->match(match_));
  for (int pass = 0; pass < 2; ++pass) {
    auto list = queries_->list_matches({}, Page{});
    ASSERT_TRUE(list);
    ASSERT_EQ((*list)["items"].size(), 2U);
    EXPECT_EQ((*list)["items"][0]["config"]["left"]["name"], "Alpha");
    EXPECT_EQ((*list)["items"][1]["config"]["left"]["name"], "HAMR");
  }
  EXPECT_EQ((*queries_->match(2))["config"]["right"]["name"], "Beta");
}

TEST_F(QueriesTest, ListMatchesFiltersAndPages) {
  create_match("Alpha", "reactive", "HAMR", "hamr", 1);                  // 2
  const auto third = create_match("Alpha", "reactive", "Beta", "reactive", 1);  // 3
  writer_->call([&](Recorder& r) { return r.update_match(third, {.status = "running"}); }).get();

  auto all = queries_->list_matches({}, Page{.limit = 2, .offset = 0});
  ASSERT_TRUE(all);
  EXPECT_EQ((*all)["total"], 3);
  EXPECT_EQ((*all)["limit"], 2);
  EXPECT_EQ((*all)["offset"], 0);
  ASSERT_EQ((*all)["items"].size(), 2U);
  EXPECT_EQ((*all)["items"][0]["id"], 3);  // newest first
  EXPECT_EQ((*all)["items"][1]["id"], 2);
  auto rest = queries_->list_matches({}, Page{.limit = 2, .offset = 2});
  ASSERT_TRUE(rest);
  ASSERT_EQ((*rest)["items"].size(), 1U);
  EXPECT_EQ((*rest)["items"][0]["id"], 1);

  auto ids = [&](const MatchFilter& filter) {
    std::vector<int> out;
    auto list = queries_->list_matches(filter, Page{});
    EXPECT_TRUE(list);
    for (const auto& item : (*list)["items"]) out.push_back(item["id"].get<int>());
    return out;
  };
  EXPECT_EQ(ids({.team = "HAMR"}), (std::vector<int>{2, 1}));
  EXPECT_EQ(ids({.architecture = "hamr"}), (std::vector<int>{2, 1}));
  EXPECT_EQ(ids({.status = "running"}), (std::vector<int>{3}));
  EXPECT_EQ(ids({.status = "starting", .team = "Alpha"}), (std::vector<int>{2}));
  EXPECT_EQ(ids({.team = "Nobody"}), (std::vector<int>{}));
  EXPECT_EQ(*queries_->matches_running(), 3);
}

TEST_F(QueriesTest, RobotsInOrderWithTheContractShape) {
  auto list = queries_->robots(match_);
  ASSERT_TRUE(list);
  const auto& items = (*list)["items"];
  ASSERT_EQ(items.size(), 6U);
  EXPECT_EQ(items[0], json::parse(R"({"id":"left-1","side":"left","unum":1,"team":"HAMR",
      "goalie":true,"state":"running","pid":1001,"restarts":0,"killed_by_request":false,
      "exit":null,"last_cycle":0,"task":null,"stamina":null})"));
  EXPECT_EQ(items[2]["id"], "left-3");
  EXPECT_EQ(items[3]["id"], "right-1");
  EXPECT_EQ(items[3]["team"], "Reactive");
  EXPECT_EQ(queries_->robot(match_, "right-7").error().code, kRobotNotFound);
  EXPECT_EQ(queries_->robot(match_, "left7").error().code, kRobotNotFound);
  EXPECT_EQ(queries_->robots(77).error().code, kMatchNotFound);
}

TEST_F(QueriesTest, TasksFilterBySideAndStatus) {
  const int a = inject("left");
  const int b = inject("left", "goto");
  const int c = inject("right");
  task_state("left-1", 120, a, "awarded", {2});
  EXPECT_TRUE(writer_->flush());
  auto ids = [&](const TaskFilter& filter, Page page = {}) {
    std::vector<int> out;
    auto list = queries_->tasks(match_, filter, page);
    EXPECT_TRUE(list) << list.error().message;
    for (const auto& item : (*list)["items"]) out.push_back(item["id"].get<int>());
    return out;
  };
  EXPECT_EQ(ids({}), (std::vector<int>{a, b, c}));
  EXPECT_EQ(ids({.side = "left"}), (std::vector<int>{a, b}));
  EXPECT_EQ(ids({.side = "left", .status = "queued"}), (std::vector<int>{b}));
  EXPECT_EQ(ids({.status = "awarded"}), (std::vector<int>{a}));
  EXPECT_EQ(ids({}, Page{.limit = 1, .offset = 1}), (std::vector<int>{b}));
  auto one = queries_->task(match_, a);
  ASSERT_TRUE(one);
  EXPECT_EQ(*one, json::parse(R"({"id":1,"match":1,"side":"left","kind":"mark",
      "params":{"unum":9},"priority":0,"deadline_cycles":0,"robots_needed":1,"robot":null,
      "status":"awarded","final":false,"end_reason":null,"assignees":[2],"created_cycle":100,
      "awarded_cycle":120,"ended_cycle":null,"reassignments":0,
      "events":[{"cycle":120,"robot":"left-1","from":null,"to":"awarded","assignees":[2],
                 "reassigned":false,"reason":"","applied":true}]})"));
  auto list = queries_->tasks(match_, {}, Page{});
  EXPECT_EQ((*list)["total"], 3);
  EXPECT_EQ((*list)["items"][0]["events"].size(), 1U);
  EXPECT_EQ(queries_->task(match_, 7).error().code, kTaskNotFound);
}

TEST_F(QueriesTest, HistoryFiltersPagesAndOrders) {
  // Out-of-order cycles across robots: the list orders by cycle, then by
  // insertion within a cycle.
  for (int cycle : {5, 3, 9, 3, 7}) {
    emit("left-1", cycle, {{"event", "utility"}, {"what", "mark"}, {"target", 9},
                           {"utility", cycle * 1.0}, {"wire", cycle}});
    emit("left-2", cycle, {{"event", "utility"}, {"what", "task"}, {"target", 3},
                           {"utility", cycle * 2.0}, {"wire", cycle}});
  }
  EXPECT_TRUE(writer_->flush());
  auto list = [&](const HistoryFilter& filter, Page page = {}) {
    auto out = queries_->history(match_, HistoryKind::Utilities, filter, page);
    EXPECT_TRUE(out) << out.error().message;
    return *out;
  };
  auto all = list({});
  EXPECT_EQ(all["total"], 10);
  std::vector<std::pair<int, std::string>> order;
  for (const auto& item : all["items"]) order.emplace_back(item["cycle"], item["robot"]);
  EXPECT_EQ(order, (std::vector<std::pair<int, std::string>>{
                       {3, "left-1"}, {3, "left-2"}, {3, "left-1"}, {3, "left-2"},
                       {5, "left-1"}, {5, "left-2"}, {7, "left-1"}, {7, "left-2"},
                       {9, "left-1"}, {9, "left-2"}}));
  EXPECT_EQ(list({.robot = "left-2"})["total"], 5);
  EXPECT_EQ(list({.robot = "left-2", .from = 4, .to = 7})["total"], 2);
  EXPECT_EQ(list({.from = 9})["total"], 2);
  EXPECT_EQ(list({.kind = "mark"})["total"], 5);
  auto page = list({.robot = "left-1"}, Page{.limit = 2, .offset = 1});
  EXPECT_EQ(page["total"], 5);
  EXPECT_EQ(page["limit"], 2);
  EXPECT_EQ(page["offset"], 1);
  ASSERT_EQ(page["items"].size(), 2U);
  EXPECT_EQ(page["items"][0]["cycle"], 3);
  EXPECT_EQ(page["items"][1]["cycle"], 5);

  EXPECT_EQ(queries_->history(match_, HistoryKind::Bids, {.robot = "both"}, Page{}).error().code,
            kRobotNotFound);
  EXPECT_EQ(queries_->history(99, HistoryKind::Bids, {}, Page{}).error().code, kMatchNotFound);
}

TEST_F(QueriesTest, MessagesFilterByDirectionAndKind) {
  emit("left-1", 10, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"}, {"text", "a"}});
  emit("left-1", 10, {{"event", "blocked"}, {"kind", "coverage"}, {"layer", "coordinator"},
                      {"text", "b"}});
  emit("left-2", 11, {{"event", "heard"}, {"kind", "bid"}, {"from", 1}, {"text", "a"},
                      {"decoded", true}});
  EXPECT_TRUE(writer_->flush());
  auto count = [&](const HistoryFilter& filter) {
    return (*queries_->history(match_, HistoryKind::Messages, filter, Page{}))["total"].get<int>();
  };
  EXPECT_EQ(count({}), 3);
  EXPECT_EQ(count({.direction = "heard"}), 1);
  EXPECT_EQ(count({.kind = "bid"}), 2);
  EXPECT_EQ(count({.kind = "bid", .direction = "sent"}), 1);
}

TEST_F(QueriesTest, HistoryAsCsv) {
  emit("left-1", 10, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"},
                      {"text", "a,\"b\""}});
  emit("left-2", 12, {{"event", "award"}, {"assignees", {2, 3}}, {"reassigned", true},
                      {"self", true}, {"task", 4}});
  EXPECT_TRUE(writer_->flush());
  auto messages = queries_->history_csv(match_, HistoryKind::Messages, {}, Page{});
  ASSERT_TRUE(messages);
  EXPECT_EQ(*messages,
            "cycle,robot,direction,layer,kind,text,from\r\n"
            "10,left-1,sent,coordinator,bid,\"a,\"\"b\"\"\",\r\n");
  auto awards = queries_->history_csv(match_, HistoryKind::Awards, {}, Page{});
  ASSERT_TRUE(awards);
  EXPECT_EQ(*awards,
            "cycle,robot,task,assignees,reassigned,self\r\n"
            "12,left-2,4,\"[2,3]\",true,true\r\n");
}

// A whole export is read in chunks that seek past the last row sent: the
// chunks together are the list in its order (cycles interleaved between
// robots, several rows a cycle), the robot filter holds, and an offset skips
// rows of the first chunk only.
TEST_F(QueriesTest, HistoryCsvChunksTogetherAreTheWholeList) {
  for (int cycle = 0; cycle < 40; ++cycle) {
    for (const char* robot : {"left-2", "left-1"}) {
      for (int n = 0; n < 3; ++n) {
        emit(robot, cycle, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"},
                            {"text", fmt::format("{}-{}", cycle, n)}});
      }
    }
  }
  ASSERT_TRUE(writer_->flush());
  auto whole = [&](const HistoryFilter& filter, std::int64_t offset, int rows) {
    std::string csv;
    std::optional<HistoryCursor> cursor;
    int chunks = 0;
    for (;;) {
      auto chunk = queries_->history_csv_chunk(match_, HistoryKind::Messages, filter, cursor,
                                               offset, rows);
      EXPECT_TRUE(chunk) << chunk.error().message;
      if (!chunk || chunk->rows == 0) break;
      ++chunks;
      csv += chunk->csv;
      cursor = chunk->last;
    }
    EXPECT_GT(chunks, 1);
    return csv;
  };
  auto paged = [&](const HistoryFilter& filter, std::int64_t offset) {
    auto page = queries_->history_csv(match_, HistoryKind::Messages, filter,
                                      Page{.limit = 1000, .offset = offset});
    EXPECT_TRUE(page);
    return page->substr(page->find("\r\n") + 2);
  };
  EXPECT_EQ(whole({}, 0, 7), paged({}, 0));
  EXPECT_EQ(whole({.robot = "left-1", .from = 5, .to = 30}, 0, 4),
            paged({.robot = "left-1", .from = 5, .to = 30}, 0));
  EXPECT_EQ(whole({}, 50, 9), paged({}, 50));
  const auto missing = queries_->history_csv_chunk(42, HistoryKind::Messages, {}, std::nullopt, 0, 5);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, kMatchNotFound);
}

// Every row of a deleted match goes, in every table that names a match, and
// nothing of another match; a running match is refused.
TEST_F(QueriesTest, DeleteMatchRemovesItsRowsInEveryTableAndRefusesARunningOne) {
  const auto other = create_match("Alpha", "reactive", "Beta", "reactive", 1);
  for (const auto id : {match_, other}) {
    const auto saved = match_;
    match_ = id;
    emit("left-1", 10, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"}, {"text", "x"}});
    emit("left-1", 10, {{"event", "utility"}, {"what", "task"}, {"target", 1}, {"utility", 3.0}, {"wire", 3}});
    emit("left-1", 11, {{"event", "bid"}, {"task", 1}, {"unum", 1}, {"utility", 3.0}, {"own", true}});
    emit("left-1", 12, {{"event", "award"}, {"task", 1}, {"assignees", {1}}, {"reassigned", false}, {"self", true}});
    emit("left-1", 13, {{"event", "cycle_stats"}, {"decision_us", 40}, {"task", 1}});
    emit("left-1", 14, {{"event", "replan"}, {"reason", "x"}});
    match_ = saved;
  }
  inject("left");
  ASSERT_TRUE(writer_->flush());
  auto remove = [&](std::int64_t id) {
    return writer_->call([id](Recorder& r) { return r.delete_match(id); }).get();
  };
  writer_->call([&](Recorder& r) { return r.update_match(match_, {.status = "running"}); }).get();
  const auto running = remove(match_);
  ASSERT_FALSE(running);
  EXPECT_EQ(running.error().code, kMatchRunning);
  writer_->call([&](Recorder& r) { return r.update_match(match_, {.status = "finished"}); }).get();
  ASSERT_TRUE(remove(match_));
  EXPECT_EQ(remove(match_).error().code, kMatchNotFound);
  EXPECT_EQ(queries_->match(match_).error().code, kMatchNotFound);
  // Rows per table with a match_id column, for the deleted match and the other.
  auto reader = Database::open(writer_->uri(), Database::Mode::Read);
  ASSERT_TRUE(reader) << reader.error().message;
  auto rows_of = [&](std::int64_t id) {
    std::map<std::string, std::int64_t> counts;
    SQLite::Statement tables(reader->sqlite(),
                             "SELECT m.name FROM sqlite_master m, pragma_table_info(m.name) c "
                             "WHERE m.type = 'table' AND c.name = 'match_id'");
    while (tables.executeStep()) {
      const auto table = tables.getColumn(0).getString();
      SQLite::Statement count(reader->sqlite(),
                              "SELECT COUNT(*) FROM " + table + " WHERE match_id = ?");
      count.bind(1, id);
      count.executeStep();
      counts[table] = count.getColumn(0).getInt64();
    }
    return counts;
  };
  const auto gone = rows_of(match_);
  EXPECT_GE(gone.size(), 11U);
  for (const auto& [table, n] : gone) EXPECT_EQ(n, 0) << table;
  const auto kept = rows_of(other);
  for (const char* table : {"robots", "messages", "utilities", "bids", "awards", "events",
                            "cycle_stats", "message_counts"}) {
    EXPECT_GT(kept.at(table), 0) << table;
  }
}

TEST_F(QueriesTest, RetentionLetsGoTheOldestBeyondTheCountAndThoseEndedBeforeTheDays) {
  create_match("B", "hamr", "C", "hamr");  // 2
  create_match("D", "hamr", "E", "hamr");  // 3
  create_match("F", "hamr", "G", "hamr");  // 4, left running
  const std::pair<std::int64_t, const char*> ended[] = {
      {1, "2026-01-01T00:00:00Z"}, {2, "2026-01-05T00:00:00Z"}, {3, "2026-01-09T12:00:00Z"}};
  for (const auto& [id, at] : ended) {
    writer_->call([&](Recorder& r) {
      return r.update_match(id, {.status = "finished", .ended_at = std::string(at)});
    }).get();
  }
  writer_->call([&](Recorder& r) { return r.update_match(4, {.status = "running"}); }).get();
  const std::string now = "2026-01-10T00:00:00Z";
  using Ids = std::vector<std::int64_t>;
  EXPECT_EQ(queries_->matches_past_retention(std::nullopt, std::nullopt, now).value(), Ids{});
  EXPECT_EQ(queries_->matches_past_retention(2, std::nullopt, now).value(), Ids{1});
  EXPECT_EQ(queries_->matches_past_retention(1, std::nullopt, now).value(), (Ids{1, 2}));
  EXPECT_EQ(queries_->matches_past_retention(std::nullopt, 7, now).value(), Ids{1});
  EXPECT_EQ(queries_->matches_past_retention(std::nullopt, 1, now).value(), (Ids{1, 2}));
  EXPECT_EQ(queries_->matches_past_retention(3, 4, now).value(), (Ids{1, 2}));
}

// Robots' lines interleave in the writer queue: a heard can be stored
// before the say it repeats. Until the say comes it counts as "unknown".
TEST_F(QueriesTest, SummaryCountsAHeardBeforeItsSayUnderTheSaysLayer) {
  emit("left-2", 11, {{"event", "heard"}, {"kind", "bid"}, {"from", 1}, {"text", "a"},
                      {"decoded", true}});
  EXPECT_TRUE(writer_->flush());
  auto summary = queries_->summary(match_);
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_EQ((*summary)["messages"]["left"],
            json::parse(R"({"unknown":{"sent":0,"heard":1,"blocked":0}})"));
  emit("left-1", 10, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"}, {"text", "a"}});
  EXPECT_TRUE(writer_->flush());
  summary = queries_->summary(match_);
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_EQ((*summary)["messages"]["left"],
            json::parse(R"({"coordinator":{"sent":1,"heard":1,"blocked":0}})"));
}

// A replay counts the messages of a window of cycles; a heard at the start
// of a window gets the layer of the say it repeats from just before it, and
// the windows of a match add up to the summary's counts.
TEST_F(QueriesTest, MessageCountsOfACycleWindowAddUpToTheSummary) {
  emit("left-1", 10, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"}, {"text", "x"}});
  emit("left-2", 11, {{"event", "heard"}, {"kind", "bid"}, {"from", 1}, {"text", "x"},
                      {"decoded", true}});
  emit("left-3", 20, {{"event", "blocked"}, {"kind", "ball_status"}, {"layer", "sequencer"},
                      {"text", "z"}});
  emit("left-2", 22, {{"event", "heard"}, {"kind", "malformed"}, {"from", 3}, {"text", "?"},
                      {"decoded", false}});
  emit("right-1", 30, {{"event", "say"}, {"kind", "utility"}, {"layer", "deliberator"},
                       {"text", "u"}});
  EXPECT_TRUE(writer_->flush());
  const auto counts = [&](int from, int to) {
    auto answer = queries_->message_counts(match_, from, to);
    EXPECT_TRUE(answer) << answer.error().message;
    return answer ? *answer : json();
  };
  EXPECT_EQ(counts(0, 10), json::parse(R"({"match":1,"from":0,"to":10,"messages":{
    "left":{"coordinator":{"sent":1,"heard":0,"blocked":0}},"right":{}}})"));
  const auto rest = counts(11, 30);
  EXPECT_EQ(rest["messages"], json::parse(R"({
    "left":{"coordinator":{"sent":0,"heard":1,"blocked":0},
            "sequencer":{"sent":0,"heard":0,"blocked":1},
            "unknown":{"sent":0,"heard":1,"blocked":0}},
    "right":{"deliberator":{"sent":1,"heard":0,"blocked":0}}})"));
  EXPECT_EQ(counts(0, 30)["messages"], (*queries_->summary(match_))["messages"]);
  EXPECT_EQ(counts(31, 100)["messages"], json::parse(R"({"left":{},"right":{}})"));
  EXPECT_EQ(queries_->message_counts(5, 0, 10).error().code, kMatchNotFound);
}

// The history page's plots: every message of the direction in the bin of
// its cycle (cycle / width), per side and layer; each robot's best utility
// per bin over every target.
TEST_F(QueriesTest, SeriesPutEveryRowInTheBinOfItsCycle) {
  const auto say = [&](const std::string& robot, int cycle, const char* layer) {
    emit(robot, cycle, {{"event", "say"}, {"kind", "bid"}, {"layer", layer}, {"text", "b"}});
  };
  for (const int cycle : {0, 9, 10, 19, 20}) say("left-1", cycle, "coordinator");
  say("right-2", 10, "deliberator");
  say("left-2", 9, "sequencer");
  emit("left-2", 10, {{"event", "heard"}, {"kind", "bid"}, {"from", 1}, {"text", "b"},
                      {"decoded", true}});
  emit("left-3", 19, {{"event", "blocked"}, {"kind", "ball_status"}, {"layer", "coordinator"},
                      {"text", "z"}});
  const auto utility = [&](const std::string& robot, int cycle, int target, double value) {
    emit(robot, cycle, {{"event", "utility"}, {"what", "task"}, {"target", target},
                        {"utility", value}, {"wire", 0}});
  };
  utility("left-1", 9, 1, 10.0);
  utility("left-1", 9, 2, 30.0);
  utility("left-1", 10, 1, 5.0);
  utility("left-2", 0, 1, -3.5);
  utility("right-1", 19, 4, 99.0);
  EXPECT_TRUE(writer_->flush());

  const auto sent = queries_->message_series(match_, 10, "sent");
  ASSERT_TRUE(sent) << sent.error().message;
  EXPECT_EQ(*sent, json::parse(R"({"match":1,"width":10,"direction":"sent","items":[
    {"bin":0,"cycle_from":0,"cycle_to":9,"side":"left","layer":"coordinator","count":2},
    {"bin":0,"cycle_from":0,"cycle_to":9,"side":"left","layer":"sequencer","count":1},
    {"bin":1,"cycle_from":10,"cycle_to":19,"side":"left","layer":"coordinator","count":2},
    {"bin":1,"cycle_from":10,"cycle_to":19,"side":"right","layer":"deliberator","count":1},
    {"bin":2,"cycle_from":20,"cycle_to":29,"side":"left","layer":"coordinator","count":1}]})"));
  EXPECT_EQ((*queries_->message_series(match_, 10, "heard"))["items"], json::parse(R"([
    {"bin":1,"cycle_from":10,"cycle_to":19,"side":"left","layer":"none","count":1}])"));
  EXPECT_EQ((*queries_->message_series(match_, 10, "blocked"))["items"], json::parse(R"([
    {"bin":1,"cycle_from":10,"cycle_to":19,"side":"left","layer":"coordinator","count":1}])"));
  // One bin holds the match; a bin per cycle holds each message at its own.
  EXPECT_EQ((*queries_->message_series(match_, 21, "sent"))["items"].size(), 3U);
  const auto by_cycle = queries_->message_series(match_, 1, "sent");
  ASSERT_TRUE(by_cycle);
  std::int64_t counted = 0;
  for (const auto& item : (*by_cycle)["items"]) {
    EXPECT_EQ(item["cycle_from"], item["cycle_to"]);
    counted += item["count"].get<std::int64_t>();
  }
  EXPECT_EQ(counted, 7);

  const auto best = queries_->utility_series(match_, 10);
  ASSERT_TRUE(best) << best.error().message;
  EXPECT_EQ(*best, json::parse(R"({"match":1,"width":10,"items":[
    {"bin":0,"cycle_from":0,"cycle_to":9,"robot":"left-1","best":30.0},
    {"bin":0,"cycle_from":0,"cycle_to":9,"robot":"left-2","best":-3.5},
    {"bin":1,"cycle_from":10,"cycle_to":19,"robot":"left-1","best":5.0},
    {"bin":1,"cycle_from":10,"cycle_to":19,"robot":"right-1","best":99.0}]})"));
  EXPECT_EQ(queries_->message_series(5, 10, "sent").error().code, kMatchNotFound);
  EXPECT_EQ(queries_->utility_series(5, 10).error().code, kMatchNotFound);
}

TEST_F(QueriesTest, SummaryOnCraftedData) {
  writer_->call([&](Recorder& r) {
    return r.update_match(match_, {.status = "finished", .left_score = 2, .cycle = 6000});
  }).get();
  // Messages: left-1 says twice (coordinator), left-2 hears one of them,
  // one blocked sequencer message, a heard text nobody said.
  emit("left-1", 10, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"}, {"text", "x"}});
  emit("left-1", 20, {{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"}, {"text", "y"}});
  emit("left-2", 21, {{"event", "heard"}, {"kind", "bid"}, {"from", 1}, {"text", "y"},
                      {"decoded", true}});
  emit("left-2", 22, {{"event", "heard"}, {"kind", "malformed"}, {"from", 3}, {"text", "?"},
                      {"decoded", false}});
  emit("left-3", 20, {{"event", "blocked"}, {"kind", "ball_status"}, {"layer", "sequencer"},
                      {"text", "z"}});
  emit("right-1", 30, {{"event", "say"}, {"kind", "utility"}, {"layer", "coordinator"},
                       {"text", "u"}});
  // Tasks: 1 held by left-2 then killed at 812, re-awarded to left-3 at 826;
  // 2 completed; 51 expired.
  const int held = inject("left");
  const int done = inject("left");
  const int expired = inject("right");
  task_state("left-1", 120, held, "awarded", {2});
  task_state("left-1", 200, done, "completed", {1});
  task_state("right-1", 300, expired, "expired", json::array());
  EXPECT_TRUE(writer_->flush());
  writer_->call([&](Recorder& r) {
    return r.robot_exited(match_, RobotId{"left", 2},
                          {.signal = 9, .cycle = 812, .killed_by_request = true});
  }).get();
  // An award at the kill cycle that still names the dead robot is no re-award.
  emit("left-1", 812, {{"event", "award"}, {"assignees", {2}}, {"reassigned", false},
                       {"self", false}, {"task", held}});
  emit("left-3", 826, {{"event", "award"}, {"assignees", {3}}, {"reassigned", true},
                       {"self", true}, {"task", held}});
  task_state("left-1", 830, held, "awarded", {3});
  EXPECT_TRUE(writer_->flush());

  auto summary = queries_->summary(match_);
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_EQ(*summary, json::parse(R"({
    "match":1,"status":"finished","score":{"left":2,"right":0},"cycles":6000,
    "messages":{
      "left":{"coordinator":{"sent":2,"heard":1,"blocked":0},
              "sequencer":{"sent":0,"heard":0,"blocked":1},
              "unknown":{"sent":0,"heard":1,"blocked":0}},
      "right":{"coordinator":{"sent":1,"heard":0,"blocked":0}}},
    "tasks":{"injected":3,"completed":1,"failed":0,"expired":1,"cancelled":0},
    "kills":[{"robot":"left-2","cycle":812,"tasks":[1],"reawarded_after_cycles":14}],
    "agreement":{
      "left":{"task_cycles":5881,"disagreed_cycles":0,"disagreement":0.0,"max_reawards":0,
              "tasks":[{"task":1,"task_cycles":5881,"disagreed_cycles":0,"reawards":0},
                       {"task":2,"task_cycles":0,"disagreed_cycles":0,"reawards":0}]},
      "right":{"task_cycles":0,"disagreed_cycles":0,"disagreement":null,"max_reawards":0,
               "tasks":[{"task":51,"task_cycles":0,"disagreed_cycles":0,"reawards":0}]}},
    "telemetry":{"stored":12,"dropped":0}})"));
  EXPECT_EQ(queries_->summary(5).error().code, kMatchNotFound);
}

TEST_F(QueriesTest, ReadsWhileTheWriterWrites) {
  std::thread producer([&] {
    for (int cycle = 0; cycle < 2000; ++cycle) {
      emit("left-1", cycle, {{"event", "bid"}, {"own", true}, {"task", 1}, {"unum", 1},
                             {"utility", 50}});
    }
  });
  std::vector<std::thread> readers;
  for (int i = 0; i < 3; ++i) {
    readers.emplace_back([&] {
      std::int64_t last = 0;
      for (int n = 0; n < 50; ++n) {
        auto list = queries_->history(match_, HistoryKind::Bids, {}, Page{.limit = 10});
        ASSERT_TRUE(list) << list.error().message;
        const auto total = (*list)["total"].get<std::int64_t>();
        EXPECT_GE(total, last);  // committed rows never disappear
        last = total;
      }
    });
  }
  producer.join();
  for (auto& reader : readers) reader.join();
  EXPECT_TRUE(writer_->flush());
  EXPECT_EQ((*queries_->history(match_, HistoryKind::Bids, {}, Page{}))["total"], 2000);
}

}  // namespace
}  // namespace hamr::server::store
