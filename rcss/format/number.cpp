#include "rcss/format/number.hpp"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

namespace hamr::rcss::format {

void append_number(std::string& out, double value) {
  fmt::format_to(std::back_inserter(out), "{:g}", value);
}

void append_integer(std::string& out, long value) {
  fmt::format_to(std::back_inserter(out), "{}", value);
}

double round_to(double value, double step) { return std::round(value / step) * step; }

}  // namespace hamr::rcss::format
