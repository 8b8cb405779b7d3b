#include "rcss/commands/player_command.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

#include <fmt/format.h>
#include <tl/expected.hpp>

#include "rcss/commands/scanner.hpp"

namespace hamr::rcss::commands {
namespace {

// The token kinds of rcssserver's player_command_tok.lpp. Keywords map to
// the token the flex rule returns, so `l` and `left` are both Left.
enum class Tok {
  End,
  Error,
  LParen,
  RParen,
  Dash,
  Turn,
  TurnNeck,
  ChangeFocus,
  Kick,
  LongKick,
  Catch,
  Say,
  SenseBody,
  Score,
  Move,
  ChangeView,
  Compression,
  Bye,
  Done,
  PointTo,
  AttentionTo,
  Tackle,
  Clang,
  Ear,
  SynchSee,
  GaussianSee,
  Narrow,
  Normal,
  Wide,
  Low,
  High,
  On,
  Off,
  Our,
  Opp,
  Left,
  Right,
  Partial,
  Complete,
  Ver,
  True,
  False,
  Int,
  Real,
  Str,
  UnquotedSay,
};

struct Keyword {
  std::string_view text;
  Tok tok;
};

// In the order of the flex rules: on a tie in length the earlier rule wins.
constexpr std::array kKeywords = {
    Keyword{"dash", Tok::Dash},
    Keyword{"turn", Tok::Turn},
    Keyword{"turn_neck", Tok::TurnNeck},
    Keyword{"change_focus", Tok::ChangeFocus},
    Keyword{"kick", Tok::Kick},
    Keyword{"long_kick", Tok::LongKick},
    Keyword{"catch", Tok::Catch},
    Keyword{"say", Tok::Say},
    Keyword{"sense_body", Tok::SenseBody},
    Keyword{"score", Tok::Score},
    Keyword{"move", Tok::Move},
    Keyword{"change_view", Tok::ChangeView},
    Keyword{"compression", Tok::Compression},
    Keyword{"bye", Tok::Bye},
    Keyword{"done", Tok::Done},
    Keyword{"pointto", Tok::PointTo},
    Keyword{"attentionto", Tok::AttentionTo},
    Keyword{"tackle", Tok::Tackle},
    Keyword{"clang", Tok::Clang},
    Keyword{"ear", Tok::Ear},
    Keyword{"synch_see", Tok::SynchSee},
    Keyword{"gaussian_see", Tok::GaussianSee},
    Keyword{"narrow", Tok::Narrow},
    Keyword{"normal", Tok::Normal},
    Keyword{"wide", Tok::Wide},
    Keyword{"low", Tok::Low},
    Keyword{"high", Tok::High},
    Keyword{"on", Tok::On},
    Keyword{"off", Tok::Off},
    Keyword{"our", Tok::Our},
    Keyword{"opp", Tok::Opp},
    Keyword{"left", Tok::Left},
    Keyword{"right", Tok::Right},
    Keyword{"l", Tok::Left},
    Keyword{"r", Tok::Right},
    Keyword{"partial", Tok::Partial},
    Keyword{"complete", Tok::Complete},
    Keyword{"p", Tok::Partial},
    Keyword{"c", Tok::Complete},
    Keyword{"ver", Tok::Ver},
    Keyword{"true", Tok::True},
    Keyword{"false", Tok::False},
};

// `[\-\_a-zA-Z0-9]`: a bare string character.
bool is_bare_char(char c) { return is_alnum(c) || c == '-' || c == '_'; }

struct Token {
  Tok tok = Tok::End;
  std::size_t offset = 0;
  std::string_view text;  // the matched text; the message for UnquotedSay
};

// rcssserver's flex scanner: longest match, earlier rule on a tie.
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  Token next() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n')) {
      ++pos_;
    }
    const std::size_t start = pos_;
    if (start >= text_.size()) {
      return Token{Tok::End, start, {}};
    }
    Token best{Tok::Error, start, text_.substr(start, 1)};
    std::size_t best_len = 1;
    // Offers a candidate rule match; only a strictly longer one replaces the
    // current best, so rules must be offered in flex order.
    auto offer = [&](Tok tok, std::size_t len, std::string_view value) {
      if (len > 0 && (len > best_len || best.tok == Tok::Error)) {
        best = Token{tok, start, value};
        best_len = len;
      }
    };
    const char c = text_[start];
    if (c == '(') {
      offer(Tok::LParen, 1, text_.substr(start, 1));
    } else if (c == ')') {
      offer(Tok::RParen, 1, text_.substr(start, 1));
    }
    const std::size_t bare_len = run(start, is_bare_char);
    for (const Keyword& keyword : kKeywords) {
      if (text_.substr(start).starts_with(keyword.text)) {
        offer(keyword.tok, keyword.text.size(), keyword.text);
      }
    }
    const std::size_t int_len = integer_length(start);
    offer(Tok::Int, int_len, text_.substr(start, int_len));
    const std::size_t real_len = real_length(start);
    offer(Tok::Real, real_len, text_.substr(start, real_len));
    const std::size_t exp_len = exponent_length(start, std::max(int_len, real_len));
    offer(Tok::Real, exp_len, text_.substr(start, exp_len));
    offer(Tok::Str, bare_len, text_.substr(start, bare_len));
    const std::size_t quoted_len = quoted_length(start);
    offer(Tok::Str, quoted_len, text_.substr(start, quoted_len));
    const std::size_t say_len = unquoted_say_length(start);
    if (say_len > 0) {
      offer(Tok::UnquotedSay, say_len, text_.substr(start + 5, say_len - 6));
    }
    pos_ = start + best_len;
    return best;
  }

 private:
  template <typename Pred>
  std::size_t run(std::size_t from, Pred pred) const {
    std::size_t end = from;
    while (end < text_.size() && pred(text_[end])) {
      ++end;
    }
    return end - from;
  }

  std::size_t sign_length(std::size_t from) const {
    return from < text_.size() && (text_[from] == '+' || text_[from] == '-') ? 1 : 0;
  }

  // `[\+\-]?[0-9]+`.
  std::size_t integer_length(std::size_t from) const {
    const std::size_t sign = sign_length(from);
    const std::size_t digits = run(from + sign, is_digit);
    return digits == 0 ? 0 : sign + digits;
  }

  // `[\+\-]?[0-9]*\.[0-9]+`.
  std::size_t real_length(std::size_t from) const {
    const std::size_t sign = sign_length(from);
    const std::size_t whole = run(from + sign, is_digit);
    const std::size_t dot = from + sign + whole;
    if (dot >= text_.size() || text_[dot] != '.') {
      return 0;
    }
    const std::size_t frac = run(dot + 1, is_digit);
    return frac == 0 ? 0 : sign + whole + 1 + frac;
  }

  // `({REAL}|{INT})[eE]{INT}`, given the longest mantissa match.
  std::size_t exponent_length(std::size_t from, std::size_t mantissa) const {
    if (mantissa == 0) {
      return 0;
    }
    const std::size_t e = from + mantissa;
    if (e >= text_.size() || (text_[e] != 'e' && text_[e] != 'E')) {
      return 0;
    }
    const std::size_t exponent = integer_length(e + 1);
    return exponent == 0 ? 0 : mantissa + 1 + exponent;
  }

  // `\"[say chars]+\"`.
  std::size_t quoted_length(std::size_t from) const {
    if (text_[from] != '"') {
      return 0;
    }
    const std::size_t body = run(from + 1, is_say_char);
    const std::size_t close = from + 1 + body;
    if (body == 0 || close >= text_.size() || text_[close] != '"') {
      return 0;
    }
    return body + 2;
  }

  // `"(say "[say chars]+")"`: up to the last `)` of the run of say
  // characters, so the unquoted form swallows the rest of the datagram. The
  // run and its last `)` are cached, so nested `(say (say …` stays linear.
  std::size_t unquoted_say_length(std::size_t from) {
    if (!text_.substr(from).starts_with("(say ")) {
      return 0;
    }
    const std::size_t body = from + 5;
    if (body < say_run_begin_ || body >= say_run_end_) {
      say_run_begin_ = body;
      say_run_end_ = body + run(body, is_say_char);
      say_run_last_close_ = std::string_view::npos;
      for (std::size_t i = say_run_end_; i > body; --i) {
        if (text_[i - 1] == ')') {
          say_run_last_close_ = i - 1;
          break;
        }
      }
    }
    if (say_run_last_close_ == std::string_view::npos || say_run_last_close_ <= body) {
      return 0;
    }
    return say_run_last_close_ + 1 - from;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t say_run_begin_ = 0;
  std::size_t say_run_end_ = 0;
  std::size_t say_run_last_close_ = std::string_view::npos;
};

