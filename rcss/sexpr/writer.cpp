#include "rcss/sexpr/writer.hpp"

namespace hamr::rcss::sexpr {
namespace {

// The one rendering for Values and Nodes (both answer kind, text, size, []).
template <typename Expression>
void render(std::string& out, const Expression& expression) {
  switch (expression.kind()) {
    case Value::Kind::Symbol:
      out += expression.text();
      return;
    case Value::Kind::String:
      out += '"';
      out += expression.text();
      out += '"';
      return;
    case Value::Kind::List:
      out += '(';
      for (std::size_t i = 0; i < expression.size(); ++i) {
        if (i != 0) {
          out += ' ';
        }
        render(out, expression[i]);
      }
      out += ')';
      return;
  }
}

}  // namespace

void write_to(std::string& out, const Value& value) { render(out, value); }

void write_to(std::string& out, Node node) { render(out, node); }

std::string write(const Value& value) {
  std::string out;
  write_to(out, value);
  return out;
}

std::string write(Node node) {
  std::string out;
  write_to(out, node);
  return out;
}

}  // namespace hamr::rcss::sexpr
