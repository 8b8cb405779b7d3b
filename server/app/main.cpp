#include <string_view>

#include "server/app/app.hpp"
#include "server/app/app_options.hpp"
#include "server/app/run_shard.hpp"

int main(int argc, char** argv) {
  hamr::server::app::block_stop_signals();
  if (argc > 1 && std::string_view(argv[1]) == "run-shard") {
    auto options = hamr::server::app::parse_shard_options(argc - 1, argv + 1);
    if (!options) {
      return options.error().code;
    }
    return hamr::server::app::run_shard(*options);
  }
  auto options = hamr::server::app::parse_app_options(argc, argv);
  if (!options) {
    return options.error().code;
  }
  return hamr::server::app::run(*options);
}
