#include "rcss/sensors/sense_body.hpp"

#include <fmt/format.h>

#include "rcss/sensors/fields.hpp"

namespace hamr::rcss::sensors {
namespace {

using Result = tl::expected<void, SensorError>;

// The sub-field `(NAME …)` of `field` whose head is `name`, if any.
std::optional<sexpr::Node> sub_field(sexpr::Node field, std::string_view name) {
  for (std::size_t i = 1; i < field.size(); ++i) {
    if (field[i].head() == name) {
      return field[i];
    }
  }
  return std::nullopt;
}

// Reads `(NAME N)` inside `field` into `out`.
bool sub_int(sexpr::Node field, std::string_view name, int& out) {
  const std::optional<sexpr::Node> sub = sub_field(field, name);
  if (!sub) {
    return false;
  }
  auto value = int_field(*sub);
  if (!value) {
    return false;
  }
  out = *value;
  return true;
}

Result bad_sense_body(std::string_view name) {
  return fail(fmt::format("malformed sense_body {}", name));
}

Result read_arm(sexpr::Node field, SenseBody& body) {
  SenseBody::Arm arm;
  const std::optional<sexpr::Node> target = sub_field(field, "target");
  if (!sub_int(field, "movable", arm.movable) || !sub_int(field, "expires", arm.expires) ||
      !sub_int(field, "count", arm.count) || !target || target->size() != 3) {
    return bad_sense_body("arm");
  }
  auto distance = real_at(*target, 1);
  auto direction = real_at(*target, 2);
  if (!distance || !direction) {
    return bad_sense_body("arm");
  }
  arm.target_distance = *distance;
  arm.target_direction = *direction;
  body.arm = arm;
  return {};
}

Result read_focus(sexpr::Node field, SenseBody& body) {
  SenseBody::Focus focus;
  const std::optional<sexpr::Node> target = sub_field(field, "target");
  if (!sub_int(field, "count", focus.count) || !target) {
    return bad_sense_body("focus");
  }
  if (target->size() == 3) {
    focus.target_side = side_from((*target)[1].text());
    auto unum = int_at(*target, 2);
    if (!focus.target_side || !(*target)[1].is_symbol() || !unum) {
      return bad_sense_body("focus");
    }
    focus.target_unum = *unum;
  } else if (target->size() != 2 || !(*target)[1].is_symbol("none")) {
    return bad_sense_body("focus");
  }
  body.focus = focus;
  return {};
}

Result read_tackle(sexpr::Node field, SenseBody& body) {
  SenseBody::Tackle tackle;
  if (!sub_int(field, "expires", tackle.expires) || !sub_int(field, "count", tackle.count)) {
    return bad_sense_body("tackle");
  }
  body.tackle = tackle;
  return {};
}

Result read_collision(sexpr::Node field, SenseBody& body) {
  SenseBody::Collision collision;
  if (field.size() == 2 && field[1].is_symbol("none")) {
    body.collision = collision;
    return {};
  }
  if (field.size() < 2) {
    return bad_sense_body("collision");
  }
  for (std::size_t i = 1; i < field.size(); ++i) {
    sexpr::Node item = field[i];
    if (item.size() != 1) {
      return bad_sense_body("collision");
    }
    const std::string_view what = item.head();
    if (what == "ball") {
      collision.ball = true;
    } else if (what == "player") {
      collision.player = true;
    } else if (what == "post") {
      collision.post = true;
    } else {
      return bad_sense_body("collision");
    }
  }
  body.collision = collision;
  return {};
}

Result read_foul(sexpr::Node field, SenseBody& body) {
  SenseBody::Foul foul;
  const std::optional<sexpr::Node> card = sub_field(field, "card");
  if (!sub_int(field, "charged", foul.charged) || !card || card->size() != 2) {
    return bad_sense_body("foul");
  }
  if ((*card)[1].is_symbol("yellow")) {
    foul.card = commands::Card::Yellow;
  } else if ((*card)[1].is_symbol("red")) {
    foul.card = commands::Card::Red;
  } else if (!(*card)[1].is_symbol("none")) {
    return bad_sense_body("foul");
  }
  body.foul = foul;
  return {};
}

// Which required fields were seen.
struct Seen {
  bool view_mode = false;
  bool stamina = false;
  bool speed = false;
  bool kick = false;
  bool dash = false;
  bool turn = false;
  bool say = false;
};

Result read_field(sexpr::Node field, SenseBody& body, Seen& seen) {
  const std::string_view name = field.head();
  if (name == "view_mode") {
    if (field.size() != 3) {
      return bad_sense_body(name);
    }
    auto quality = commands::view_quality_from_string(field[1].text());
    auto width = commands::view_width_from_string(field[2].text());
    if (!quality || !width) {
      return bad_sense_body(name);
    }
    body.view_quality = *quality;
    body.view_width = *width;
    seen.view_mode = true;
    return {};
  }
  if (name == "stamina") {
    auto stamina = real_at(field, 1);
    auto effort = real_at(field, 2);
    if (!stamina || !effort || field.size() > 4) {
      return bad_sense_body(name);
    }
    body.stamina = *stamina;
    body.effort = *effort;
    if (field.size() == 4) {
      body.stamina_capacity = real_at(field, 3);
      if (!body.stamina_capacity) {
        return bad_sense_body(name);
      }
    }
    seen.stamina = true;
    return {};
  }
  if (name == "speed") {
    auto speed = real_at(field, 1);
    if (!speed || field.size() > 3) {
      return bad_sense_body(name);
    }
    body.speed = *speed;
    if (field.size() == 3) {
      body.speed_direction = real_at(field, 2);
      if (!body.speed_direction) {
        return bad_sense_body(name);
      }
    }
    seen.speed = true;
    return {};
  }
  if (name == "head_angle") {
    body.head_angle = field.size() == 2 ? real_at(field, 1) : std::nullopt;
    return body.head_angle ? Result{} : bad_sense_body(name);
  }
  if (name == "focus_point") {
    auto distance = real_at(field, 1);
    auto direction = real_at(field, 2);
    if (!distance || !direction || field.size() != 3) {
      return bad_sense_body(name);
    }
    body.focus_point = SenseBody::FocusPoint{*distance, *direction};
    return {};
  }
  if (name == "arm") {
    return read_arm(field, body);
  }
  if (name == "focus") {
    return read_focus(field, body);
  }
  if (name == "tackle") {
    return read_tackle(field, body);
  }
  if (name == "collision") {
    return read_collision(field, body);
  }
  if (name == "foul") {
    return read_foul(field, body);
  }
  struct Counter {
    std::string_view name;
    int* required;
    std::optional<int>* optional;
    bool* seen;
  };
  const Counter counters[] = {
      {"kick", &body.kick_count, nullptr, &seen.kick},
      {"dash", &body.dash_count, nullptr, &seen.dash},
      {"turn", &body.turn_count, nullptr, &seen.turn},
      {"say", &body.say_count, nullptr, &seen.say},
      {"turn_neck", nullptr, &body.turn_neck_count, nullptr},
      {"catch", nullptr, &body.catch_count, nullptr},
      {"move", nullptr, &body.move_count, nullptr},
      {"change_view", nullptr, &body.change_view_count, nullptr},
      {"change_focus", nullptr, &body.change_focus_count, nullptr},
  };
  for (const Counter& counter : counters) {
    if (name != counter.name) {
      continue;
    }
    auto value = int_field(field);
    if (!value) {
      return bad_sense_body(name);
    }
    if (counter.required != nullptr) {
      *counter.required = *value;
      *counter.seen = true;
    } else {
      *counter.optional = *value;
    }
    return {};
  }
  // Fields of later protocol versions are skipped.
  return {};
}

}  // namespace

tl::expected<SenseBody, SensorError> parse_sense_body(sexpr::Node message) {
  if (message.head() != "sense_body") {
    return fail("not a sense_body message");
  }
  auto time = int_at(message, 1);
  if (!time) {
    return fail("sense_body without an integer time");
  }
  SenseBody body;
  body.time = *time;
  Seen seen;
  for (std::size_t i = 2; i < message.size(); ++i) {
    if (!message[i].is_list() || message[i].head().empty()) {
      return fail("a sense_body field is a named list");
    }
    if (auto read = read_field(message[i], body, seen); !read) {
      return tl::unexpected(std::move(read.error()));
    }
  }
  if (!seen.view_mode || !seen.stamina || !seen.speed || !seen.kick || !seen.dash || !seen.turn ||
      !seen.say) {
    return fail("sense_body lacks view_mode, stamina, speed or a basic counter");
  }
  return body;
}

}  // namespace hamr::rcss::sensors
