#include "server/app/app.hpp"
#include "server/app/app_options.hpp"

int main(int argc, char** argv) {
  hamr::server::app::block_stop_signals();
  auto options = hamr::server::app::parse_app_options(argc, argv);
  if (!options) {
    return options.error().code;
  }
  return hamr::server::app::run(*options);
}
