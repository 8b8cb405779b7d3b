// The hamr-loopback-bind preload library, loaded into a probe program the
// way the manager loads it into rcssserver (LD_PRELOAD).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace {

// The probe's output, run with `preload` (none when empty).
std::string run_probe(const std::string& preload) {
  std::string command;
  if (!preload.empty()) {
    command = "LD_PRELOAD='" + preload + "' ";
  }
  command += "'" HAMR_BIND_PROBE_PATH "'";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return "popen failed";
  }
  std::string output;
  char buffer[256];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) {
    output += buffer;
  }
  ::pclose(pipe);
  return output;
}

TEST(LoopbackBindTest, WithoutTheLibraryTheProbeBindsEveryAddress) {
  const std::string output = run_probe("");
  EXPECT_NE(output.find("ipv4 0.0.0.0\n"), std::string::npos) << output;
}

TEST(LoopbackBindTest, AnAnyAddressBecomesLoopback) {
  const std::string output = run_probe(HAMR_LOOPBACK_BIND_PATH);
  EXPECT_NE(output.find("ipv4 127.0.0.1\n"), std::string::npos) << output;
  // IPv6 when the machine has it: :: becomes ::1.
  if (output.find("ipv6 none") == std::string::npos) {
    EXPECT_NE(output.find("ipv6 ::1\n"), std::string::npos) << output;
  }
}

}  // namespace
