#pragma once

#include <string>
#include <tl/expected.hpp>
#include <vector>

#include "cli/invocation.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace hamr::cli {

// hamrctl's `experiment` commands (issue 11, docs/hamrctl.md):
//   experiment run --plan NAME | --plan-file FILE [--games N] [--parallel K]
//                  [--half-time S] [--seed N] [--wait]
//   experiment list [--limit N] [--offset N]
//   experiment plans
//   experiment show ID | stop ID
//   experiment report ID [--format table|json|csv|html]
//   experiment import BUNDLE... [--experiment ID]
// The constructor registers them on hamrctl's CLI::App (whose parse writes
// into this object, so it must outlive the parse and stays where it was
// built); fill() turns the one given into the Invocation. Ranges are the
// API's (docs/api.md, Experiments); the plan name is the manager's to check.
class ExperimentCommands {
 public:
  explicit ExperimentCommands(CLI::App& app);
  ExperimentCommands(const ExperimentCommands&) = delete;
  ExperimentCommands& operator=(const ExperimentCommands&) = delete;

  // Whether the command line named an experiment command.
  [[nodiscard]] bool parsed() const;
  // Sets `invocation`'s request, view and experiment options for it; a
  // usage error's message when the options do not go together.
  [[nodiscard]] tl::expected<void, std::string> fill(Invocation& invocation) const;

 private:
  struct Values {
    std::string plan, plan_file;
    int games = 0, parallel = 0, half_time = 0, limit = 0, offset = 0;
    long long seed = 0, id = 0;
    bool wait = false;
    std::string format = "table";
    std::vector<std::string> bundles;
    long long into = 0;
  };
  Values v_;
  CLI::App* experiment_ = nullptr;
  CLI::App* run_ = nullptr;
  CLI::App* list_ = nullptr;
  CLI::App* plans_ = nullptr;
  CLI::App* show_ = nullptr;
  CLI::App* stop_ = nullptr;
  CLI::App* report_ = nullptr;
  CLI::App* import_ = nullptr;
  CLI::Option* into_ = nullptr;
  CLI::Option* plan_ = nullptr;
  CLI::Option* plan_file_ = nullptr;
  CLI::Option* games_ = nullptr;
  CLI::Option* parallel_ = nullptr;
  CLI::Option* half_time_ = nullptr;
  CLI::Option* seed_ = nullptr;
  CLI::Option* limit_ = nullptr;
  CLI::Option* offset_ = nullptr;
};

// For `experiment run --plan-file FILE`: reads FILE, a plan document
// (docs/api.md, Experiments), into the request's body as `plan`, beside the
// overrides. Does nothing for any other invocation. An error message when
// FILE cannot be read or is not a JSON object.
[[nodiscard]] tl::expected<void, std::string> load_plan_file(Invocation& invocation);

}  // namespace hamr::cli
