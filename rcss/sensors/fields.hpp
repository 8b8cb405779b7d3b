#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "rcss/sensors/sensor_error.hpp"
#include "rcss/sexpr/document.hpp"
#include "rcss/side.hpp"

namespace hamr::rcss::sensors {

// Small readers the sensor parsers share; all are total (never throw, never
// index out of range).

// The number at `list[index]`, or nothing if absent or not a number.
std::optional<double> real_at(sexpr::Node list, std::size_t index);

// The integer at `list[index]` if it fits an int.
std::optional<int> int_at(sexpr::Node list, std::size_t index);

// `(NAME N)`: the integer of a one-number field.
std::optional<int> int_field(sexpr::Node field);

// The side named `l` or `r`.
std::optional<Side> side_from(std::string_view name);

// Joins the texts of `list[first…]` with single spaces; lists are written
// back as S-expressions.
std::string join_from(sexpr::Node list, std::size_t first);

// An error value with `message`.
tl::unexpected<SensorError> fail(std::string message);

}  // namespace hamr::rcss::sensors
