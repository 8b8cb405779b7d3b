#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hamr::server::rcssserver {

// The folder, inside the match folder, that an rcssserver the manager
// starts takes for its configuration folder: it writes its server.conf,
// player.conf and CSVSaver.conf there (the defaults, as it found none)
// instead of ~/.rcssserver, which it would read and write otherwise (and,
// with USER unset, as a folder literally named "~" in its working
// directory).
std::filesystem::path conf_dir(const std::filesystem::path& match_dir);

// The environment added to an rcssserver's own (ProcessSpec::env):
// RCSS_CONF_DIR=conf_dir(match_dir), and LD_PRELOAD with
// `loopback_bind` (the hamr-loopback-bind library, which keeps every
// socket the server binds on loopback) ahead of the preloads the manager
// was given itself (`inherited_preload`, the manager's LD_PRELOAD, kept
// after ours).
std::vector<std::pair<std::string, std::string>> environment(
    const std::filesystem::path& match_dir, const std::filesystem::path& loopback_bind,
    std::optional<std::string_view> inherited_preload);

}  // namespace hamr::server::rcssserver
