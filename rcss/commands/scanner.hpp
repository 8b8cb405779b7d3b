#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace hamr::rcss::commands {

// A cursor over a datagram that reads it the way rcssserver's sscanf
// formats do (`" ( move %lf %lf ) "`), so the trainer, coach, monitor and
// init parsers accept exactly the texts rcssserver accepts. Non-owning: the
// text must outlive the scanner. Not synchronized.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::size_t offset() const { return pos_; }
  bool at_end() const { return pos_ >= text_.size(); }
  // The current character, '\0' at the end.
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  std::string_view rest() const { return text_.substr(pos_); }

  // Skips isspace() characters (a space in a scanf format).
  void skip_space();
  // Advances to the next `c`, or to the end if there is none.
  void skip_to(char c);
  // True, and consumes it, if the text continues with `prefix` (no skipping).
  bool consume(std::string_view prefix);
  // Skips space, then consumes `c` if it comes next (" (" in a format).
  bool expect(char c);
  // Skips space, then consumes the keyword `word` if it comes next.
  bool expect_word(std::string_view word);
  // `%N[set]`: the longest run (at most `max` characters, at least one) of
  // characters for which `in_set` holds, without skipping space first.
  template <typename Pred>
  std::optional<std::string_view> scan_set(Pred in_set, std::size_t max) {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && pos_ - start < max && in_set(text_[pos_])) {
      ++pos_;
    }
    if (pos_ == start) {
      return std::nullopt;
    }
    return text_.substr(start, pos_ - start);
  }
  // `%Ns`: skips space, then reads at most `max` non-space characters.
  std::optional<std::string_view> word(std::size_t max);
  // `%lf`: skips space, then reads a decimal real `[+-]?(d+[.d*]|.d+)` with
  // an optional exponent. Infinities, NaN and hex forms are refused.
  std::optional<double> real();
  // `%d`: skips space, then reads `[+-]?d+` that fits an int.
  std::optional<int> integer();

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

// isspace() in the C locale.
bool is_c_space(char c);

// ASCII digits and letters, as the command grammar reads them (no locale).
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_alnum(char c) {
  return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
// Team name characters: letters, digits, `+`, `-`, `_` (spec §0.3).
bool is_team_char(char c);
// rcssserver's command-name scan set `[-0-9a-zA-Z.+*/?<>_]`.
bool is_command_char(char c);
// rcssserver's say scan set `[-0-9a-zA-Z ().+*/?<>_]`.
bool is_say_char(char c);

// The datagram as rcssserver's C-string handling sees it: up to the first
// NUL and, if `chop_newline` (first datagrams on init ports), without one
// trailing newline.
std::string_view trim_datagram(std::string_view text, bool chop_newline = false);

}  // namespace hamr::rcss::commands
