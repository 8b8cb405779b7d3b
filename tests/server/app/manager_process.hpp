// A real hamr-manager process for whole-manager tests (manager_test.cpp,
// experiment_test.cpp): a scratch directory with its token, the process on
// loopback with its HTTP client, and /proc helpers for its children.
#pragma once

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/http/http_client.hpp"

namespace hamr::server::app::test {

using nlohmann::json;
using namespace std::chrono_literals;

inline constexpr const char* kToken = "integration-token";

// A scratch directory with a token file, removed at the end.
class Scratch {
 public:
  Scratch() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "hamr-manager-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) {
      path_ = pattern;
      std::ofstream(path_ / "token") << kToken << "\n";
    }
  }
  ~Scratch() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// UDP ports for this test process's matches, apart from other test
// binaries running at the same time (the pool also skips busy blocks).
inline int port_base() { return 20000 + static_cast<int>(getpid() % 1500) * 24; }

// A running hamr-manager and an HTTP client of it.
class ManagerProcess {
 public:
  // `extra`: more hamr-manager options.
  static std::unique_ptr<ManagerProcess> start(const Scratch& scratch,
                                               const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv = {
        HAMR_MANAGER_PATH, "--listen", "127.0.0.1:0", "--db",
        (scratch.path() / "hamr.db").string(), "--token-file", (scratch.path() / "token").string(),
        "--sim", HAMR_SIM_PATH, "--agent", HAMR_AGENT_PATH, "--port-base",
        std::to_string(port_base()), "--port-blocks", "8"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    auto child = test_support::ChildProcess::spawn(argv);
    if (!child) {
      return nullptr;
    }
    const std::regex banner(R"(hamr-manager listening on http://127\.0\.0\.1:(\d+)/)");
    while (auto line = child->read_line(20s)) {
      std::smatch found;
      if (std::regex_match(*line, found, banner)) {
        return std::unique_ptr<ManagerProcess>(new ManagerProcess(
            std::move(*child), static_cast<unsigned short>(std::stoi(found[1]))));
      }
    }
    return nullptr;
  }

  // The JSON answer to a call (null when the body is not JSON), its status.
  std::pair<int, json> call(const std::string& method, const std::string& target,
                            const std::string& body = "") {
    std::vector<std::pair<std::string, std::string>> headers;
    if (method != "GET") {
      headers.emplace_back("Authorization", std::string("Bearer ") + kToken);
    }
    auto response = http_.request(method, target, body, headers);
    if (!response) {
      return {0, json()};
    }
    return {response->status, json::parse(response->body, nullptr, false)};
  }

  std::string text(const std::string& target) {
    auto response = http_.request("GET", target);
    return response ? response->body : "";
  }

  // Polls GET target until `done` holds (a real condition; the deadline is
  // only a failure guard).
  json wait_for(const std::string& target, const std::function<bool(const json&)>& done,
                std::chrono::seconds limit = 120s) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    json last;
    while (std::chrono::steady_clock::now() < deadline) {
      last = call("GET", target).second;
      if (done(last)) {
        return last;
      }
      std::this_thread::sleep_for(50ms);
    }
    ADD_FAILURE() << "timed out waiting on " << target << ": " << last.dump();
    return last;
  }

  unsigned short port() const { return port_; }
  test_support::ChildProcess& process() { return child_; }
  pid_t pid() const { return pid_; }

 private:
  ManagerProcess(test_support::ChildProcess child, unsigned short port)
      : child_(std::move(child)), port_(port), http_("127.0.0.1", port) {
    pid_ = find_pid();
  }

  // Our child's pid: the hamr-manager process whose parent we are.
  static pid_t find_pid() {
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
      const auto name = entry.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) {
        continue;
      }
      std::ifstream stat(entry.path() / "stat");
      std::string pid, comm, state;
      pid_t parent = 0;
      stat >> pid >> comm >> state >> parent;
      if (parent == getpid() && comm == "(hamr-manager)") {
        return static_cast<pid_t>(std::stoi(pid));
      }
    }
    return -1;
  }

  test_support::ChildProcess child_;
  unsigned short port_;
  test_http::HttpClient http_;
  pid_t pid_ = -1;
};

// The pids of the processes named `comm` whose parent is `parent`.
inline std::vector<pid_t> children_named(pid_t parent, const std::string& comm) {
  std::vector<pid_t> found;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const auto name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    std::ifstream stat(entry.path() / "stat");
    std::string pid, command, state;
    pid_t ppid = 0;
    stat >> pid >> command >> state >> ppid;
    if (ppid == parent && command == "(" + comm + ")") {
      found.push_back(static_cast<pid_t>(std::stoi(pid)));
    }
  }
  return found;
}

// The scheduling policy of a process (/proc/PID/stat field 41: 0
// SCHED_OTHER, 3 SCHED_BATCH), or -1 when it is gone. Its comm is a
// program's name without spaces here.
inline int scheduling_policy(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string field;
  for (int i = 1; i < 41 && stat >> field; ++i) {
  }
  int policy = -1;
  stat >> policy;
  return stat ? policy : -1;
}

// The inode numbers of the sockets of one family, from /proc/net/udp (the
// 10th field of a row: "sl local rem st tx:rx tr:when retrnsmt uid timeout
// inode …") or /proc/net/unix (the 7th: "Num RefCount Protocol Flags Type St
// Inode [Path]").
inline std::set<std::string> socket_inodes(const std::string& table) {
  const std::size_t column = table == "unix" ? 6 : 9;
  std::ifstream listing("/proc/net/" + table);
  std::string line;
  std::getline(listing, line);
  std::set<std::string> inodes;
  while (std::getline(listing, line)) {
    std::istringstream row(line);
    std::string field;
    for (std::size_t i = 0; i <= column && row >> field; ++i) {
    }
    if (row) {
      inodes.insert(field);
    }
  }
  return inodes;
}

// The inode numbers of the sockets process `pid` holds open.
inline std::set<std::string> open_sockets(pid_t pid) {
  std::set<std::string> inodes;
  std::error_code error;
  for (const auto& fd :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd", error)) {
    const auto target = std::filesystem::read_symlink(fd.path(), error).string();
    if (!error && target.starts_with("socket:[")) {
      inodes.insert(target.substr(8, target.size() - 9));
    }
  }
  return inodes;
}

inline bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string id, comm, state;
  stat >> id >> comm >> state;
  return stat && state != "Z";
}

}  // namespace hamr::server::app::test
