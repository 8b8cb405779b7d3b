#pragma once

#include <string>

namespace hamr::rcss::format {

// Appends `value` the way rcssserver's ostreams print doubles (default
// precision 6, `%g`): 125.096, 0.00643533, 4.04541e-05, -0. Every number the
// simulator puts on the wire or in a log goes through here, so our output is
// byte-compatible with rcssserver's.
void append_number(std::string& out, double value);

// Appends an integer in decimal.
void append_integer(std::string& out, long value);

// `value` rounded to a multiple of `step` (e.g. 0.1 for see distances),
// halfway cases away from zero as C's round() does.
double round_to(double value, double step);

}  // namespace hamr::rcss::format
