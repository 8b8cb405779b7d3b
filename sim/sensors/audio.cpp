#include "sim/sensors/audio.hpp"

#include <algorithm>

#include "rcss/geometry/angles.hpp"
#include "sim/sensors/text_format.hpp"

namespace hamr::sim::sensors {

namespace {

using rcss::geometry::angle_of;
using rcss::geometry::normalize_rad;

constexpr std::string_view kOnlineCoachLeft = "online_coach_left";
constexpr std::string_view kOnlineCoachRight = "online_coach_right";

std::string_view online_coach_name(rcss::Side side) {
  return side == rcss::Side::Left ? kOnlineCoachLeft : kOnlineCoachRight;
}

int slot_of(const world::Player& p) { return rcss::side_index(p.side) * 11 + p.unum - 1; }

// Direction of `speaker` relative to the listener's body.
double direction_from_body(const world::Player& listener, const world::Player& speaker) {
  return normalize_rad(angle_of(speaker.pos - listener.pos) - listener.body);
}

bool within_cut(const world::World& world, const world::Player& a, const world::Player& b) {
  const double cut = world.params.audio_cut_dist;
  return (a.pos - b.pos).squaredNorm() <= cut * cut;
}

// `(hear T NAME "MSG")` (v7+) or `(hear T NAME MSG)`.
void append_named(std::string& out, int time, std::string_view name, std::string_view message,
                  bool quoted) {
  out += "(hear ";
  append_int(out, time);
  out.push_back(' ');
  out += name;
  out.push_back(' ');
  if (quoted) {
    out.push_back('"');
  }
  out += message;
  if (quoted) {
    out.push_back('"');
  }
  out.push_back(')');
}

}  // namespace

Audio::Audio(const rcss::params::ServerParams& params) : hear_max_(params.hear_max) {
  for (int slot = 0; slot < 22; ++slot) {
    reset_listener(slot);
  }
}

void Audio::reset_listener(int slot) {
  Listener& l = listeners_[static_cast<std::size_t>(slot)];
  l.capacity_team = hear_max_;
  l.capacity_opponent = hear_max_;
  l.complete = {true, true};
  l.partial = {false, false};
  l.clang_min = 0;
  l.clang_max = 0;
  l.heard.clear();
  std::erase_if(self_says_, [slot](const Heard& h) { return h.speaker == slot; });
}

void Audio::set_ear(int slot, bool on, std::optional<rcss::Side> side, bool complete,
                    bool partial) {
  Listener& l = listeners_[static_cast<std::size_t>(slot)];
  for (rcss::Side s : {rcss::Side::Left, rcss::Side::Right}) {
    if (side && *side != s) {
      continue;
    }
    const auto i = static_cast<std::size_t>(rcss::side_index(s));
    if (complete) {
      l.complete[i] = on;
    }
    if (partial) {
      l.partial[i] = on;
    }
  }
}

void Audio::set_clang_range(int slot, int min_version, int max_version) {
  Listener& l = listeners_[static_cast<std::size_t>(slot)];
  l.clang_min = min_version;
  l.clang_max = max_version;
}

bool Audio::trainer_hears(const world::World& world, const CoachListeners& coaches) const {
  return coaches.trainer_connected && coaches.trainer_ear &&
         (world.params.coach || world.params.coach_w_referee);
}

void Audio::player_say(const world::World& world, const world::Player& speaker,
                       std::string_view message, const CoachListeners& coaches,
                       AudioSink& sink) {
  const int speaker_slot = slot_of(speaker);
  for (int slot = 0; slot < 22; ++slot) {
    const world::Player& p = world.players[static_cast<std::size_t>(slot)];
    if (!p.connected) {
      continue;
    }
    Listener& l = listeners_[static_cast<std::size_t>(slot)];
    if (slot == speaker_slot) {
      if (p.version >= 8) {
        self_says_.push_back({slot, std::string(message)});
      } else {
        buffer_.clear();
        append_named(buffer_, world.time, "self", message, p.version >= 7);
        sink.to_player(slot, buffer_);
      }
      continue;
    }
    if (!within_cut(world, p, speaker)) {
      continue;
    }
    if (p.version >= 8) {
      const auto side = static_cast<std::size_t>(rcss::side_index(speaker.side));
      if (l.complete[side] || l.partial[side]) {
        l.heard.push_back({speaker_slot, std::string(message)});
      }
    } else {
      deliver_now(world, slot, p, l, speaker, message, sink);
    }
  }

  if (trainer_hears(world, coaches)) {
    buffer_.clear();
    if (coaches.trainer_version >= 7) {
      buffer_ += "(hear ";
      append_int(buffer_, world.time);
      buffer_.push_back(' ');
      append_player_name(buffer_, world, speaker, std::nullopt, false);
      buffer_ += " \"";
      buffer_ += message;
      buffer_ += "\")";
    } else {
      buffer_ += "(hear ";
      append_player_name(buffer_, world, speaker, std::nullopt, true);
      append_sp_int(buffer_, world.time);
      buffer_.push_back(' ');
      buffer_ += message;
      buffer_.push_back(')');
    }
    sink.to_trainer(buffer_);
  }
  for (rcss::Side side : {rcss::Side::Left, rcss::Side::Right}) {
    const auto i = static_cast<std::size_t>(rcss::side_index(side));
    if (!coaches.online_coach_connected[i]) {
      continue;
    }
    const bool v7 = coaches.online_coach_version[i] >= 7;
    buffer_.clear();
    buffer_ += "(hear ";
    append_int(buffer_, world.time);
    buffer_.push_back(' ');
    append_player_name(buffer_, world, speaker, side, !v7);
    buffer_.push_back(' ');
    if (v7) {
      buffer_.push_back('"');
    }
    buffer_ += message;
    if (v7) {
      buffer_.push_back('"');
    }
    buffer_.push_back(')');
    sink.to_online_coach(side, buffer_);
  }
}

void Audio::deliver_now(const world::World& world, int slot, const world::Player& listener_player,
                        Listener& listener, const world::Player& speaker,
                        std::string_view message, AudioSink& sink) {
  const bool teammate = speaker.side == listener_player.side;
  int& capacity = teammate ? listener.capacity_team : listener.capacity_opponent;
  if (capacity < world.params.hear_decay) {
    return;
  }
  const double dir = direction_from_body(listener_player, speaker);
  const bool v7 = listener_player.version >= 7;
  buffer_.clear();
  buffer_ += "(hear ";
  append_int(buffer_, world.time);
  append_sp_int(buffer_, v7 ? rounded_degrees(dir) : truncated_degrees(dir));
  buffer_.push_back(' ');
  if (v7) {
    buffer_.push_back('"');
  }
  buffer_ += message;
  if (v7) {
    buffer_.push_back('"');
  }
  buffer_.push_back(')');
  sink.to_player(slot, buffer_);
  capacity -= world.params.hear_decay;
}

void Audio::trainer_say(const world::World& world, std::string_view message,
                        const CoachListeners& coaches, AudioSink& sink) {
  for (int slot = 0; slot < 22; ++slot) {
    const world::Player& p = world.players[static_cast<std::size_t>(slot)];
    if (!p.connected || p.version >= 8) {
      continue;
    }
    buffer_.clear();
    append_named(buffer_, world.time, p.version >= 7 ? "coach" : "referee", message,
                 p.version >= 7);
    sink.to_player(slot, buffer_);
  }
  trainer_says_.emplace_back(message);

  if (trainer_hears(world, coaches)) {
    buffer_.clear();
    if (coaches.trainer_version >= 7) {
      append_named(buffer_, world.time, "referee", message, true);
    } else {
      buffer_ += "(hear referee ";
      append_int(buffer_, world.time);
      buffer_.push_back(' ');
      buffer_ += message;
      buffer_.push_back(')');
    }
    sink.to_trainer(buffer_);
  }
  for (rcss::Side side : {rcss::Side::Left, rcss::Side::Right}) {
    if (coaches.online_coach_connected[static_cast<std::size_t>(rcss::side_index(side))]) {
      buffer_.clear();
      append_named(buffer_, world.time, "referee", message, false);
      sink.to_online_coach(side, buffer_);
    }
  }
}

void Audio::online_coach_say(const world::World& world, rcss::Side side, std::string_view clang,
                             int clang_version, const CoachListeners& coaches,
                             AudioSink& sink) {
  for (int slot = 0; slot < 22; ++slot) {
    const world::Player& p = world.players[static_cast<std::size_t>(slot)];
    if (!p.connected || p.side != side) {
      continue;
    }
    const Listener& l = listeners_[static_cast<std::size_t>(slot)];
    const bool supported = l.clang_min <= clang_version && clang_version <= l.clang_max;
    buffer_.clear();
    append_named(buffer_, world.time, online_coach_name(side),
                 supported ? clang : std::string_view("(unsupported_clang)"), false);
    sink.to_player(slot, buffer_);
  }
  if (trainer_hears(world, coaches)) {
    buffer_.clear();
    if (coaches.trainer_version >= 7) {
      append_named(buffer_, world.time, online_coach_name(side), clang, true);
    } else {
      buffer_ += "(hear ";
      buffer_ += online_coach_name(side);
      append_sp_int(buffer_, world.time);
      buffer_.push_back(' ');
      buffer_ += clang;
      buffer_.push_back(')');
    }
    sink.to_trainer(buffer_);
  }
}

void Audio::referee_say(const world::World& world, std::string_view message,
                        const CoachListeners& coaches, AudioSink& sink) {
  buffer_.clear();
  append_named(buffer_, world.time, "referee", message, false);
  for (int slot = 0; slot < 22; ++slot) {
    if (world.players[static_cast<std::size_t>(slot)].connected) {
      sink.to_player(slot, buffer_);
    }
  }
  for (rcss::Side side : {rcss::Side::Left, rcss::Side::Right}) {
    if (coaches.online_coach_connected[static_cast<std::size_t>(rcss::side_index(side))]) {
      sink.to_online_coach(side, buffer_);
    }
  }
  if (trainer_hears(world, coaches)) {
    buffer_.clear();
    buffer_ += "(hear referee ";
    append_int(buffer_, world.time);
    buffer_.push_back(' ');
    buffer_ += message;
    buffer_.push_back(')');
    sink.to_trainer(buffer_);
  }
}

void Audio::new_cycle(const world::World& world, std::mt19937& rng, AudioSink& sink) {
  const int hear_max = world.params.hear_max;
  const int hear_inc = world.params.hear_inc;
  for (Listener& l : listeners_) {
    l.capacity_team = std::min(l.capacity_team + hear_inc, hear_max);
    l.capacity_opponent = std::min(l.capacity_opponent + hear_inc, hear_max);
  }

  for (int slot = 0; slot < 22; ++slot) {
    const world::Player& p = world.players[static_cast<std::size_t>(slot)];
    Listener& l = listeners_[static_cast<std::size_t>(slot)];
    if (!p.connected || p.version < 8) {
      l.heard.clear();
      continue;
    }
    for (const std::string& message : trainer_says_) {
      buffer_.clear();
      append_named(buffer_, world.time, "coach", message, true);
      sink.to_player(slot, buffer_);
    }
    for (const Heard& h : self_says_) {
      if (h.speaker == slot) {
        buffer_.clear();
        append_named(buffer_, world.time, "self", h.message, true);
        sink.to_player(slot, buffer_);
      }
    }
    // Messages from the attentionto target first, each pick uniform among
    // the remaining candidates (rcssserver Focused/Unfocused::getMsg).
    std::optional<int> focus;
    if (p.attention_side && p.attention_unum >= 1 && p.attention_unum <= 11) {
      focus = rcss::side_index(*p.attention_side) * 11 + p.attention_unum - 1;
    }
    while (!l.heard.empty()) {
      std::size_t begin = 0;
      std::size_t count = l.heard.size();
      if (focus) {
        const auto first_focused = std::stable_partition(
            l.heard.begin(), l.heard.end(), [&](const Heard& h) { return h.speaker == *focus; });
        const auto focused = static_cast<std::size_t>(first_focused - l.heard.begin());
        if (focused > 0) {
          count = focused;
        }
      }
      std::size_t pick = begin;
      if (count > 1) {
        pick = std::uniform_int_distribution<std::size_t>(0, count - 1)(rng);
      }
      const Heard heard = std::move(l.heard[pick]);
      l.heard.erase(l.heard.begin() + static_cast<std::ptrdiff_t>(pick));
      deliver_queued(world, slot, p, l, heard, sink);
    }
  }
  trainer_says_.clear();
  self_says_.clear();
}

void Audio::deliver_queued(const world::World& world, int slot,
                           const world::Player& listener_player, Listener& listener,
                           const Heard& heard, AudioSink& sink) {
  const world::Player& speaker = world.players[static_cast<std::size_t>(heard.speaker)];
  const bool teammate = speaker.side == listener_player.side;
  const auto side = static_cast<std::size_t>(rcss::side_index(speaker.side));
  int& capacity = teammate ? listener.capacity_team : listener.capacity_opponent;
  buffer_.clear();
  if (capacity >= world.params.hear_decay) {
    if (!listener.complete[side]) {
      return;
    }
    buffer_ += "(hear ";
    append_int(buffer_, world.time);
    append_sp_int(buffer_, truncated_degrees(direction_from_body(listener_player, speaker)));
    if (teammate) {
      buffer_ += " our ";
      append_int(buffer_, speaker.unum);
    } else {
      buffer_ += " opp";
    }
    buffer_ += " \"";
    buffer_ += heard.message;
    buffer_ += "\")";
    capacity -= world.params.hear_decay;
  } else {
    if (!listener.partial[side]) {
      return;
    }
    buffer_ += "(hear ";
    append_int(buffer_, world.time);
    if (teammate) {
      buffer_ += " our ";
      append_int(buffer_, speaker.unum);
    } else {
      buffer_ += " opp";
    }
    buffer_.push_back(')');
  }
  sink.to_player(slot, buffer_);
}

}  // namespace hamr::sim::sensors