// True when a real text that from_chars found out of range is too large
// (rather than too small): its first significant digit's decimal place plus
// the exponent is positive.
bool overflows(std::string_view text) {
  const std::size_t e = text.find_first_of("eE");
  const std::string_view mantissa = text.substr(0, e);
  long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view digits = text.substr(e + 1);
    if (!digits.empty() && digits.front() == '+') {
      digits.remove_prefix(1);
    }
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
    if (error == std::errc::result_out_of_range) {
      return digits.front() != '-';
    }
  }
  const std::size_t dot = std::min(mantissa.find('.'), mantissa.size());
  const std::size_t first = mantissa.find_first_of("123456789");
  const long place = first < dot ? static_cast<long>(dot - first) : -static_cast<long>(first - dot);
  return place + exponent > 0;
}

// atof() of an INT or REAL token: overflow gives ±infinity, underflow 0.
double token_real(const Token& token) {
  std::string_view text = token.text;
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  const bool negative = !text.empty() && text.front() == '-';
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) {
    const double magnitude =
        overflows(text.substr(negative ? 1 : 0)) ? std::numeric_limits<double>::infinity() : 0.0;
    return negative ? -magnitude : magnitude;
  }
  return value;
}

// atoi() of an INT token, saturated to the int range instead of undefined.
int token_int(const Token& token) {
  std::string_view text = token.text;
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) {
    return text.front() == '-' ? std::numeric_limits<int>::min() : std::numeric_limits<int>::max();
  }
  if (value > std::numeric_limits<int>::max()) {
    return std::numeric_limits<int>::max();
  }
  if (value < std::numeric_limits<int>::min()) {
    return std::numeric_limits<int>::min();
  }
  return static_cast<int>(value);
}

