#pragma once

#include <ctime>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "rcss/side.hpp"
#include "sim/log/log_file.hpp"
#include "sim/log/log_name.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::log {

// The RCL text log (§10.2): one `TIME,STOPPAGE\tTEXT` line per received
// datagram and referee message. Buffered like GameLog. One per match; not
// thread-safe.
class TextLog {
 public:
  // Opens text_log_dir/incomplete.rcl (text_log_fixed_name.rcl when
  // text_log_fixed), creating the directory.
  [[nodiscard]] static tl::expected<TextLog, std::string> open(
      const rcss::params::ServerParams& params, const std::tm& start);

  // `Recv TEAM_UNUM: CMD` for a datagram from `player`.
  void recv_player(const world::World& world, const world::Player& player,
                   std::string_view command);
  // `Recv Coach: CMD` for a datagram from the trainer.
  void recv_trainer(const world::World& world, std::string_view command);
  // `Recv TEAM_Coach: CMD` for a datagram from the online coach of `side`.
  void recv_online_coach(const world::World& world, rcss::Side side, std::string_view command);
  // `(referee MSG)`.
  void referee(const world::World& world, std::string_view message);

  void flush();

  // Closes and (unless text_log_fixed) renames to the final name. Returns
  // the final path.
  [[nodiscard]] tl::expected<std::string, std::string> close(const world::World& world,
                                                             const CoachNames& coaches);

  const std::string& path() const { return file_.path(); }

 private:
  TextLog(LogFile file, const rcss::params::ServerParams& params, const std::tm& start);
  void begin_line(const world::World& world);

  LogFile file_;
  bool fixed_ = false;
  bool dated_ = true;
  std::string dir_;
  std::string date_format_;
  std::tm start_{};
};

}  // namespace hamr::sim::log
