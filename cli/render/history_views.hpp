#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace hamr::cli::render {

// The history kinds `hamrctl history` knows: the last part of
// /api/v1/matches/{id}/KIND.
inline constexpr std::string_view kHistoryKinds[] = {"events", "utilities", "bids", "awards",
                                                     "messages"};

// `history MATCH KIND`: one row per item with the columns of that kind
// (contract: the history endpoints), "no <kind>" for an empty page, and
// the paging footer. An unknown kind prints each item's JSON.
[[nodiscard]] std::string history(std::string_view kind, const nlohmann::json& list);

}  // namespace hamr::cli::render
