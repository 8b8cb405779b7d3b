#include "rcss/commands/scanner.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace hamr::rcss::commands {

bool is_c_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

bool is_team_char(char c) { return is_alnum(c) || c == '+' || c == '-' || c == '_'; }

bool is_command_char(char c) {
  switch (c) {
    case '-':
    case '.':
    case '+':
    case '*':
    case '/':
    case '?':
    case '<':
    case '>':
    case '_':
      return true;
    default:
      return is_alnum(c);
  }
}

bool is_say_char(char c) { return c == ' ' || c == '(' || c == ')' || is_command_char(c); }

std::string_view trim_datagram(std::string_view text, bool chop_newline) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string_view::npos) {
    text = text.substr(0, nul);
  }
  if (chop_newline && !text.empty() && text.back() == '\n') {
    text.remove_suffix(1);
  }
  return text;
}

void Scanner::skip_space() {
  while (pos_ < text_.size() && is_c_space(text_[pos_])) {
    ++pos_;
  }
}

void Scanner::skip_to(char c) {
  while (pos_ < text_.size() && text_[pos_] != c) {
    ++pos_;
  }
}

bool Scanner::consume(std::string_view prefix) {
  if (text_.substr(pos_).starts_with(prefix)) {
    pos_ += prefix.size();
    return true;
  }
  return false;
}

bool Scanner::expect(char c) {
  skip_space();
  if (peek() == c) {
    ++pos_;
    return true;
  }
  return false;
}

bool Scanner::expect_word(std::string_view word) {
  skip_space();
  return consume(word);
}

std::optional<std::string_view> Scanner::word(std::size_t max) {
  skip_space();
  return scan_set([](char c) { return !is_c_space(c); }, max);
}

std::optional<double> Scanner::real() {
  skip_space();
  const std::size_t start = pos_;
  std::size_t p = pos_;
  if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) {
    ++p;
  }
  std::size_t digits = 0;
  while (p < text_.size() && is_digit(text_[p])) {
    ++p;
    ++digits;
  }
  if (p < text_.size() && text_[p] == '.') {
    ++p;
    while (p < text_.size() && is_digit(text_[p])) {
      ++p;
      ++digits;
    }
  }
  if (digits == 0) {
    return std::nullopt;
  }
  // An exponent counts only when digits follow it, as with strtod.
  if (p < text_.size() && (text_[p] == 'e' || text_[p] == 'E')) {
    std::size_t e = p + 1;
    if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) {
      ++e;
    }
    if (e < text_.size() && is_digit(text_[e])) {
      while (e < text_.size() && is_digit(text_[e])) {
        ++e;
      }
      p = e;
    }
  }
  const char* first = text_.data() + start;
  if (*first == '+') {
    ++first;
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(first, text_.data() + p, value);
  if (error != std::errc{} || end != text_.data() + p || !std::isfinite(value)) {
    return std::nullopt;
  }
  pos_ = p;
  return value;
}

std::optional<int> Scanner::integer() {
  skip_space();
  std::size_t p = pos_;
  if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) {
    ++p;
  }
  const std::size_t digits_start = p;
  while (p < text_.size() && is_digit(text_[p])) {
    ++p;
  }
  if (p == digits_start) {
    return std::nullopt;
  }
  const char* first = text_.data() + pos_;
  if (*first == '+') {
    ++first;
  }
  int value = 0;
  const auto [end, error] = std::from_chars(first, text_.data() + p, value);
  if (error != std::errc{} || end != text_.data() + p) {
    return std::nullopt;
  }
  pos_ = p;
  return value;
}

}  // namespace hamr::rcss::commands
