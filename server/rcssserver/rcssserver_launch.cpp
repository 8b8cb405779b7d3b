#include "server/rcssserver/rcssserver_launch.hpp"

namespace hamr::server::rcssserver {

std::filesystem::path conf_dir(const std::filesystem::path& match_dir) {
  return match_dir / "rcssserver-conf";
}

std::vector<std::pair<std::string, std::string>> environment(
    const std::filesystem::path& match_dir, const std::filesystem::path& loopback_bind,
    std::optional<std::string_view> inherited_preload) {
  std::string preload = loopback_bind.string();
  if (inherited_preload && !inherited_preload->empty()) {
    // ld.so takes a colon- or space-separated list.
    preload += ":";
    preload += *inherited_preload;
  }
  return {{"RCSS_CONF_DIR", conf_dir(match_dir).string()}, {"LD_PRELOAD", preload}};
}

}  // namespace hamr::server::rcssserver