struct Failure {
  std::size_t offset = 0;
};

template <typename T>
using Step = tl::expected<T, Failure>;

// A recursive-descent reading of player_command_parser.ypp. Each command is
// returned as soon as its closing parenthesis is read, before the next token
// is scanned — the order in which bison runs the grammar's actions.
class Parser {
 public:
  explicit Parser(std::string_view text) : lexer_(text) { advance(); }

  PlayerCommandParse parse_all() {
    PlayerCommandParse result;
    do {
      auto command = parse_command();
      if (!command) {
        result.error = CommandError{kIllegalCommandForm, command.error().offset};
        return result;
      }
      result.commands.push_back(std::move(*command));
    } while (current_.tok != Tok::End);
    return result;
  }

 private:
  void advance() { current_ = lexer_.next(); }

  tl::unexpected<Failure> fail() const { return tl::unexpected(Failure{current_.offset}); }

  bool accept(Tok tok) {
    if (current_.tok != tok) {
      return false;
    }
    advance();
    return true;
  }

  // The `)` that closes a command.
  Step<bool> close() {
    if (!accept(Tok::RParen)) {
      return fail();
    }
    return true;
  }

  bool is_number() const { return current_.tok == Tok::Int || current_.tok == Tok::Real; }

  Step<double> number() {
    if (!is_number()) {
      return fail();
    }
    const double value = token_real(current_);
    advance();
    return value;
  }

  Step<int> integer() {
    if (current_.tok != Tok::Int) {
      return fail();
    }
    const int value = token_int(current_);
    advance();
    return value;
  }

  std::optional<TeamSelector> team_side() const {
    switch (current_.tok) {
      case Tok::Our:
        return TeamSelector::Our;
      case Tok::Opp:
        return TeamSelector::Opp;
      case Tok::Left:
        return TeamSelector::Left;
      case Tok::Right:
        return TeamSelector::Right;
      default:
        return std::nullopt;
    }
  }

