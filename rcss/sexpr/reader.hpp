#pragma once

#include <string_view>
#include <vector>

#include <tl/expected.hpp>

#include "rcss/sexpr/document.hpp"
#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::sexpr {

// Reads every top-level expression of a datagram, e.g. the three commands of
// `(turn_neck 30)(kick 50 0)(say "hi")`. Whitespace between and around
// expressions and trailing NUL bytes are ignored; top-level atoms are kept.
// Fails, without partial output, on unbalanced parentheses, an unterminated
// string, a text or nesting beyond `limits`, or a NUL inside the text.
// Returns owning Values; a Document reads the same without copying.
[[nodiscard]] tl::expected<std::vector<Value>, ReadError> read_all(std::string_view text,
                                                                   const ReadLimits& limits = {});

// Reads a text that must hold exactly one expression.
[[nodiscard]] tl::expected<Value, ReadError> read_one(std::string_view text,
                                                      const ReadLimits& limits = {});

}  // namespace hamr::rcss::sexpr
