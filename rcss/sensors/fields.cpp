#include "rcss/sensors/fields.hpp"

#include <limits>

#include "rcss/sexpr/writer.hpp"

namespace hamr::rcss::sensors {

std::optional<double> real_at(sexpr::Node list, std::size_t index) {
  if (index >= list.size()) {
    return std::nullopt;
  }
  return list[index].as_double();
}

std::optional<int> int_at(sexpr::Node list, std::size_t index) {
  if (index >= list.size()) {
    return std::nullopt;
  }
  auto value = list[index].as_int();
  if (!value || *value < std::numeric_limits<int>::min() ||
      *value > std::numeric_limits<int>::max()) {
    return std::nullopt;
  }
  return static_cast<int>(*value);
}

std::optional<int> int_field(sexpr::Node field) {
  if (field.size() != 2) {
    return std::nullopt;
  }
  return int_at(field, 1);
}

std::optional<Side> side_from(std::string_view name) {
  if (name == "l") {
    return Side::Left;
  }
  if (name == "r") {
    return Side::Right;
  }
  return std::nullopt;
}

std::string join_from(sexpr::Node list, std::size_t first) {
  std::string out;
  for (std::size_t i = first; i < list.size(); ++i) {
    if (i != first) {
      out += ' ';
    }
    if (list[i].is_list()) {
      sexpr::write_to(out, list[i]);
    } else {
      out += list[i].text();
    }
  }
  return out;
}

tl::unexpected<SensorError> fail(std::string message) {
  return tl::unexpected(SensorError{std::move(message)});
}

}  // namespace hamr::rcss::sensors
