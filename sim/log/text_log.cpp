#include "sim/log/text_log.hpp"

#include "sim/sensors/text_format.hpp"

namespace hamr::sim::log {

namespace {

constexpr std::string_view kTextLogSuffix = ".rcl";

}  // namespace

TextLog::TextLog(LogFile file, const rcss::params::ServerParams& params, const std::tm& start)
    : file_(std::move(file)),
      fixed_(params.text_log_fixed),
      dated_(params.text_log_dated),
      dir_(params.text_log_dir),
      date_format_(params.log_date_format),
      start_(start) {}

tl::expected<TextLog, std::string> TextLog::open(const rcss::params::ServerParams& params,
                                                 const std::tm& start) {
  auto file = LogFile::open(open_log_path(params.text_log_dir, params.text_log_fixed,
                                          params.text_log_fixed_name, kTextLogSuffix));
  if (!file) {
    return tl::make_unexpected(file.error());
  }
  return TextLog(std::move(*file), params, start);
}

void TextLog::begin_line(const world::World& world) {
  std::string& out = file_.buffer();
  sensors::append_int(out, world.time);
  out.push_back(',');
  sensors::append_int(out, world.stoppage_time);
  out.push_back('\t');
}

void TextLog::recv_player(const world::World& world, const world::Player& player,
                          std::string_view command) {
  begin_line(world);
  std::string& out = file_.buffer();
  out += "Recv ";
  out += world.team(player.side).name;
  out.push_back('_');
  sensors::append_int(out, player.unum);
  out += ": ";
  out += command;
  out.push_back('\n');
  file_.commit();
}

void TextLog::recv_trainer(const world::World& world, std::string_view command) {
  begin_line(world);
  std::string& out = file_.buffer();
  out += "Recv Coach: ";
  out += command;
  out.push_back('\n');
  file_.commit();
}

void TextLog::recv_online_coach(const world::World& world, rcss::Side side,
                                std::string_view command) {
  begin_line(world);
  std::string& out = file_.buffer();
  out += "Recv ";
  out += world.team(side).name;
  out += "_Coach: ";
  out += command;
  out.push_back('\n');
  file_.commit();
}

void TextLog::referee(const world::World& world, std::string_view message) {
  begin_line(world);
  std::string& out = file_.buffer();
  out += "(referee ";
  out += message;
  out += ")\n";
  file_.commit();
}

void TextLog::flush() { file_.flush(); }

tl::expected<std::string, std::string> TextLog::close(const world::World& world,
                                                      const CoachNames& coaches) {
  if (fixed_) {
    file_.close();
    return file_.path();
  }
  const std::string final_path =
      final_log_path(dir_, dated_, date_format_, start_, team_name_score(world, coaches),
                     std::string(kTextLogSuffix));
  auto renamed = file_.close_and_rename(final_path);
  if (!renamed) {
    return tl::make_unexpected(renamed.error());
  }
  return final_path;
}

}  // namespace hamr::sim::log
