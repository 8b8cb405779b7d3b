#include "sim/match/options.hpp"

#include <charconv>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "rcss/format/number.hpp"
#include "rcss/params/param_value.hpp"
#include "rcss/params/player_param_list.hpp"
#include "rcss/params/server_param_list.hpp"

namespace hamr::sim::match {

namespace {

constexpr std::string_view kServerPrefix = "server::";
constexpr std::string_view kPlayerPrefix = "player::";
constexpr std::string_view kHamrPrefix = "hamr::";

bool is_boolean_option(std::string_view key) {
  static const std::set<std::string, std::less<>> booleans = [] {
    std::set<std::string, std::less<>> names;
#define HAMR_COLLECT_BOOL(type, name, default_value, since)          \
  if (std::string_view(#type) == "bool") {                           \
    names.insert(std::string(kServerPrefix) + #name);                \
  }
    HAMR_SERVER_PARAMS(HAMR_COLLECT_BOOL)
#undef HAMR_COLLECT_BOOL
#define HAMR_COLLECT_BOOL(type, name, default_value, since)          \
  if (std::string_view(#type) == "bool") {                           \
    names.insert(std::string(kPlayerPrefix) + #name);                \
  }
    HAMR_PLAYER_PARAMS(HAMR_COLLECT_BOOL)
#undef HAMR_COLLECT_BOOL
    names.insert(std::string(kHamrPrefix) + "local_sockets");
    return names;
  }();
  return booleans.contains(key);
}

bool is_option(std::string_view arg) {
  while (!arg.empty() && arg.front() == '-') {
    arg.remove_prefix(1);
  }
  return arg.starts_with(kServerPrefix) || arg.starts_with(kPlayerPrefix) ||
         arg.starts_with(kHamrPrefix);
}

tl::expected<long, std::string> parse_long(std::string_view key, std::string_view value) {
  long out = 0;
  const auto* end = value.data() + value.size();
  const auto [ptr, error] = std::from_chars(value.data(), end, out);
  if (error != std::errc{} || ptr != end) {
    return tl::make_unexpected(fmt::format("bad value '{}' for {} (expects an integer)", value, key));
  }
  return out;
}

tl::expected<void, std::string> apply(Options& options, std::string_view key,
                                      std::string_view value) {
  if (key.starts_with(kServerPrefix)) {
    const auto name = key.substr(kServerPrefix.size());
    if (name == "synch_timeout_ms") {
      auto ms = parse_long(key, value);
      if (!ms || *ms < 1) {
        return tl::make_unexpected(
            fmt::format("bad value '{}' for {} (expects a positive integer)", value, key));
      }
      options.synch_timeout_ms = static_cast<int>(*ms);
      return {};
    }
    return options.server.set(name, value);
  }
  if (key.starts_with(kPlayerPrefix)) {
    return options.player.set(key.substr(kPlayerPrefix.size()), value);
  }
  const auto name = key.substr(kHamrPrefix.size());
  if (name == "bind_address") {
    options.bind_address = std::string(value);
    return {};
  }
  if (name == "local_sockets") {
    return rcss::params::assign_value(options.local_sockets, key, value);
  }
  if (name == "seed") {
    auto seed = parse_long(key, value);
    if (!seed || *seed < 0 || *seed > 0xffffffffL) {
      return tl::make_unexpected(
          fmt::format("bad value '{}' for {} (expects 0…4294967295)", value, key));
    }
    options.seed = static_cast<std::uint32_t>(*seed);
    return {};
  }
  if (name == "expected_players") {
    auto players = parse_long(key, value);
    if (!players || *players < 0 || *players > 22) {
      return tl::make_unexpected(fmt::format("bad value '{}' for {} (expects 0…22)", value, key));
    }
    options.expected_players = static_cast<int>(*players);
    return {};
  }
  if (name == "result_file") {
    options.result_file = std::string(value);
    return {};
  }
  return tl::make_unexpected(fmt::format("unknown option {}", key));
}

std::string default_text(double value) {
  std::string out;
  rcss::format::append_number(out, value);
  return out;
}
std::string default_text(int value) { return std::to_string(value); }
std::string default_text(bool value) { return value ? "true" : "false"; }
std::string default_text(const std::string& value) { return fmt::format("'{}'", value); }

}  // namespace

tl::expected<Options, std::string> parse_options(const std::vector<std::string>& args) {
  Options options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view arg = args[i];
    if (arg == "--help" || arg == "-h" || arg == "-help") {
      options.help = true;
      continue;
    }
    if (arg == "--check-options") {
      options.check_only = true;
      continue;
    }
    if (!is_option(arg)) {
      return tl::make_unexpected(fmt::format("unknown argument '{}' (see --help)", arg));
    }
    while (arg.front() == '-') {
      arg.remove_prefix(1);
    }
    std::string_view key = arg;
    std::string_view value;
    if (const auto eq = arg.find('='); eq != std::string_view::npos) {
      key = arg.substr(0, eq);
      value = arg.substr(eq + 1);
    } else if (i + 1 < args.size() && !is_option(args[i + 1])) {
      value = args[++i];
    } else if (is_boolean_option(key)) {
      value = "true";
    } else {
      return tl::make_unexpected(fmt::format("option {} needs a value", key));
    }
    if (auto applied = apply(options, key, value); !applied) {
      return tl::make_unexpected(applied.error());
    }
  }
  return options;
}

std::string options_help() {
  std::string out =
      "Usage: hamr-sim [OPTION=VALUE]...\n"
      "An RCSS-compatible soccer simulator. Options take rcssserver's forms:\n"
      "  server::NAME=VALUE  --server::NAME=VALUE  -server::NAME VALUE\n"
      "\n"
      "hamr-sim's own options:\n"
      "  hamr::bind_address=ADDR      address of every socket (default 127.0.0.1)\n"
      "  hamr::local_sockets=BOOL     also serve each port P by AF_UNIX datagrams at the\n"
      "                               abstract name hamr-rcss:P (default false)\n"
      "  hamr::seed=N                 random seed of the match (default: random)\n"
      "  hamr::result_file=PATH       result JSON file (default: next to the game log)\n"
      "  hamr::expected_players=N     players of both teams the kick-off waits for; synch\n"
      "                               mode: step S at TIME 0 waits for min(S, N) of them\n"
      "                               (default 0: 22, and no wait)\n"
      "  server::synch_timeout_ms=N   synch mode: longest wait for (done) per cycle (default "
      "200)\n"
      "  --check-options              check the options as a start would, then exit (0, or 2\n"
      "                               with the error) without opening a socket\n"
      "  --help, -h                   this text\n"
      "\nServer parameters (server::NAME, default):\n";
  const rcss::params::ServerParams server;
  const rcss::params::PlayerParams player;
#define HAMR_HELP_LINE(type, name, default_value, since) \
  out += fmt::format("  server::{:<34} {}\n", #name, default_text(server.name));
  HAMR_SERVER_PARAMS(HAMR_HELP_LINE)
#undef HAMR_HELP_LINE
  out += "\nPlayer parameters (player::NAME, default):\n";
#define HAMR_HELP_LINE(type, name, default_value, since) \
  out += fmt::format("  player::{:<34} {}\n", #name, default_text(player.name));
  HAMR_PLAYER_PARAMS(HAMR_HELP_LINE)
#undef HAMR_HELP_LINE
  return out;
}

}  // namespace hamr::sim::match
