#pragma once

#include <string>

#include <boost/beast/http/verb.hpp>

#include "server/net/router.hpp"

namespace hamr::server::api {

// Who may call a route: anyone (health, openapi), anyone on a loopback-bound
// manager and token holders otherwise (reads), or token holders only (every
// mutating call).
enum class Access { Public, Read, Write };

// One endpoint of the API: what Api::install() adds to the router and what
// the OpenAPI document must describe.
struct Route {
  boost::beast::http::verb method = boost::beast::http::verb::get;
  std::string pattern;
  Access access = Access::Read;
  net::RouteHandler handler;
};

}  // namespace hamr::server::api
