#include "rcss/sensors/see.hpp"

#include <fmt/format.h>

#include "rcss/sensors/fields.hpp"

namespace hamr::rcss::sensors {
namespace {

struct NameKind {
  std::string_view word;
  ObjectKind kind;
  bool close;
};

// Short (v6+) and long (v < 6) first words of object names.
constexpr NameKind kNameKinds[] = {
    {"f", ObjectKind::Flag, false},   {"flag", ObjectKind::Flag, false},
    {"F", ObjectKind::Flag, true},    {"g", ObjectKind::Goal, false},
    {"goal", ObjectKind::Goal, false}, {"G", ObjectKind::Goal, true},
    {"b", ObjectKind::Ball, false},   {"ball", ObjectKind::Ball, false},
    {"B", ObjectKind::Ball, true},    {"p", ObjectKind::Player, false},
    {"player", ObjectKind::Player, false}, {"P", ObjectKind::Player, true},
    {"l", ObjectKind::Line, false},   {"line", ObjectKind::Line, false},
};

// Reads the name list `(f r t 30)`, `(p "Team" 3 goalie)`, `(B)` into
// `object`.
tl::expected<void, SensorError> read_name(sexpr::Node name, SeenObject& object) {
  if (!name.is_list() || name.size() == 0 || !name[0].is_symbol()) {
    return fail("object name is not a list starting with a symbol");
  }
  // The words are distinct: the first match is the only one.
  const std::string_view word = name[0].text();
  const NameKind* found = nullptr;
  for (const NameKind& candidate : kNameKinds) {
    if (word == candidate.word) {
      found = &candidate;
      break;
    }
  }
  if (found == nullptr) {
    return fail(fmt::format("unknown object '{}'", name[0].text()));
  }
  object.kind = found->kind;
  object.close = found->close;
  if (found->close && name.size() != 1) {
    return fail("a close object has a one-letter name");
  }
  if (object.kind != ObjectKind::Player) {
    for (std::size_t i = 0; i < name.size(); ++i) {
      if (!name[i].is_symbol()) {
        return fail("a landmark name holds symbols only");
      }
    }
    if ((object.kind == ObjectKind::Ball) != (name.size() == 1) && !object.close) {
      return fail("a ball name has one word, other landmarks more");
    }
    object.name = join_from(name, 0);
    return {};
  }
  object.name = name[0].text();
  std::size_t next = 1;
  if (next < name.size() && !name[next].is_list()) {
    object.team = name[next].text();
    ++next;
  }
  if (next < name.size()) {
    object.unum = int_at(name, next);
    if (!object.unum || *object.unum < 1) {
      return fail("a player number is a positive integer");
    }
    ++next;
  }
  if (next < name.size() && name[next].is_symbol("goalie")) {
    object.goalie = true;
    ++next;
  }
  if (next != name.size()) {
    return fail("unexpected words in a player name");
  }
  return {};
}

tl::expected<SeenObject, SensorError> read_object(sexpr::Node entry) {
  if (!entry.is_list() || entry.size() == 0) {
    return fail("a seen object is a non-empty list");
  }
  SeenObject object;
  if (auto named = read_name(entry[0], object); !named) {
    return tl::unexpected(named.error());
  }
  double numbers[7] = {};
  std::size_t count = 0;
  std::size_t i = 1;
  for (; i < entry.size(); ++i) {
    auto number = entry[i].as_double();
    if (!number) {
      break;
    }
    if (count == 7) {
      return fail("more than seven numbers for one object");
    }
    numbers[count++] = *number;
  }
  for (; i < entry.size(); ++i) {
    if (entry[i].is_symbol("t")) {
      object.tackling = true;
    } else if (entry[i].is_symbol("k")) {
      object.kicking = true;
    } else {
      return fail("unexpected value after an object's numbers");
    }
  }
  const bool player = object.kind == ObjectKind::Player;
  if (count == 0 || ((count == 3 || count > 4) && !player)) {
    return fail(fmt::format("{} numbers do not fit a {}", count, object.name));
  }
  if (count == 1) {
    object.direction = numbers[0];
    return object;
  }
  object.distance = numbers[0];
  object.direction = numbers[1];
  if (count == 3) {
    object.point_direction = numbers[2];
    return object;
  }
  if (count >= 4) {
    object.dist_change = numbers[2];
    object.dir_change = numbers[3];
  }
  if (count >= 5) {
    object.body_direction = numbers[4];
  }
  if (count >= 6) {
    object.head_direction = numbers[5];
  }
  if (count == 7) {
    object.point_direction = numbers[6];
  }
  return object;
}

}  // namespace

tl::expected<See, SensorError> parse_see(sexpr::Node message) {
  if (message.head() != "see") {
    return fail("not a see message");
  }
  auto time = int_at(message, 1);
  if (!time) {
    return fail("see without an integer time");
  }
  See see{*time, {}};
  see.objects.reserve(message.size() - 2);
  for (std::size_t i = 2; i < message.size(); ++i) {
    auto object = read_object(message[i]);
    if (!object) {
      return tl::unexpected(std::move(object.error()));
    }
    see.objects.push_back(std::move(*object));
  }
  return see;
}

}  // namespace hamr::rcss::sensors
