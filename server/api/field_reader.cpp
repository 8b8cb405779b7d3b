#include "server/api/field_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace hamr::server::api {

using nlohmann::json;

FieldReader::FieldReader(const json& object, std::string prefix, std::vector<FieldError>& errors)
    : object_(object), prefix_(std::move(prefix)), errors_(errors) {}

bool FieldReader::has(std::string_view name) const { return find(name) != nullptr; }

std::string FieldReader::path(std::string_view name) const {
  return prefix_.empty() ? std::string(name) : fmt::format("{}.{}", prefix_, name);
}

void FieldReader::fail(std::string_view name, std::string message) {
  errors_.push_back({path(name), std::move(message)});
}

const json* FieldReader::find(std::string_view name) const {
  if (!object_.is_object()) {
    return nullptr;
  }
  const auto found = object_.find(name);
  if (found == object_.end() || found->is_null()) {
    return nullptr;
  }
  return &*found;
}

void FieldReader::wrong_type(std::string_view name, std::string_view wanted, const json& value) {
  fail(name, fmt::format("must be {}, not {}", wanted, value.type_name()));
}

std::optional<std::string> FieldReader::string(std::string_view name) {
  const json* value = find(name);
  if (value == nullptr) {
    return std::nullopt;
  }
  if (!value->is_string()) {
    wrong_type(name, "a string", *value);
    return std::nullopt;
  }
  return value->get<std::string>();
}

std::optional<std::int64_t> FieldReader::integer(std::string_view name, std::int64_t low,
                                                 std::int64_t high) {
  const json* value = find(name);
  if (value == nullptr) {
    return std::nullopt;
  }
  if (!value->is_number_integer()) {
    wrong_type(name, "an integer", *value);
    return std::nullopt;
  }
  const bool too_big = value->is_number_unsigned() &&
                       value->get<std::uint64_t>() > static_cast<std::uint64_t>(high);
  const auto number = value->get<std::int64_t>();
  if (too_big || number < low || number > high) {
    fail(name, fmt::format("must be an integer in {}..{}", low, high));
    return std::nullopt;
  }
  return number;
}

std::optional<double> FieldReader::number(std::string_view name) {
  const json* value = find(name);
  if (value == nullptr) {
    return std::nullopt;
  }
  if (!value->is_number()) {
    wrong_type(name, "a number", *value);
    return std::nullopt;
  }
  const double number = value->get<double>();
  if (!std::isfinite(number)) {
    fail(name, "must be a finite number");
    return std::nullopt;
  }
  return number;
}

std::optional<bool> FieldReader::boolean(std::string_view name) {
  const json* value = find(name);
  if (value == nullptr) {
    return std::nullopt;
  }
  if (!value->is_boolean()) {
    wrong_type(name, "a boolean", *value);
    return std::nullopt;
  }
  return value->get<bool>();
}

const json* FieldReader::object(std::string_view name) {
  const json* value = find(name);
  if (value == nullptr) {
    return nullptr;
  }
  if (!value->is_object()) {
    wrong_type(name, "an object", *value);
    return nullptr;
  }
  return value;
}

const json* FieldReader::array(std::string_view name) {
  const json* value = find(name);
  if (value == nullptr) {
    return nullptr;
  }
  if (!value->is_array()) {
    wrong_type(name, "an array", *value);
    return nullptr;
  }
  return value;
}

void FieldReader::reject_unknown(std::initializer_list<std::string_view> known) {
  if (!object_.is_object()) {
    return;
  }
  for (const auto& [key, value] : object_.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      fail(key, "unknown field");
    }
  }
}

}  // namespace hamr::server::api
