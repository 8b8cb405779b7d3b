#pragma once

#include <string_view>

namespace hamr::server::net {

// The Content-Type for a file name by its extension (case-insensitive);
// "application/octet-stream" when unknown. Text types carry charset=utf-8.
[[nodiscard]] std::string_view mime_type(std::string_view file_name);

}  // namespace hamr::server::net
