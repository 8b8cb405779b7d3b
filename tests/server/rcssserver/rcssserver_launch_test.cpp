#include "server/rcssserver/rcssserver_launch.hpp"

#include <gtest/gtest.h>

#include <map>

namespace hamr::server::rcssserver {
namespace {

std::map<std::string, std::string> as_map(
    const std::vector<std::pair<std::string, std::string>>& environment) {
  return {environment.begin(), environment.end()};
}

TEST(RcssserverLaunchTest, ConfigurationStaysInTheMatchFolder) {
  const auto env = as_map(environment("/data/matches/7", "/opt/hamr/libhamr-loopback-bind.so",
                                      std::nullopt));
  EXPECT_EQ(env.at("RCSS_CONF_DIR"), "/data/matches/7/rcssserver-conf");
  EXPECT_EQ(conf_dir("/data/matches/7"), "/data/matches/7/rcssserver-conf");
  EXPECT_EQ(env.at("LD_PRELOAD"), "/opt/hamr/libhamr-loopback-bind.so");
}

TEST(RcssserverLaunchTest, TheManagersOwnPreloadsComeAfterTheLoopbackLibrary) {
  EXPECT_EQ(as_map(environment("/m", "/l.so", "/usr/lib/libfoo.so")).at("LD_PRELOAD"),
            "/l.so:/usr/lib/libfoo.so");
  EXPECT_EQ(as_map(environment("/m", "/l.so", "")).at("LD_PRELOAD"), "/l.so");
}

}  // namespace
}  // namespace hamr::server::rcssserver
