#pragma once

#include <string>
#include <string_view>

#include "server/match/frame.hpp"
#include "server/match/match_state.hpp"

namespace hamr::server::match {

// What a MatchRunner reports. Every call comes from the runner's strand, in
// the order things happened, never with a runner lock held (an observer may
// call back into the runner). Implementations must not block for long: the
// match's I/O waits while they run.
class MatchObserver {
 public:
  virtual ~MatchObserver() = default;

  // The match status, score or error changed (also once per status step:
  // running, then finished/failed/stopped with the final score).
  virtual void on_status(const MatchInfo& match) = 0;
  // One monitor frame (every cycle the server shows).
  virtual void on_frame(long long match_id, const Frame& frame) = 0;
  // One stdout line of a robot: an agent telemetry JSON line, unparsed
  // (the observer's to keep: moved, not copied, into the store).
  virtual void on_telemetry(long long match_id, const std::string& robot_id,
                            std::string line) = 0;
  // A robot process started, was killed, exited or was restarted; `robot`
  // is its state after the change.
  virtual void on_process(long long match_id, const RobotInfo& robot) = 0;
  // A restart of `robot` was asked during play and waits for the next
  // stoppage (`robot.restart_pending` says why); its process, if any, is
  // being killed. Later on_process calls carry the same field until the
  // new process starts. Heard again with `restart_pending` empty when a
  // kill dropped the pending restart.
  virtual void on_restart_pending(long long match_id, const RobotInfo& robot) = 0;
  // A notable runner event with no better home ("server_started",
  // "server_exited", "trainer_reply", "spawn_failed" ...), for the event log.
  virtual void on_log(long long match_id, const std::string& kind, const std::string& text) = 0;
};

}  // namespace hamr::server::match
