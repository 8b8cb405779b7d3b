// hamrctl: the terminal client of hamr-manager. See docs/hamrctl.md.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/net/http_transport.hpp"
#include "cli/watch/terminal_keys.hpp"

int main(int argc, char** argv) {
  using namespace hamr::cli;
  App::Hooks hooks;
  hooks.transport = [](const net::Url& url, const std::optional<std::string>& token,
                       std::chrono::milliseconds timeout) -> std::unique_ptr<net::Transport> {
    return std::make_unique<net::HttpTransport>(url, token, timeout);
  };
  hooks.environment = process_environment;
  hooks.out_is_terminal = isatty(STDOUT_FILENO) == 1;
  hooks.open_keys = watch::open_terminal_keys;
  // scripts/run keeps its database, and so the token, in data/ of the
  // repository, where hamrctl is usually run from. Only the working
  // directory is searched, so what hamrctl sends does not depend on where
  // its binary lies.
  hooks.local_token_files.push_back("data/hamr-token");
  App app(std::move(hooks), std::cout, std::cerr);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return static_cast<int>(app.run(args));
}
