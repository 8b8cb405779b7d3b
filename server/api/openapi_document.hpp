#pragma once

#include <string_view>

namespace hamr::server::api {

// The OpenAPI 3.0 document of /api/v1 (server/api/openapi.json, embedded at
// build time), served as /api/v1/openapi.json.
[[nodiscard]] std::string_view openapi_document();

}  // namespace hamr::server::api
