#include "sim/log/game_log.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "sim/log/show.hpp"

namespace hamr::sim::log {

namespace {

constexpr std::string_view kGameLogSuffix = ".rcg";
constexpr int kMessageBoard = 1;
constexpr int kLogBoard = 2;

}  // namespace

GameLog::GameLog(LogFile file, const rcss::params::ServerParams& params, const std::tm& start)
    : file_(std::move(file)),
      version_(params.game_log_version),
      fixed_(params.game_log_fixed),
      record_messages_(params.record_messages),
      dated_(params.game_log_dated),
      dir_(params.game_log_dir),
      date_format_(params.log_date_format),
      start_(start) {}

tl::expected<GameLog, std::string> GameLog::open(const rcss::params::ServerParams& params,
                                                 const std::tm& start) {
  if (params.game_log_version < 4 || params.game_log_version > 6) {
    return tl::make_unexpected(fmt::format(
        "game_log_version {} is not supported (text logs 4, 5, 6 only)", params.game_log_version));
  }
  auto file = LogFile::open(open_log_path(params.game_log_dir, params.game_log_fixed,
                                          params.game_log_fixed_name, kGameLogSuffix));
  if (!file) {
    return tl::make_unexpected(file.error());
  }
  return GameLog(std::move(*file), params, start);
}

void GameLog::write_header(const world::World& world, std::string_view player_param_message) {
  std::string& out = file_.buffer();
  out += "ULG";
  out += std::to_string(version_);
  out.push_back('\n');
  out += world.params.to_message(rcss::params::ServerParams::kMonitorVersion);
  out.push_back('\n');
  out += player_param_message;
  out.push_back('\n');
  for (const rcss::params::PlayerType& type : world.player_types) {
    out += type.to_message(rcss::params::ServerParams::kMonitorVersion);
    out.push_back('\n');
  }
  file_.flush();
}

void GameLog::record_step(const world::World& world) {
  if (world.play_mode != rcss::PlayMode::BeforeKickOff &&
      world.play_mode != rcss::PlayMode::TimeOver) {
    write_step(world);
  } else if (world.play_mode == rcss::PlayMode::TimeOver && !time_over_written_) {
    write_step(world);
    time_over_written_ = true;
  }
}

void GameLog::write_step(const world::World& world) {
  std::string& out = file_.buffer();
  if (world.play_mode != last_mode_) {
    last_mode_ = world.play_mode;
    render_playmode(out, world);
    out.push_back('\n');
  }
  bool team_changed = false;
  for (std::size_t i = 0; i < 2; ++i) {
    const world::Team& team = world.teams[i];
    const int taken = team.penalty_scored + team.penalty_missed;
    if (team.name != last_names_[i] || team.score != last_scores_[i] ||
        taken != last_penalties_[i]) {
      team_changed = true;
      last_names_[i] = team.name;
      last_scores_[i] = team.score;
      last_penalties_[i] = taken;
    }
  }
  if (team_changed) {
    render_team(out, world);
    out.push_back('\n');
  }
  render_show_body(out, world, version_ - 1);
  out.push_back('\n');
  file_.commit();
}

void GameLog::write_msg(int time, int board, std::string_view text) {
  std::string& out = file_.buffer();
  const std::size_t text_start = out.size() + fmt::formatted_size("(msg {} {} \"", time, board);
  render_msg(out, time, board, text);
  std::replace(out.begin() + static_cast<std::ptrdiff_t>(text_start), out.end(), '\n', ' ');
  out.push_back('\n');
  file_.commit();
}

void GameLog::record_message(const world::World& world, std::string_view text) {
  if (record_messages_ && world.play_mode != rcss::PlayMode::TimeOver) {
    write_msg(world.time, kLogBoard, text);
  }
}

void GameLog::flush() { file_.flush(); }

tl::expected<std::string, std::string> GameLog::close(const world::World& world,
                                                      const CoachNames& coaches) {
  const std::string names = team_name_score(world, coaches);
  std::array<char, 32> stamp{};
  const std::size_t n = std::strftime(stamp.data(), stamp.size(), "%Y%m%d%H%M", &start_);
  write_msg(world.time, kMessageBoard,
            fmt::format("(result {} {})", std::string_view(stamp.data(), n), names));
  render_team(file_.buffer(), world);
  file_.buffer().push_back('\n');
  if (fixed_) {
    file_.close();
    return file_.path();
  }
  const std::string final_path =
      final_log_path(dir_, dated_, date_format_, start_, names, std::string(kGameLogSuffix));
  auto renamed = file_.close_and_rename(final_path);
  if (!renamed) {
    return tl::make_unexpected(renamed.error());
  }
  return final_path;
}

}  // namespace hamr::sim::log
