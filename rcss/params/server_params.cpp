#include "rcss/params/server_params.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "rcss/params/param_value.hpp"
#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::params {
namespace {

constexpr std::array kServerParamNames = {
#define HAMR_PARAM_NAME(type, name, default_value, since) std::string_view(#name),
    HAMR_SERVER_PARAMS(HAMR_PARAM_NAME)
#undef HAMR_PARAM_NAME
};

}  // namespace

tl::expected<void, std::string> ServerParams::set(std::string_view name, std::string_view value) {
#define HAMR_SET_PARAM(type, param, default_value, since) \
  if (name == #param) {                                   \
    return assign_value(param, name, value);              \
  }
  HAMR_SERVER_PARAMS(HAMR_SET_PARAM)
#undef HAMR_SET_PARAM
  return tl::unexpected(fmt::format("unknown parameter {}", name));
}

bool ServerParams::has(std::string_view name) {
  return std::binary_search(kServerParamNames.begin(), kServerParamNames.end(), name);
}

std::string ServerParams::to_message(int version) const {
  std::string out;
  out.reserve(4608);
  out += "(server_param ";
#define HAMR_APPEND_PARAM(type, param, default_value, since) \
  if (since <= version) {                                    \
    out += "(" #param " ";                                   \
    append_value(out, param);                                \
    out += ')';                                              \
  }
  HAMR_SERVER_PARAMS(HAMR_APPEND_PARAM)
#undef HAMR_APPEND_PARAM
  out += ')';
  return out;
}

tl::expected<ServerParams, std::string> ServerParams::from_message(const sexpr::Value& message) {
  if (message.head() != "server_param") {
    return tl::unexpected(std::string("not a server_param message"));
  }
  ServerParams params;
  for (std::size_t i = 1; i < message.size(); ++i) {
    const sexpr::Value& pair = message[i];
    if (!pair.is_list() || pair.size() != 2 || !pair[0].is_symbol() || !pair[1].is_atom()) {
      return tl::unexpected(fmt::format("malformed server_param entry {}", i));
    }
    if (!has(pair[0].text())) {
      continue;
    }
    if (auto result = params.set(pair[0].text(), pair[1].text()); !result) {
      return tl::unexpected(std::move(result.error()));
    }
  }
  return params;
}

int ServerParams::half_time_cycles() const {
  return static_cast<int>(std::lround(half_time * 1000.0 / simulator_step));
}

int ServerParams::extra_half_time_cycles() const {
  return static_cast<int>(std::lround(extra_half_time * 1000.0 / simulator_step));
}

}  // namespace hamr::rcss::params
