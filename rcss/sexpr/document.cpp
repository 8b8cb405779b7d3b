#include "rcss/sexpr/document.hpp"

#include <array>
#include <utility>

#include <fmt/format.h>

namespace hamr::rcss::sexpr {
namespace {

// What each byte is to the grammar, looked up once per byte (the reader
// spends most of its time classifying bytes): part of an atom, white space,
// or another byte that ends an atom.
enum class ByteClass : unsigned char { Atom, Space, Delimiter };

constexpr std::array<ByteClass, 256> kByteClasses = [] {
  std::array<ByteClass, 256> classes{};
  for (const unsigned char space : {' ', '\t', '\n', '\r'}) {
    classes[space] = ByteClass::Space;
  }
  for (const unsigned char delimiter : {'(', ')', '"', '\0'}) {
    classes[delimiter] = ByteClass::Delimiter;
  }
  return classes;
}();

ByteClass byte_class(char c) { return kByteClasses[static_cast<unsigned char>(c)]; }

bool is_space(char c) { return byte_class(c) == ByteClass::Space; }

bool ends_atom(char c) { return byte_class(c) != ByteClass::Atom; }

// Drops the NUL terminators rcssserver and well-behaved clients append.
std::string_view without_trailing_nuls(std::string_view text) {
  while (!text.empty() && text.back() == '\0') {
    text.remove_suffix(1);
  }
  return text;
}

}  // namespace

std::optional<double> Node::as_double() const {
  return is_symbol() ? parse_real(text()) : std::nullopt;
}

std::optional<long> Node::as_int() const {
  return is_symbol() ? parse_integer(text()) : std::nullopt;
}

Value Node::to_value() const {
  switch (kind()) {
    case Kind::Symbol:
      return Value::symbol(std::string(text()));
    case Kind::String:
      return Value::string(std::string(text()));
    case Kind::List:
      break;
  }
  std::vector<Value> items;
  items.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) {
    items.push_back((*this)[i].to_value());
  }
  return Value::list(std::move(items));
}

void Document::clear() {
  entries_.clear();
  children_.clear();
  open_.clear();
  roots_.clear();
  pos_ = 0;
  nodes_ = 0;
}

tl::expected<void, ReadError> Document::read_all(std::string_view text,
                                                 const ReadLimits& limits) {
  clear();
  if (text.size() > limits.max_bytes) {
    return tl::unexpected(
        ReadError{limits.max_bytes, fmt::format("message longer than {} bytes", limits.max_bytes)});
  }
  text_ = without_trailing_nuls(text);
  limits_ = limits;
  skip_space();
  while (pos_ < text_.size()) {
    auto value = read_value(0);
    if (!value) {
      clear();
      return tl::unexpected(std::move(value.error()));
    }
    roots_.push_back(*value);
    skip_space();
  }
  return {};
}

tl::expected<Node, ReadError> Document::read_one(std::string_view text,
                                                 const ReadLimits& limits) {
  if (auto read = read_all(text, limits); !read) {
    return tl::unexpected(std::move(read.error()));
  }
  if (roots_.size() != 1) {
    const std::size_t found = roots_.size();
    clear();
    return tl::unexpected(ReadError{0, fmt::format("expected one expression, found {}", found)});
  }
  return root(0);
}

// Recursive descent; depth is bounded by ReadLimits::max_depth, so the
// recursion is too.
tl::expected<std::uint32_t, ReadError> Document::read_value(std::size_t depth) {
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
  return add_atom(Value::Kind::Symbol, start, pos_ - start);
}

tl::expected<std::uint32_t, ReadError> Document::read_list(std::size_t depth) {
  if (depth > limits_.max_depth) {
    return fail(fmt::format("nested deeper than {}", limits_.max_depth));
  }
  const std::size_t open = pos_;
  const std::size_t first_child = open_.size();
  ++pos_;
  for (;;) {
    skip_space();
    if (pos_ >= text_.size()) {
      return tl::unexpected(ReadError{open, "unbalanced '(': no matching ')'"});
    }
    if (text_[pos_] == ')') {
      ++pos_;
      break;
    }
    auto item = read_value(depth);
    if (!item) {
      return item;
    }
    open_.push_back(*item);
  }
  const auto begin = static_cast<std::uint32_t>(children_.size());
  const auto count = static_cast<std::uint32_t>(open_.size() - first_child);
  children_.insert(children_.end(), open_.begin() + static_cast<std::ptrdiff_t>(first_child),
                   open_.end());
  open_.resize(first_child);
  entries_.push_back(Entry{Value::Kind::List, begin, count});
  return static_cast<std::uint32_t>(entries_.size() - 1);
}

tl::expected<std::uint32_t, ReadError> Document::read_string() {
  const std::size_t open = pos_;
  const std::size_t close = text_.find('"', open + 1);
  if (close == std::string_view::npos) {
    return tl::unexpected(ReadError{open, "unterminated string"});
  }
  if (text_.substr(open + 1, close - open - 1).find('\0') != std::string_view::npos) {
    return fail("NUL byte inside a string");
  }
  pos_ = close + 1;
  return add_atom(Value::Kind::String, open + 1, close - open - 1);
}

std::uint32_t Document::add_atom(Value::Kind kind, std::size_t begin, std::size_t length) {
  entries_.push_back(
      Entry{kind, static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(length)});
  return static_cast<std::uint32_t>(entries_.size() - 1);
}

void Document::skip_space() {
  while (pos_ < text_.size() && is_space(text_[pos_])) {
    ++pos_;
  }
}

tl::unexpected<ReadError> Document::fail(std::string message) const {
  return tl::unexpected(ReadError{pos_, std::move(message)});
}

}  // namespace hamr::rcss::sexpr
