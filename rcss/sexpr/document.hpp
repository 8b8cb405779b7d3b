#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tl/expected.hpp>

#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::sexpr {

// Bounds that keep a hostile datagram from costing more than a normal one.
// The defaults fit every message rcssserver sends or accepts: its receive
// buffer is 8192 bytes, a `see` nests four deep, server_param is ~4 KB.
struct ReadLimits {
  std::size_t max_bytes = 8192;
  std::size_t max_depth = 32;
  std::size_t max_nodes = 8192;
};

// Why a text is not a well-formed S-expression, and where (byte offset).
struct ReadError {
  std::size_t offset = 0;
  std::string message;
};

class Document;

// A read-only view of one node of a Document: the questions a Value answers
// (kind, text, children, numbers) without owning anything. Valid while its
// Document holds the read it came from and the text read stays alive. Cheap
// to copy (a pointer and an index).
class Node {
 public:
  using Kind = Value::Kind;

  // The accessors up to head() are defined inline below the Document: the
  // sensor decoders call them for every atom.
  Kind kind() const;
  bool is_list() const { return kind() == Kind::List; }
  bool is_atom() const { return kind() != Kind::List; }
  bool is_symbol() const { return kind() == Kind::Symbol; }
  bool is_string() const { return kind() == Kind::String; }
  // True when this is the symbol `name`.
  bool is_symbol(std::string_view name) const;

  // Text of an atom (a string without its quotes), a view into the text
  // read; empty for a list.
  std::string_view text() const;

  // Number of children of a list; 0 for an atom.
  std::size_t size() const;
  // Child `index` of a list; `index` < size().
  Node operator[](std::size_t index) const;

  // The first child's text when this is a list that starts with a symbol,
  // e.g. "dash" for `(dash 100)`; empty otherwise.
  std::string_view head() const;

  // The atom read as a number (see Value::as_double, Value::as_int).
  std::optional<double> as_double() const;
  std::optional<long> as_int() const;

  // An owning copy of this node and everything under it.
  Value to_value() const;

 private:
  friend class Document;
  Node(const Document* document, std::uint32_t index) : document_(document), index_(index) {}

  const Document* document_;
  std::uint32_t index_;
};

// Reads datagrams into Nodes that view the text, reusing its buffers: once
// they have grown to the largest message, a read allocates nothing. Same
// grammar, limits and errors as read_all() (which is built on it).
//
// One read at a time: a new read invalidates the Nodes of the previous one.
// Not synchronized; one Document per thread.
class Document {
 public:
  // Reads every top-level expression of a datagram (see read_all() in
  // reader.hpp for the grammar); on success roots() lists them. On failure
  // the document holds nothing. `text` must outlive the Nodes.
  [[nodiscard]] tl::expected<void, ReadError> read_all(std::string_view text,
                                                       const ReadLimits& limits = {});

  // Reads a text that must hold exactly one expression and returns it.
  [[nodiscard]] tl::expected<Node, ReadError> read_one(std::string_view text,
                                                       const ReadLimits& limits = {});

  // The top-level expressions of the last successful read.
  std::size_t root_count() const { return roots_.size(); }
  Node root(std::size_t index) const { return Node(this, roots_[index]); }

 private:
  friend class Node;

  // An atom's text is text_.substr(begin, length); a list's children are
  // children_[begin, begin + length).
  struct Entry {
    Value::Kind kind;
    std::uint32_t begin;
    std::uint32_t length;
  };

  tl::expected<std::uint32_t, ReadError> read_value(std::size_t depth);
  tl::expected<std::uint32_t, ReadError> read_list(std::size_t depth);
  tl::expected<std::uint32_t, ReadError> read_string();
  std::uint32_t add_atom(Value::Kind kind, std::size_t begin, std::size_t length);
  void skip_space();
  tl::unexpected<ReadError> fail(std::string message) const;
  void clear();

  std::string_view text_;
  ReadLimits limits_;
  std::size_t pos_ = 0;
  std::size_t nodes_ = 0;
  std::vector<Entry> entries_;
  std::vector<std::uint32_t> children_;
  // Children of the lists still open, innermost last; moved to children_
  // when a list closes, so each list's children end up side by side.
  std::vector<std::uint32_t> open_;
  std::vector<std::uint32_t> roots_;
};

inline Node::Kind Node::kind() const { return document_->entries_[index_].kind; }

inline std::string_view Node::text() const {
  const Document::Entry& entry = document_->entries_[index_];
  if (entry.kind == Kind::List) {
    return {};
  }
  return document_->text_.substr(entry.begin, entry.length);
}

inline std::size_t Node::size() const {
  const Document::Entry& entry = document_->entries_[index_];
  return entry.kind == Kind::List ? entry.length : 0;
}

inline Node Node::operator[](std::size_t index) const {
  return Node(document_, document_->children_[document_->entries_[index_].begin + index]);
}

inline bool Node::is_symbol(std::string_view name) const {
  return is_symbol() && text() == name;
}

inline std::string_view Node::head() const {
  if (!is_list() || size() == 0) {
    return {};
  }
  const Node first = (*this)[0];
  return first.is_symbol() ? first.text() : std::string_view{};
}

}  // namespace hamr::rcss::sexpr
