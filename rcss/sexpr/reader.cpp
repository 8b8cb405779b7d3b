#include "rcss/sexpr/reader.hpp"

#include <fmt/format.h>

namespace hamr::rcss::sexpr {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool ends_atom(char c) { return is_space(c) || c == '(' || c == ')' || c == '"' || c == '\0'; }

// A recursive-descent reader over one datagram. Depth is bounded by
// ReadLimits::max_depth, so the recursion is too.
class Reader {
 public:
  Reader(std::string_view text, const ReadLimits& limits) : text_(text), limits_(limits) {}

  tl::expected<std::vector<Value>, ReadError> read_all() {
    std::vector<Value> result;
    skip_space();
    while (pos_ < text_.size()) {
      auto value = read_value(0);
      if (!value) {
        return tl::unexpected(std::move(value.error()));
      }
      result.push_back(std::move(*value));
      skip_space();
    }
    return result;
  }

 private:
  tl::expected<Value, ReadError> read_value(std::size_t depth) {
    if (++nodes_ > limits_.max_nodes) {
      return fail(fmt::format("more than {} nodes", limits_.max_nodes));
    }
    const char c = text_[pos_];
    if (c == '(') {
      return read_list(depth + 1);
    }
    if (c == ')') {
      return fail("unexpected ')'");
    }
    if (c == '"') {
      return read_string();
    }
    if (c == '\0') {
      return fail("NUL byte inside the message");
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !ends_atom(text_[pos_])) {
      ++pos_;
    }
    return Value::symbol(std::string(text_.substr(start, pos_ - start)));
  }

  tl::expected<Value, ReadError> read_list(std::size_t depth) {
    if (depth > limits_.max_depth) {
      return fail(fmt::format("nested deeper than {}", limits_.max_depth));
    }
    const std::size_t open = pos_;
    ++pos_;
    std::vector<Value> items;
    for (;;) {
      skip_space();
      if (pos_ >= text_.size()) {
        return tl::unexpected(ReadError{open, "unbalanced '(': no matching ')'"});
      }
      if (text_[pos_] == ')') {
        ++pos_;
        return Value::list(std::move(items));
      }
      auto item = read_value(depth);
      if (!item) {
        return item;
      }
      items.push_back(std::move(*item));
    }
  }

  tl::expected<Value, ReadError> read_string() {
    const std::size_t open = pos_;
    const std::size_t close = text_.find('"', open + 1);
    if (close == std::string_view::npos) {
      return tl::unexpected(ReadError{open, "unterminated string"});
    }
    const std::string_view body = text_.substr(open + 1, close - open - 1);
    if (body.find('\0') != std::string_view::npos) {
      return fail("NUL byte inside a string");
    }
    pos_ = close + 1;
    return Value::string(std::string(body));
  }

  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      ++pos_;
    }
  }

  tl::unexpected<ReadError> fail(std::string message) const {
    return tl::unexpected(ReadError{pos_, std::move(message)});
  }

  std::string_view text_;
  const ReadLimits& limits_;
  std::size_t pos_ = 0;
  std::size_t nodes_ = 0;
};

// Drops the NUL terminators rcssserver and well-behaved clients append.
std::string_view without_trailing_nuls(std::string_view text) {
  while (!text.empty() && text.back() == '\0') {
    text.remove_suffix(1);
  }
  return text;
}

}  // namespace

tl::expected<std::vector<Value>, ReadError> read_all(std::string_view text,
                                                     const ReadLimits& limits) {
  if (text.size() > limits.max_bytes) {
    return tl::unexpected(
        ReadError{limits.max_bytes, fmt::format("message longer than {} bytes", limits.max_bytes)});
  }
  return Reader(without_trailing_nuls(text), limits).read_all();
}

tl::expected<Value, ReadError> read_one(std::string_view text, const ReadLimits& limits) {
  auto values = read_all(text, limits);
  if (!values) {
    return tl::unexpected(std::move(values.error()));
  }
  if (values->size() != 1) {
    return tl::unexpected(
        ReadError{0, fmt::format("expected one expression, found {}", values->size())});
  }
  return std::move(values->front());
}

}  // namespace hamr::rcss::sexpr
