#pragma once

#include <cstddef>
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

// Reads every top-level expression of a datagram, e.g. the three commands of
// `(turn_neck 30)(kick 50 0)(say "hi")`. Whitespace between and around
// expressions and trailing NUL bytes are ignored; top-level atoms are kept.
// Fails, without partial output, on unbalanced parentheses, an unterminated
// string, a text or nesting beyond `limits`, or a NUL inside the text.
[[nodiscard]] tl::expected<std::vector<Value>, ReadError> read_all(std::string_view text,
                                                                   const ReadLimits& limits = {});

// Reads a text that must hold exactly one expression.
[[nodiscard]] tl::expected<Value, ReadError> read_one(std::string_view text,
                                                      const ReadLimits& limits = {});

}  // namespace hamr::rcss::sexpr
