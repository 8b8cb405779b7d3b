#pragma once

#include <string>

#include "rcss/sexpr/document.hpp"
#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::sexpr {

// Renders a value the way rcssserver prints S-expressions: lists in
// parentheses with single spaces between items, strings in double quotes.
// write(read_one(s)) == s for every text in that canonical form.
[[nodiscard]] std::string write(const Value& value);
[[nodiscard]] std::string write(Node node);

// Appends the rendering of `value` to `out` (no allocation beyond growth).
void write_to(std::string& out, const Value& value);
void write_to(std::string& out, Node node);

}  // namespace hamr::rcss::sexpr
