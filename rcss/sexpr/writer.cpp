#include "rcss/sexpr/writer.hpp"

namespace hamr::rcss::sexpr {

void write_to(std::string& out, const Value& value) {
  switch (value.kind()) {
    case Value::Kind::Symbol:
      out += value.text();
      return;
    case Value::Kind::String:
      out += '"';
      out += value.text();
      out += '"';
      return;
    case Value::Kind::List:
      out += '(';
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (i != 0) {
          out += ' ';
        }
        write_to(out, value[i]);
      }
      out += ')';
      return;
  }
}

std::string write(const Value& value) {
  std::string out;
  write_to(out, value);
  return out;
}

}  // namespace hamr::rcss::sexpr
