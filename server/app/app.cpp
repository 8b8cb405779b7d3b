#include "server/app/app.hpp"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "server/api/api.hpp"
#include "server/app/manager.hpp"
#include "server/app/token.hpp"
#include "server/net/auth.hpp"
#include "server/net/event_hub.hpp"
#include "server/net/router.hpp"
#include "server/net/server.hpp"
#include "server/net/static_files.hpp"

namespace hamr::server::app {
namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

bool binds_loopback(const std::string& host) {
  boost::system::error_code error;
  const auto address = boost::asio::ip::make_address(host, error);
  return !error && net::is_loopback(address);
}

}  // namespace

void block_stop_signals() {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

int run(const AppOptions& options) {
  auto token =
      resolve_token(options.token_file, db_directory(options.db_path), options.rotate_token);
  if (!token) {
    std::fprintf(stderr, "hamr-manager: %s\n", token.error().c_str());
    return 1;
  }
  switch (token->source) {
    case TokenSource::Created:
      std::printf("hamr-manager token written to %s\n", token->file->c_str());
      break;
    case TokenSource::Rotated:
      std::printf("hamr-manager new token written to %s (the old one no longer works)\n",
                  token->file->c_str());
      break;
    case TokenSource::Kept:
      std::printf("hamr-manager token read from %s\n", token->file->c_str());
      break;
    case TokenSource::Environment:
    case TokenSource::TokenFile:
      break;
  }

  net::EventHub hub;
  ManagerOptions manager_options;
  manager_options.db_path = options.db_path;
  manager_options.data_dir = options.data_dir;
  manager_options.sim_path = options.sim_path;
  manager_options.agent_path = options.agent_path;
  manager_options.loopback_bind = options.loopback_bind;
  manager_options.port_base = options.port_base;
  manager_options.port_blocks = options.port_blocks;
  manager_options.keep_matches = options.keep_matches;
  manager_options.keep_days = options.keep_days;
  manager_options.teams = options.teams;
  auto manager = Manager::open(manager_options, hub);
  if (!manager) {
    std::fprintf(stderr, "hamr-manager: %s\n", manager.error().c_str());
    return 1;
  }
  if (const int aborted = (*manager)->aborted_at_start(); aborted > 0) {
    spdlog::warn("{} match(es) of a previous run marked aborted", aborted);
  }

  api::ApiOptions api_options;
  api_options.token = token->value;
  api_options.token_for_reads = !binds_loopback(options.host);
  const api::Api api(**manager, api_options);
  net::Router router;
  api.install(router);
  const net::StaticFiles files(options.web_root);
  router.set_fallback([&files](const net::Request& request) { return files.serve(request); });

  net::ServerOptions server_options;
  server_options.host = options.host;
  server_options.port = options.port;
  server_options.threads = options.threads;
  server_options.allowed_hosts = options.allowed_hosts;
  net::Server server(server_options,
                     {[&router](const net::Request& request) { return router.handle(request); },
                      [&api](const net::Request& request) { return api.upgrade(request); }},
                     hub);
  auto endpoint = server.start();
  if (!endpoint) {
    std::fprintf(stderr, "hamr-manager: cannot listen on %s:%u: %s\n", options.host.c_str(),
                 options.port, endpoint.error().c_str());
    return 1;
  }
  const auto address = endpoint->address();
  const std::string shown =
      address.is_v6() ? "[" + address.to_string() + "]" : address.to_string();
  std::printf("hamr-manager listening on http://%s:%u/\n", shown.c_str(), endpoint->port());
  std::fflush(stdout);

  const sigset_t set = stop_signals();
  int signal_number = 0;
  sigwait(&set, &signal_number);
  spdlog::info("signal {}: shutting down", signal_number);
  (*manager)->stop_games();
  server.stop();
  (*manager)->shutdown();
  return 0;
}

}  // namespace hamr::server::app
