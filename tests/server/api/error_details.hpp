#pragma once

#include <string>
#include <vector>

#include "server/api/api_error.hpp"

namespace hamr::server::api {

// Readers of a refusal's details for the request-validation tests.

// The fields named in `error`'s details, in order.
inline std::vector<std::string> fields(const ApiError& error) {
  std::vector<std::string> names;
  for (const auto& detail : error.details) {
    names.push_back(detail.field);
  }
  return names;
}

// The message of the first detail about `field`; empty if there is none.
inline std::string message_of(const ApiError& error, const std::string& field) {
  for (const auto& detail : error.details) {
    if (detail.field == field) {
      return detail.message;
    }
  }
  return "";
}

}  // namespace hamr::server::api
