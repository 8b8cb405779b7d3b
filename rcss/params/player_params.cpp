#include "rcss/params/player_params.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "rcss/params/param_value.hpp"

namespace hamr::rcss::params {
namespace {

constexpr std::array kPlayerParamNames = {
#define HAMR_PARAM_NAME(type, name, default_value, since) std::string_view(#name),
    HAMR_PLAYER_PARAMS(HAMR_PARAM_NAME)
#undef HAMR_PARAM_NAME
};

static_assert(std::is_sorted(kPlayerParamNames.begin(), kPlayerParamNames.end()),
              "player_param_list.hpp must stay sorted by name");

}  // namespace

tl::expected<void, std::string> PlayerParams::set(std::string_view name, std::string_view value) {
#define HAMR_SET_PARAM(type, param, default_value, since) \
  if (name == #param) {                                   \
    return assign_value(param, name, value);              \
  }
  HAMR_PLAYER_PARAMS(HAMR_SET_PARAM)
#undef HAMR_SET_PARAM
  return tl::unexpected(fmt::format("unknown parameter {}", name));
}

bool PlayerParams::has(std::string_view name) {
  return std::binary_search(kPlayerParamNames.begin(), kPlayerParamNames.end(), name);
}

std::string PlayerParams::to_message(int version) const {
  std::string out;
  out.reserve(1024);
  out += "(player_param ";
#define HAMR_APPEND_PARAM(type, param, default_value, since) \
  if (since <= version) {                                    \
    out += "(" #param " ";                                   \
    append_value(out, param);                                \
    out += ')';                                              \
  }
  HAMR_PLAYER_PARAMS(HAMR_APPEND_PARAM)
#undef HAMR_APPEND_PARAM
  out += ')';
  return out;
}

tl::expected<PlayerParams, std::string> PlayerParams::from_message(const sexpr::Value& message) {
  if (message.head() != "player_param") {
    return tl::unexpected(std::string("not a player_param message"));
  }
  PlayerParams params;
  for (std::size_t i = 1; i < message.size(); ++i) {
    const sexpr::Value& pair = message[i];
    if (!pair.is_list() || pair.size() != 2 || !pair[0].is_symbol() || !pair[1].is_atom()) {
      return tl::unexpected(fmt::format("malformed player_param entry {}", i));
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

}  // namespace hamr::rcss::params
