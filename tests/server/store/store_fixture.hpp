#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/store/queries.hpp"
#include "server/store/records.hpp"
#include "server/store/telemetry_writer.hpp"

namespace hamr::server::store::testing {

// A match of the two teams with an empty config and no ports.
inline NewMatch new_match(const std::string& left, const std::string& left_architecture,
                          const std::string& right, const std::string& right_architecture) {
  return NewMatch{.config = nlohmann::json::object(),
                  .left_name = left,
                  .left_architecture = left_architecture,
                  .right_name = right,
                  .right_architecture = right_architecture,
                  .created_at = {}};
}

// An in-memory store (writer + queries) with one match whose 2×`robots`
// robot slots exist and have a running process. Tests submit lines, flush,
// then query.
class StoreFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    auto writer = TelemetryWriter::open(":memory:");
    ASSERT_TRUE(writer) << writer.error().message;
    writer_ = std::move(*writer);
    auto queries = Queries::open(writer_->uri());
    ASSERT_TRUE(queries) << queries.error().message;
    queries_ = std::move(*queries);
    match_ = create_match("HAMR", "hamr", "Reactive", "reactive");
  }

  std::int64_t create_match(const std::string& left, const std::string& left_arch,
                            const std::string& right, const std::string& right_arch,
                            int robots = 3) {
    NewMatch match;
    match.config = {{"left", {{"name", left}}}, {"right", {{"name", right}}}, {"seed", 7}};
    match.seed = 7;
    match.left_name = left;
    match.left_architecture = left_arch;
    match.right_name = right;
    match.right_architecture = right_arch;
    match.player_port = 6000;
    match.trainer_port = 6001;
    match.coach_port = 6002;
    match.created_at = "2026-12-15T02:00:00Z";
    const auto id = writer_
                        ->call([&](Recorder& recorder) {
                          auto created = recorder.create_match(match);
                          for (int unum = 1; unum <= robots && created; ++unum) {
                            for (const char* side : {"left", "right"}) {
                              const RobotId robot{side, unum};
                              EXPECT_TRUE(recorder.add_robot(
                                  *created, {robot, side == std::string("left") ? left : right,
                                             unum == 1}));
                              EXPECT_TRUE(recorder.robot_started(*created, robot, 1000 + unum, 0));
                            }
                          }
                          return created;
                        })
                        .get();
    EXPECT_TRUE(id) << id.error().message;
    return id.value_or(0);
  }

  // Submits a telemetry event of `robot` (the common stamp is added).
  void emit(const std::string& robot, int cycle, nlohmann::json event) {
    event["cycle"] = cycle;
    event["robot"] = std::stoi(robot.substr(robot.find('-') + 1));
    event["team"] = "HAMR";
    ASSERT_TRUE(writer_->submit(match_, robot, event.dump()));
  }

  std::unique_ptr<TelemetryWriter> writer_;
  std::unique_ptr<Queries> queries_;
  std::int64_t match_ = 0;
};

}  // namespace hamr::server::store::testing