  Step<PlayerCommand> parse_command() {
    if (current_.tok == Tok::UnquotedSay) {
      Say say{std::string(current_.text)};
      advance();
      return PlayerCommand{std::move(say)};
    }
    if (!accept(Tok::LParen)) {
      return fail();
    }
    const Token head = current_;
    advance();
    return parse_body(head);
  }

  Step<PlayerCommand> parse_body(const Token& head) {
    switch (head.tok) {
      case Tok::Dash:
        return parse_dash();
      case Tok::Turn:
        return one_number<Turn>();
      case Tok::TurnNeck:
        return one_number<TurnNeck>();
      case Tok::Catch:
        return one_number<Catch>();
      case Tok::Kick:
        return two_numbers<Kick>();
      case Tok::LongKick:
        return two_numbers<LongKick>();
      case Tok::Move:
        return two_numbers<Move>();
      case Tok::ChangeFocus:
        return two_numbers<ChangeFocus>();
      case Tok::Say:
        return parse_say();
      case Tok::SenseBody:
        return no_arguments<SenseBody>();
      case Tok::Score:
        return no_arguments<Score>();
      case Tok::Bye:
        return no_arguments<Bye>();
      case Tok::Done:
        return no_arguments<Done>();
      case Tok::SynchSee:
        return no_arguments<SynchSee>();
      case Tok::GaussianSee:
        return no_arguments<GaussianSee>();
      case Tok::ChangeView:
        return parse_change_view();
      case Tok::Compression:
        return parse_compression();
      case Tok::PointTo:
        return parse_pointto();
      case Tok::AttentionTo:
        return parse_attentionto();
      case Tok::Tackle:
        return parse_tackle();
      case Tok::Clang:
        return parse_clang();
      case Tok::Ear:
        return parse_ear();
      default:
        return tl::unexpected(Failure{head.offset});
    }
  }

  template <typename T>
  Step<PlayerCommand> no_arguments() {
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{T{}};
  }

