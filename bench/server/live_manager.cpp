#include "bench/server/live_manager.hpp"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "tests/support/free_ports.hpp"

namespace hamr::bench::server {

namespace {

using namespace std::chrono_literals;

constexpr const char* kToken = "bench-token";
constexpr const char* kSetpriv = "/usr/bin/setpriv";
constexpr int kPortsPerBlock = 3;
constexpr auto kBannerTimeout = 20s;
constexpr auto kDrainPoll = 200ms;
constexpr auto kStopTimeout = 30s;

// The pids of our own children whose command name is hamr-manager.
std::set<pid_t> child_managers() {
  std::set<pid_t> found;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
    const auto name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    std::ifstream stat(entry.path() / "stat");
    std::string pid;
    std::string comm;
    std::string state;
    pid_t parent = 0;
    stat >> pid >> comm >> state >> parent;
    if (stat && parent == getpid() && comm == "(hamr-manager)") {
      found.insert(static_cast<pid_t>(std::stol(pid)));
    }
  }
  return found;
}

}  // namespace

tl::expected<std::unique_ptr<LiveManager>, std::string> LiveManager::start(
    const ManagerPrograms& programs, int port_blocks) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "hamr-bench-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    return tl::make_unexpected(std::string("cannot make a scratch directory"));
  }
  const std::filesystem::path scratch = pattern;
  auto fail = [&scratch](std::string why) {
    std::error_code error;
    std::filesystem::remove_all(scratch, error);
    return tl::make_unexpected(std::move(why));
  };
  std::ofstream(scratch / "token") << kToken << "\n";
  const auto port_base = test_support::free_udp_base(kPortsPerBlock * port_blocks);
  if (port_base == 0) {
    return fail("no free UDP port block");
  }
  const auto before = child_managers();
  std::vector<std::string> argv;
  // A benchmark stopped by a signal runs no destructor: setpriv makes the
  // kernel send the manager SIGTERM when we die, and its matches go with it.
  if (std::filesystem::exists(kSetpriv)) {
    argv = {kSetpriv, "--pdeathsig", "TERM", "--"};
  }
  for (const auto& arg :
       {programs.manager, std::string("--listen"), std::string("127.0.0.1:0"),
        std::string("--db"), (scratch / "hamr.db").string(), std::string("--token-file"),
        (scratch / "token").string(), std::string("--sim"), programs.sim,
        std::string("--agent"), programs.agent, std::string("--port-base"),
        std::to_string(port_base), std::string("--port-blocks"), std::to_string(port_blocks)}) {
    argv.push_back(arg);
  }
  auto child = test_support::ChildProcess::spawn(argv);
  if (!child) {
    return fail("cannot start " + programs.manager);
  }
  const std::regex banner(R"(hamr-manager listening on http://127\.0\.0\.1:(\d+)/)");
  std::ofstream log(scratch / "manager.log");
  while (auto line = child->read_line(kBannerTimeout)) {
    log << *line << '\n';
    std::smatch found;
    if (!std::regex_match(*line, found, banner)) {
      continue;
    }
    pid_t pid = -1;
    for (const pid_t candidate : child_managers()) {
      if (before.count(candidate) == 0) {
        pid = candidate;
      }
    }
    log.close();
    return std::unique_ptr<LiveManager>(new LiveManager(
        scratch, std::move(*child), pid, static_cast<unsigned short>(std::stoi(found[1]))));
  }
  child.reset();
  return fail("hamr-manager did not print its port within 20 s (see its stderr)");
}

LiveManager::LiveManager(std::filesystem::path scratch, test_support::ChildProcess child,
                         pid_t pid, unsigned short port)
    : scratch_(std::move(scratch)),
      child_(std::move(child)),
      pid_(pid),
      port_(port),
      token_(kToken),
      http_("127.0.0.1", port) {
  drain_thread_ = std::thread([this] { drain(); });
}

LiveManager::~LiveManager() {
  stop();
  std::error_code error;
  std::filesystem::remove_all(scratch_, error);
}

void LiveManager::drain() {
  std::ofstream log(scratch_ / "manager.log", std::ios::app);
  while (draining_.load()) {
    if (auto line = child_.read_line(kDrainPoll)) {
      log << *line << '\n';
    }
  }
}

std::optional<int> LiveManager::stop() {
  if (stopped_) {
    return child_.wait(0ms);
  }
  stopped_ = true;
  http_.close();
  // The drain thread is the only user of the child until it is joined.
  draining_.store(false);
  drain_thread_.join();
  child_.signal(SIGTERM);
  if (auto status = child_.wait(kStopTimeout)) {
    return status;
  }
  child_.signal(SIGKILL);
  child_.wait(kStopTimeout);
  return std::nullopt;
}

ApiAnswer LiveManager::call(const std::string& method, const std::string& target,
                            const std::string& body) {
  std::vector<std::pair<std::string, std::string>> headers;
  if (method != "GET") {
    headers.emplace_back("Authorization", "Bearer " + token_);
  }
  auto response = http_.request(method, target, body, headers);
  if (!response) {
    return {};
  }
  return {response->status, nlohmann::json::parse(response->body, nullptr, false)};
}

std::optional<nlohmann::json> LiveManager::wait_for(
    const std::string& target, const std::function<bool(const nlohmann::json&)>& done,
    std::chrono::seconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    auto answer = call("GET", target);
    if (answer.status == 200 && done(answer.body)) {
      return std::move(answer.body);
    }
    // Polling pace only: the condition is re-read from the manager each time.
    std::this_thread::sleep_for(20ms);
  }
  return std::nullopt;
}

long LiveManager::status_kib(const std::string& field) const {
  std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field, 0) == 0) {
      return std::stol(line.substr(field.size()));
    }
  }
  return 0;
}

double LiveManager::cpu_seconds() const {
  std::ifstream stat("/proc/" + std::to_string(pid_) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // Fields after the command name (which may hold spaces) start at state;
  // utime and stime are the 12th and 13th of them.
  const auto close = text.rfind(')');
  if (close == std::string::npos) {
    return 0.0;
  }
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int index = 1; index <= 13 && fields >> field; ++index) {
    if (index >= 12) {
      ticks += std::stod(field);
    }
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

long LiveManager::rss_kib() const { return status_kib("VmRSS:"); }

long LiveManager::peak_rss_kib() const { return status_kib("VmHWM:"); }

}  // namespace hamr::bench::server
