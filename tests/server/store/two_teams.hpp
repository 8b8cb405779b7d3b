#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "server/store/records.hpp"

namespace hamr::server::store::testing {

// A match row with only its two teams set (empty config): what tests that
// seed a database start from.
inline NewMatch two_teams(std::string left, std::string left_architecture, std::string right,
                          std::string right_architecture) {
  NewMatch match;
  match.config = nlohmann::json::object();
  match.left_name = std::move(left);
  match.left_architecture = std::move(left_architecture);
  match.right_name = std::move(right);
  match.right_architecture = std::move(right_architecture);
  return match;
}

}  // namespace hamr::server::store::testing