  template <typename T>
  Step<PlayerCommand> one_number() {
    auto a = number();
    if (!a) {
      return tl::unexpected(a.error());
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{T{*a}};
  }

  template <typename T>
  Step<PlayerCommand> two_numbers() {
    auto a = number();
    if (!a) {
      return tl::unexpected(a.error());
    }
    auto b = number();
    if (!b) {
      return tl::unexpected(b.error());
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{T{*a, *b}};
  }

  Step<PlayerCommand> parse_dash() {
    if (current_.tok == Tok::LParen) {
      return parse_bipedal_dash();
    }
    auto power = number();
    if (!power) {
      return tl::unexpected(power.error());
    }
    Dash dash{*power, std::nullopt};
    if (is_number()) {
      dash.direction = *number();
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{dash};
  }

  Step<LegDash> leg() {
    auto power = number();
    if (!power) {
      return tl::unexpected(power.error());
    }
    auto direction = number();
    if (!direction) {
      return tl::unexpected(direction.error());
    }
    if (!accept(Tok::RParen)) {
      return fail();
    }
    return LegDash{*power, *direction};
  }

  Step<PlayerCommand> parse_bipedal_dash() {
    BipedalDash dash;
    for (int legs = 0; legs < 2 && accept(Tok::LParen); ++legs) {
      const Tok side = current_.tok;
      const bool left = side == Tok::Left;
      // The grammar allows each leg once: (l …)(r …) or (r …)(l …).
      if ((side != Tok::Left && side != Tok::Right) || (left && dash.left) ||
          (!left && dash.right)) {
        return fail();
      }
      advance();
      auto parsed = leg();
      if (!parsed) {
        return tl::unexpected(parsed.error());
      }
      (left ? dash.left : dash.right) = *parsed;
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{dash};
  }

  Step<PlayerCommand> parse_say() {
    if (current_.tok != Tok::Str) {
      return fail();
    }
    std::string_view text = current_.text;
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
      text = text.substr(1, text.size() - 2);
    }
    Say say{std::string(text)};
    advance();
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{std::move(say)};
  }

  Step<PlayerCommand> parse_change_view() {
    ChangeView view;
    switch (current_.tok) {
      case Tok::Narrow:
        view.width = ViewWidth::Narrow;
        break;
      case Tok::Normal:
        view.width = ViewWidth::Normal;
        break;
      case Tok::Wide:
        view.width = ViewWidth::Wide;
        break;
      default:
        return fail();
    }
    advance();
    if (accept(Tok::High)) {
      view.quality = ViewQuality::High;
    } else if (accept(Tok::Low)) {
      view.quality = ViewQuality::Low;
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{view};
  }

  Step<PlayerCommand> parse_compression() {
    auto level = integer();
    if (!level) {
      return tl::unexpected(level.error());
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{Compression{*level}};
  }

  Step<PlayerCommand> parse_pointto() {
    PointTo point;
    if (!accept(Tok::Off)) {
      auto distance = number();
      if (!distance) {
        return tl::unexpected(distance.error());
      }
      auto direction = number();
      if (!direction) {
        return tl::unexpected(direction.error());
      }
      point.target = PointTo::Target{*distance, *direction};
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{point};
  }

  Step<PlayerCommand> parse_attentionto() {
    AttentionTo attention;
    if (!accept(Tok::Off)) {
      TeamRef team;
      if (auto side = team_side()) {
        team.selector = *side;
      } else if (current_.tok == Tok::Str) {
        team = TeamRef{TeamSelector::Named, std::string(current_.text)};
      } else {
        return fail();
      }
      advance();
      auto unum = integer();
      if (!unum) {
        return tl::unexpected(unum.error());
      }
      attention.target = AttentionTo::Target{std::move(team), *unum};
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{std::move(attention)};
  }

  Step<PlayerCommand> parse_tackle() {
    auto direction = number();
    if (!direction) {
      return tl::unexpected(direction.error());
    }
    Tackle tackle{*direction, std::nullopt};
    if (accept(Tok::On) || accept(Tok::True)) {
      tackle.foul = true;
    } else if (accept(Tok::Off) || accept(Tok::False)) {
      tackle.foul = false;
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{tackle};
  }

  Step<PlayerCommand> parse_clang() {
    if (!accept(Tok::LParen) || !accept(Tok::Ver)) {
      return fail();
    }
    auto min = integer();
    if (!min) {
      return tl::unexpected(min.error());
    }
    auto max = integer();
    if (!max) {
      return tl::unexpected(max.error());
    }
    if (!accept(Tok::RParen)) {
      return fail();
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{Clang{*min, *max}};
  }

  Step<PlayerCommand> parse_ear() {
    if (!accept(Tok::LParen)) {
      return fail();
    }
    Ear ear;
    if (accept(Tok::On)) {
      ear.on = true;
    } else if (accept(Tok::Off)) {
      ear.on = false;
    } else {
      return fail();
    }
    if (auto side = team_side()) {
      ear.team = TeamRef{*side, {}};
      advance();
    } else if (current_.tok == Tok::Str) {
      ear.team = TeamRef{TeamSelector::Named, std::string(current_.text)};
      advance();
    }
    if (accept(Tok::Partial)) {
      ear.mode = EarMode::Partial;
    } else if (accept(Tok::Complete)) {
      ear.mode = EarMode::Complete;
    }
    if (!accept(Tok::RParen)) {
      return fail();
    }
    if (auto closed = close(); !closed) {
      return tl::unexpected(closed.error());
    }
    return PlayerCommand{std::move(ear)};
  }

  Lexer lexer_;
  Token current_;
};

// Shortest text that reads back to the same double.
void append_real(std::string& out, double value) {
  fmt::format_to(std::back_inserter(out), "{}", value);
}

void append_team(std::string& out, const TeamRef& team) {
  switch (team.selector) {
    case TeamSelector::Our:
      out += "our";
      return;
    case TeamSelector::Opp:
      out += "opp";
      return;
    case TeamSelector::Left:
      out += 'l';
      return;
    case TeamSelector::Right:
      out += 'r';
      return;
    case TeamSelector::Named:
      out += team.name;
      return;
  }
}

// Renders each command; one overload per alternative of PlayerCommand.
struct PlayerRenderer {
  std::string& out;

  void head(std::string_view name) {
    out += '(';
    out += name;
  }
  void arg(double value) {
    out += ' ';
    append_real(out, value);
  }
  void arg(int value) { fmt::format_to(std::back_inserter(out), " {}", value); }
  void arg(std::string_view word) {
    out += ' ';
    out += word;
  }

  void operator()(const Dash& c) {
    head("dash");
    arg(c.power);
    if (c.direction) {
      arg(*c.direction);
    }
    out += ')';
  }
  void operator()(const BipedalDash& c) {
    head("dash");
    if (c.left) {
      out += " (l";
      arg(c.left->power);
      arg(c.left->direction);
      out += ')';
    }
    if (c.right) {
      out += " (r";
      arg(c.right->power);
      arg(c.right->direction);
      out += ')';
    }
    out += ')';
  }
  void operator()(const Turn& c) { simple("turn", c.moment); }
  void operator()(const TurnNeck& c) { simple("turn_neck", c.moment); }
  void operator()(const Kick& c) { simple("kick", c.power, c.direction); }
  void operator()(const LongKick& c) { simple("long_kick", c.power, c.direction); }
  void operator()(const Tackle& c) {
    head("tackle");
    arg(c.direction);
    if (c.foul) {
      arg(std::string_view(*c.foul ? "on" : "off"));
    }
    out += ')';
  }
  void operator()(const Catch& c) { simple("catch", c.direction); }
  void operator()(const Move& c) { simple("move", c.x, c.y); }
  void operator()(const Say& c) {
    out += "(say \"";
    out += c.message;
    out += "\")";
  }
  void operator()(const AttentionTo& c) {
    head("attentionto");
    if (!c.target) {
      out += " off)";
      return;
    }
    out += ' ';
    append_team(out, c.target->team);
    arg(c.target->unum);
    out += ')';
  }
  void operator()(const ChangeView& c) {
    head("change_view");
    arg(to_string(c.width));
    if (c.quality) {
      arg(to_string(*c.quality));
    }
    out += ')';
  }
  void operator()(const PointTo& c) {
    head("pointto");
    if (!c.target) {
      out += " off)";
      return;
    }
    arg(c.target->distance);
    arg(c.target->direction);
    out += ')';
  }
  void operator()(const ChangeFocus& c) {
    simple("change_focus", c.distance_moment, c.direction_moment);
  }
  void operator()(const Ear& c) {
    out += "(ear (";
    out += c.on ? "on" : "off";
    if (c.team) {
      out += ' ';
      append_team(out, *c.team);
    }
    if (c.mode) {
      arg(std::string_view(*c.mode == EarMode::Partial ? "partial" : "complete"));
    }
    out += "))";
  }
  void operator()(const SynchSee&) { out += "(synch_see)"; }
  void operator()(const GaussianSee&) { out += "(gaussian_see)"; }
  void operator()(const SenseBody&) { out += "(sense_body)"; }
  void operator()(const Score&) { out += "(score)"; }
  void operator()(const Clang& c) {
    fmt::format_to(std::back_inserter(out), "(clang (ver {} {}))", c.min, c.max);
  }
  void operator()(const Compression& c) {
    fmt::format_to(std::back_inserter(out), "(compression {})", c.level);
  }
  void operator()(const Done&) { out += "(done)"; }
  void operator()(const Bye&) { out += "(bye)"; }

  template <typename... Args>
  void simple(std::string_view name, Args... args) {
    head(name);
    (arg(args), ...);
    out += ')';
  }
};

// rcssserver hands the parser a C string: it ends at the first NUL.
std::string_view until_nul(std::string_view text) {
  const std::size_t nul = text.find('\0');
  return nul == std::string_view::npos ? text : text.substr(0, nul);
}

}  // namespace

PlayerCommandParse parse_player_commands(std::string_view text) {
  return Parser(until_nul(text)).parse_all();
}

std::string to_string(const PlayerCommand& command) {
  std::string out;
  std::visit(PlayerRenderer{out}, command);
  return out;
}

}  // namespace hamr::rcss::commands
