#include "rcss/sensors/fullstate.hpp"

#include <fmt/format.h>

#include "rcss/sensors/fields.hpp"

namespace hamr::rcss::sensors {
namespace {

using Result = tl::expected<void, SensorError>;

Result bad_fullstate(std::string_view what) {
  return fail(fmt::format("malformed fullstate {}", what));
}

// Reads `(NAME N)` sub-fields of the arm.
std::optional<Fullstate::Arm> read_arm(sexpr::Node field) {
  Fullstate::Arm arm;
  bool movable = false;
  bool expires = false;
  bool target = false;
  bool count = false;
  for (std::size_t i = 1; i < field.size(); ++i) {
    sexpr::Node sub = field[i];
    const std::string_view name = sub.head();
    if (name == "target" && sub.size() == 3 && real_at(sub, 1) && real_at(sub, 2)) {
      arm.target_distance = *real_at(sub, 1);
      arm.target_direction = *real_at(sub, 2);
      target = true;
    } else if (auto value = int_field(sub); value && name == "movable") {
      arm.movable = *value;
      movable = true;
    } else if (value && name == "expires") {
      arm.expires = *value;
      expires = true;
    } else if (value && name == "count") {
      arm.count = *value;
      count = true;
    } else {
      return std::nullopt;
    }
  }
  if (!movable || !expires || !target || !count) {
    return std::nullopt;
  }
  return arm;
}

// `(l_1 …)` (v5–7) or `((p l 1 [g] [TYPE]) …)` (v8+) into `player`.
bool read_player_name(sexpr::Node name, Fullstate::Player& player) {
  if (name.is_symbol()) {
    const std::string_view text = name.text();
    if (text.size() < 3 || text[1] != '_') {
      return false;
    }
    auto side = side_from(text.substr(0, 1));
    auto unum = sexpr::parse_integer(text.substr(2));
    if (!side || !unum || *unum < 1 || *unum > 11) {
      return false;
    }
    player.side = *side;
    player.unum = static_cast<int>(*unum);
    return true;
  }
  if (name.head() != "p" || name.size() < 3 || name.size() > 5) {
    return false;
  }
  auto side = side_from(name[1].text());
  auto unum = int_at(name, 2);
  if (!name[1].is_symbol() || !side || !unum) {
    return false;
  }
  player.side = *side;
  player.unum = *unum;
  std::size_t next = 3;
  if (next < name.size() && name[next].is_symbol("g")) {
    player.goalie = true;
    ++next;
  }
  if (next < name.size()) {
    player.type = int_at(name, next);
    if (!player.type) {
      return false;
    }
    ++next;
  }
  return next == name.size();
}

Result read_player(sexpr::Node entry, Fullstate& state) {
  Fullstate::Player player;
  if (!read_player_name(entry[0], player)) {
    return bad_fullstate("player name");
  }
  double numbers[9] = {};
  std::size_t count = 0;
  bool stamina_list = false;
  for (std::size_t i = 1; i < entry.size(); ++i) {
    sexpr::Node item = entry[i];
    if (auto number = item.as_double()) {
      if (count == 9) {
        return bad_fullstate("player numbers");
      }
      numbers[count++] = *number;
    } else if (item.head() == "focus_point" && item.size() == 3 && real_at(item, 1) &&
               real_at(item, 2)) {
      player.focus_distance = real_at(item, 1);
      player.focus_direction = real_at(item, 2);
    } else if (item.head() == "stamina" && (item.size() == 4 || item.size() == 5) &&
               real_at(item, 1) && real_at(item, 2) && real_at(item, 3)) {
      player.stamina = *real_at(item, 1);
      player.effort = *real_at(item, 2);
      player.recovery = *real_at(item, 3);
      player.stamina_capacity = real_at(item, 4);
      if (item.size() == 5 && !player.stamina_capacity) {
        return bad_fullstate("player stamina");
      }
      stamina_list = true;
    } else if (item.is_symbol("t")) {
      player.tackling = true;
    } else if (item.is_symbol("k")) {
      player.kicking = true;
    } else if (item.is_symbol("f")) {
      player.foul_charged = true;
    } else if (item.is_symbol("y")) {
      player.card = commands::Card::Yellow;
    } else if (item.is_symbol("r")) {
      player.card = commands::Card::Red;
    } else {
      return bad_fullstate("player field");
    }
  }
  // v8+: six numbers, two more while pointing; v5–7: six plus stamina,
  // effort and recovery.
  const bool old_form = !stamina_list && count == 9;
  if (!old_form && !(stamina_list && (count == 6 || count == 8))) {
    return bad_fullstate("player numbers");
  }
  player.x = numbers[0];
  player.y = numbers[1];
  player.vx = numbers[2];
  player.vy = numbers[3];
  player.body = numbers[4];
  player.neck = numbers[5];
  if (old_form) {
    player.stamina = numbers[6];
    player.effort = numbers[7];
    player.recovery = numbers[8];
  } else if (count == 8) {
    player.arm_distance = numbers[6];
    player.arm_direction = numbers[7];
  }
  state.players.push_back(std::move(player));
  return {};
}

Result read_ball(sexpr::Node entry, Fullstate& state) {
  if (entry.size() != 5) {
    return bad_fullstate("ball");
  }
  auto x = real_at(entry, 1);
  auto y = real_at(entry, 2);
  auto vx = real_at(entry, 3);
  auto vy = real_at(entry, 4);
  if (!x || !y || !vx || !vy) {
    return bad_fullstate("ball");
  }
  state.ball = Fullstate::Ball{*x, *y, *vx, *vy};
  return {};
}

Result read_entry(sexpr::Node entry, Fullstate& state, bool& has_ball) {
  if (!entry.is_list() || entry.size() == 0) {
    return bad_fullstate("entry");
  }
  sexpr::Node first = entry[0];
  const std::string_view name = entry.head();
  if (name == "pmode" && entry.size() == 2 && entry[1].is_symbol()) {
    state.play_mode_name = entry[1].text();
    state.play_mode = play_mode_from_string(state.play_mode_name);
    return {};
  }
  if (name == "vmode" && entry.size() == 3) {
    auto quality = commands::view_quality_from_string(entry[1].text());
    auto width = commands::view_width_from_string(entry[2].text());
    if (!quality || !width) {
      return bad_fullstate("vmode");
    }
    state.view_quality = *quality;
    state.view_width = *width;
    return {};
  }
  if (name == "count") {
    state.counts.clear();
    for (std::size_t i = 1; i < entry.size(); ++i) {
      auto value = int_at(entry, i);
      if (!value) {
        return bad_fullstate("count");
      }
      state.counts.push_back(*value);
    }
    return {};
  }
  if (name == "arm") {
    state.arm = read_arm(entry);
    return state.arm ? Result{} : bad_fullstate("arm");
  }
  if (name == "score" && entry.size() == 3) {
    state.score_our = int_at(entry, 1);
    state.score_opp = int_at(entry, 2);
    return state.score_our && state.score_opp ? Result{} : bad_fullstate("score");
  }
  if (name == "ball" || (first.is_list() && first.size() == 1 && first[0].is_symbol("b"))) {
    has_ball = true;
    return read_ball(entry, state);
  }
  if (first.is_list() || (first.is_symbol() && first.text().find('_') == 1)) {
    return read_player(entry, state);
  }
  return bad_fullstate("entry");
}

}  // namespace

tl::expected<Fullstate, SensorError> parse_fullstate(sexpr::Node message) {
  if (message.head() != "fullstate") {
    return fail("not a fullstate message");
  }
  auto time = int_at(message, 1);
  if (!time) {
    return fail("fullstate without an integer time");
  }
  Fullstate state;
  state.time = *time;
  bool has_ball = false;
  for (std::size_t i = 2; i < message.size(); ++i) {
    if (auto read = read_entry(message[i], state, has_ball); !read) {
      return tl::unexpected(std::move(read.error()));
    }
  }
  if (!has_ball) {
    return fail("fullstate without the ball");
  }
  return state;
}

}  // namespace hamr::rcss::sensors
