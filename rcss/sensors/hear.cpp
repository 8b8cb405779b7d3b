#include "rcss/sensors/hear.hpp"

#include "rcss/sensors/fields.hpp"
#include "rcss/sexpr/writer.hpp"

namespace hamr::rcss::sensors {
namespace {

using Result = tl::expected<void, SensorError>;

// Fills source, team and unum from a named sender: a keyword or, for
// coaches, `(p "TEAM" UNUM)`. Returns false for anything else.
bool read_sender(sexpr::Node sender, Hear& hear) {
  if (sender.is_list()) {
    if (sender.head() != "p" || sender.size() != 3 || sender[1].is_list()) {
      return false;
    }
    hear.unum = int_at(sender, 2);
    hear.team = sender[1].text();
    hear.source = HearSource::NamedPlayer;
    return hear.unum.has_value();
  }
  if (!sender.is_symbol()) {
    return false;
  }
  const std::string_view name = sender.text();
  if (name == "referee") {
    hear.source = HearSource::Referee;
  } else if (name == "self") {
    hear.source = HearSource::Self;
  } else if (name == "coach") {
    hear.source = HearSource::Trainer;
  } else if (name == "online_coach_left") {
    hear.source = HearSource::OnlineCoachLeft;
  } else if (name == "online_coach_right") {
    hear.source = HearSource::OnlineCoachRight;
  } else {
    return false;
  }
  return true;
}

// The message from `message[first…]`: a CLANG list is kept as a value too.
Result read_text(sexpr::Node message, std::size_t first, Hear& hear) {
  if (first >= message.size()) {
    return fail("hear without a message");
  }
  if (first + 1 == message.size() && message[first].is_list()) {
    hear.clang = message[first].to_value();
    hear.message = sexpr::write(message[first]);
    return {};
  }
  hear.message = join_from(message, first);
  return {};
}

// `(hear TIME DIR our UNUM "MSG")`, `(hear TIME DIR opp "MSG")`, or the old
// `(hear TIME DIR MSG)`.
Result read_directed(sexpr::Node message, double direction, Hear& hear) {
  hear.direction = direction;
  if (message.size() > 3 && message[3].is_symbol("our")) {
    hear.source = HearSource::Teammate;
    hear.unum = int_at(message, 4);
    if (!hear.unum || message.size() != 6) {
      return fail("malformed teammate hear");
    }
    return read_text(message, 5, hear);
  }
  if (message.size() > 3 && message[3].is_symbol("opp")) {
    hear.source = HearSource::Opponent;
    if (message.size() != 5) {
      return fail("malformed opponent hear");
    }
    return read_text(message, 4, hear);
  }
  hear.source = HearSource::Player;
  return read_text(message, 3, hear);
}

}  // namespace

tl::expected<Hear, SensorError> parse_hear(sexpr::Node message) {
  if (message.head() != "hear" || message.size() < 3) {
    return fail("not a hear message");
  }
  Hear hear;
  // Coaches of old versions hear `(hear SENDER TIME MSG)`.
  if (!int_at(message, 1) && int_at(message, 2)) {
    hear.time = *int_at(message, 2);
    if (!read_sender(message[1], hear)) {
      return fail("unknown hear sender");
    }
    if (auto text = read_text(message, 3, hear); !text) {
      return tl::unexpected(std::move(text.error()));
    }
    return hear;
  }
  auto time = int_at(message, 1);
  if (!time) {
    return fail("hear without an integer time");
  }
  hear.time = *time;
  sexpr::Node second = message[2];
  Result result;
  if (second.is_symbol("our")) {
    hear.source = HearSource::Teammate;
    hear.partial = true;
    hear.unum = int_at(message, 3);
    if (!hear.unum || message.size() != 4) {
      return fail("malformed partial teammate hear");
    }
  } else if (second.is_symbol("opp")) {
    hear.source = HearSource::Opponent;
    hear.partial = true;
    if (message.size() != 3) {
      return fail("malformed partial opponent hear");
    }
  } else if (auto direction = second.as_double()) {
    result = read_directed(message, *direction, hear);
  } else if (read_sender(second, hear)) {
    result = read_text(message, 3, hear);
  } else {
    return fail("unknown hear sender");
  }
  if (!result) {
    return tl::unexpected(std::move(result.error()));
  }
  return hear;
}

}  // namespace hamr::rcss::sensors
