#include "rcss/format/number.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

namespace hamr::rcss::format {
namespace {

constexpr std::array<double, 10> kPow10 = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

}  // namespace

void append_number(std::string& out, double value) {
  // Fast path: |value| is within 1e-6 units of its k-th decimal of a number
  // D with at most 6 significant digits and no exponent form (|D| ≥ 1e-4).
  // Then %g rounds value to D exactly: the tolerance is below half of %g's
  // rounding unit, which is at least 10^−(k+5) for such a D.
  const double magnitude = std::fabs(value);
  if (magnitude == 0.0) {
    out += std::signbit(value) ? "-0" : "0";
    return;
  }
  if (magnitude >= 1e-4 && magnitude < 1e6) {
    for (std::size_t k = 0; k < kPow10.size(); ++k) {
      const double scaled = magnitude * kPow10[k];
      const double rounded = std::nearbyint(scaled);
      if (rounded >= 1e6) {
        break;
      }
      if (std::fabs(scaled - rounded) < 1e-6) {
        std::array<char, 16> digits{};
        const auto end = std::to_chars(digits.data(), digits.data() + digits.size(),
                                       static_cast<long>(rounded));
        const auto count = static_cast<std::size_t>(end.ptr - digits.data());
        if (value < 0.0) {
          out.push_back('-');
        }
        if (k == 0) {
          out.append(digits.data(), count);
        } else if (count > k) {
          out.append(digits.data(), count - k);
          out.push_back('.');
          out.append(digits.data() + (count - k), k);
        } else {
          out += "0.";
          out.append(k - count, '0');
          out.append(digits.data(), count);
        }
        return;
      }
    }
  }
  fmt::format_to(std::back_inserter(out), "{:g}", value);
}


void append_integer(std::string& out, long value) {
  std::array<char, 24> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

double round_to(double value, double step) { return std::round(value / step) * step; }

}  // namespace hamr::rcss::format
