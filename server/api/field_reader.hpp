#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/api/api_error.hpp"

namespace hamr::server::api {

// Reads the fields of one JSON object of a request body and collects every
// problem as a FieldError named by its dotted path (prefix + name), so a
// client learns all that is wrong with a body at once. Each getter returns
// nullopt when the field is absent (no error) or unusable (error recorded);
// the wrong JSON type is named in the message. Holds references to the
// object and the error list: both must outlive the reader. Not thread-safe.
class FieldReader {
 public:
  FieldReader(const nlohmann::json& object, std::string prefix, std::vector<FieldError>& errors);

  [[nodiscard]] bool has(std::string_view name) const;
  // The dotted path of `name` under this reader's prefix.
  [[nodiscard]] std::string path(std::string_view name) const;
  // Records an error for `name`.
  void fail(std::string_view name, std::string message);

  [[nodiscard]] std::optional<std::string> string(std::string_view name);
  [[nodiscard]] std::optional<std::int64_t> integer(std::string_view name, std::int64_t low,
                                                    std::int64_t high);
  // A finite number (integer or real).
  [[nodiscard]] std::optional<double> number(std::string_view name);
  [[nodiscard]] std::optional<bool> boolean(std::string_view name);
  // The nested object, or nullptr when absent (or null) or not an object.
  [[nodiscard]] const nlohmann::json* object(std::string_view name);
  [[nodiscard]] const nlohmann::json* array(std::string_view name);
  // Records an error for every key not in `known`.
  void reject_unknown(std::initializer_list<std::string_view> known);

 private:
  // The field's value when present and not null.
  [[nodiscard]] const nlohmann::json* find(std::string_view name) const;
  void wrong_type(std::string_view name, std::string_view wanted, const nlohmann::json& value);

  const nlohmann::json& object_;
  std::string prefix_;
  std::vector<FieldError>& errors_;
};

}  // namespace hamr::server::api
