#include "server/match/monitor_client.hpp"

#include <string>
#include <utility>

#include <boost/asio/post.hpp>

#include "rcss/sexpr/document.hpp"

namespace hamr::server::match {

namespace asio = boost::asio;
using rcss::sexpr::Node;

namespace {

tl::unexpected<MonitorParseError> bad(std::string message) {
  return tl::unexpected(MonitorParseError{std::move(message)});
}

std::optional<double> number(const Node& value) { return value.as_double(); }

// Bytes of monitor datagrams the kernel may queue (capped by rmem_max).
constexpr int kReceiveBuffer = 4 * 1024 * 1024;
// close() delivers at most this many queued datagrams: the receive buffer
// holds fewer (a show message is well over 1 KiB), and a server that is
// still running keeps sending, so draining "while available" may not end.
constexpr std::size_t kMaxDrainedOnClose = kReceiveBuffer / 1024;

// A show player's state word: "0", or hexadecimal "0x9" as hamr-sim and
// rcssserver write it.
std::optional<unsigned long> state_word(const Node& value) {
  if (!value.is_symbol() || value.text().empty()) {
    return std::nullopt;
  }
  try {
    const std::string text(value.text());
    std::size_t used = 0;
    const unsigned long word = std::stoul(text, &used, 0);
    if (used != text.size()) {
      return std::nullopt;
    }
    return word;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string team_name(const Node& value) {
  return value.text() == "null" ? std::string() : std::string(value.text());
}

// Monitor state bits (rcssserver's PlayerState): enabled, goalie.
constexpr unsigned long kStateEnabled = 0x1;
constexpr unsigned long kStateGoalie = 0x8;

// `((l 7) TYPE STATE X Y VX VY BODY NECK [AX AY] (v ..) (s STAMINA ..) ...)`.
tl::expected<std::optional<FramePlayer>, MonitorParseError> parse_player(const Node& item) {
  const Node id = item[0];
  if (id.size() != 2 || !id[0].is_symbol() || (id[0].text() != "l" && id[0].text() != "r")) {
    return bad("bad player id");
  }
  const auto unum = id[1].as_int();
  if (!unum || *unum < 1 || *unum > 11 || item.size() < 9) {
    return bad("bad player");
  }
  const auto state = state_word(item[2]);
  const auto x = number(item[3]);
  const auto y = number(item[4]);
  const auto body = number(item[7]);
  const auto neck = number(item[8]);
  if (!state || !x || !y || !body || !neck) {
    return bad("bad player numbers");
  }
  if ((*state & kStateEnabled) == 0) {
    return std::optional<FramePlayer>();
  }
  FramePlayer player;
  player.side = id[0].text() == "l" ? rcss::Side::Left : rcss::Side::Right;
  player.unum = static_cast<int>(*unum);
  player.x = *x;
  player.y = *y;
  player.body = *body;
  player.neck = *neck;
  player.goalie = (*state & kStateGoalie) != 0;
  for (std::size_t i = 9; i < item.size(); ++i) {
    if (item[i].head() == "s" && item[i].size() >= 2) {
      player.stamina = number(item[i][1]);
    }
  }
  return std::optional<FramePlayer>(player);
}

}  // namespace

tl::expected<std::optional<Frame>, MonitorParseError> MonitorParser::parse(
    std::string_view datagram) {
  while (!datagram.empty() && datagram.back() == '\0') {
    datagram.remove_suffix(1);
  }
  // Read in place (no owning copy of the message's ~1000 atoms): a frame
  // comes every cycle, and owning Values were most of a game's parse cost.
  auto read = document_.read_one(datagram);
  if (!read) {
    return bad("not an S-expression: " + read.error().message);
  }
  const Node message = *read;
  const std::string_view head = message.head();
  if (head == "server_param" || head == "player_param" || head == "player_type" ||
      head == "msg" || head == "change_player_type" || head == "ok") {
    return std::optional<Frame>();
  }
  if (head == "playmode") {
    if (message.size() != 3) {
      return bad("bad playmode");
    }
    const auto mode = rcss::play_mode_from_string(message[2].text());
    if (!mode) {
      return bad("unknown play mode " + std::string(message[2].text()));
    }
    play_mode_ = *mode;
    return std::optional<Frame>();
  }
  if (head == "team") {
    if (message.size() < 6 || !message[4].as_int() || !message[5].as_int()) {
      return bad("bad team");
    }
    left_team_ = team_name(message[2]);
    right_team_ = team_name(message[3]);
    left_score_ = static_cast<int>(*message[4].as_int());
    right_score_ = static_cast<int>(*message[5].as_int());
    return std::optional<Frame>();
  }
  if (head != "show") {
    return bad("unexpected message " + std::string(head.empty() ? "?" : head));
  }
  if (message.size() < 2 || !message[1].as_int()) {
    return bad("show without a time");
  }
  Frame frame;
  frame.cycle = static_cast<int>(*message[1].as_int());
  bool ball = false;
  for (std::size_t i = 2; i < message.size(); ++i) {
    const Node item = message[i];
    if (!item.is_list() || item.size() == 0) {
      return bad("bad show item");
    }
    if (item.head() == "pm") {
      const auto id = item.size() == 2 ? item[1].as_int() : std::nullopt;
      if (!id || *id < 0 || *id >= rcss::kPlayModeCount) {
        return bad("bad pm");
      }
      play_mode_ = static_cast<rcss::PlayMode>(*id);
    } else if (item.head() == "tm") {
      if (item.size() < 5 || !item[3].as_int() || !item[4].as_int()) {
        return bad("bad tm");
      }
      left_team_ = team_name(item[1]);
      right_team_ = team_name(item[2]);
      left_score_ = static_cast<int>(*item[3].as_int());
      right_score_ = static_cast<int>(*item[4].as_int());
    } else if (item[0].is_list() && item[0].head() == "b") {
      if (item.size() < 5) {
        return bad("bad ball");
      }
      const auto x = number(item[1]);
      const auto y = number(item[2]);
      const auto vx = number(item[3]);
      const auto vy = number(item[4]);
      if (!x || !y || !vx || !vy) {
        return bad("bad ball numbers");
      }
      frame.ball_x = *x;
      frame.ball_y = *y;
      frame.ball_vx = *vx;
      frame.ball_vy = *vy;
      ball = true;
    } else if (item[0].is_list()) {
      auto player = parse_player(item);
      if (!player) {
        return tl::unexpected(player.error());
      }
      if (*player) {
        frame.players.push_back(**player);
      }
    } else {
      return bad("unexpected show item");
    }
  }
  if (!ball) {
    return bad("show without a ball");
  }
  frame.play_mode = play_mode_;
  frame.left_team = left_team_;
  frame.right_team = right_team_;
  frame.left_score = left_score_;
  frame.right_score = right_score_;
  return std::optional<Frame>(std::move(frame));
}

std::shared_ptr<MonitorClient> MonitorClient::create(Executor executor, Options options,
                                                     FrameHandler on_frame,
                                                     ConnectHandler on_connect) {
  return std::make_shared<MonitorClient>(Token{}, executor, std::move(options),
                                         std::move(on_frame), std::move(on_connect));
}

MonitorClient::MonitorClient(Token, Executor executor, Options options, FrameHandler on_frame,
                             ConnectHandler on_connect)
    : executor_(executor),
      host_(options.host),
      // Any datagram answers a dispinit: the server starts with its
      // parameters. A synchronous match shows frames as fast as the robots
      // think; a deep receive queue rides out moments when the strand is busy.
      link_(executor, std::move(options),
            DatagramHandshakeClient::Protocol{"(dispinit version 4)", "", kReceiveBuffer}),
      on_frame_(std::move(on_frame)),
      on_connect_(std::move(on_connect)) {}

void MonitorClient::start() {
  asio::post(executor_, [self = shared_from_this()] { self->link_.start(self); });
}

void MonitorClient::on_answer(const tl::expected<void, DatagramHandshakeError>& answer) {
  if (!on_connect_) {
    return;
  }
  if (answer) {
    std::exchange(on_connect_, nullptr)(std::string());
  } else if (answer.error().kind == DatagramHandshakeError::Kind::CannotOpen) {
    std::exchange(on_connect_, nullptr)("cannot open a monitor socket to " + host_ + ": " +
                                        answer.error().cause.message());
  } else {
    std::exchange(on_connect_, nullptr)("the server did not answer the monitor");
  }
}

void MonitorClient::on_datagram(std::string_view datagram) {
  auto frame = parser_.parse(datagram);
  if (!frame) {
    ++bad_datagrams_;
  } else if (*frame) {
    ++frames_;
    if (on_frame_) {
      on_frame_(**frame);
    }
  }
}

void MonitorClient::close() {
  asio::post(executor_, [self = shared_from_this()] {
    // Frames the server sent before it went away are already queued; they
    // are the end of the match, so they are delivered before closing.
    self->link_.drain(kMaxDrainedOnClose);
    self->link_.close("(dispbye)");
    self->on_frame_ = nullptr;
    self->on_connect_ = nullptr;
  });
}

}  // namespace hamr::server::match
