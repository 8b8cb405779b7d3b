#include "cli/experiment_commands.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace hamr::cli {
namespace {

constexpr const char* kExperiments = "/api/v1/experiments";

}  // namespace

ExperimentCommands::ExperimentCommands(CLI::App& app) {
  experiment_ = app.add_subcommand(
      "experiment", "Run experiments (many games of a plan), follow them, read their statistics");
  experiment_->require_subcommand(1);

  run_ = experiment_->add_subcommand(
      "run", "Start an experiment from a ready-made plan or a plan document of one's own");
  plan_ = run_->add_option("--plan", v_.plan, "Plan name (aa, thesis-ch5, …: the manager's list)");
  plan_file_ = run_->add_option("--plan-file", v_.plan_file,
                                "A plan document (JSON: name, studied, arms…) to run instead");
  plan_->excludes(plan_file_);
  games_ = run_->add_option("--games", v_.games, "Games of every arm")->check(CLI::Range(1, 1000));
  parallel_ = run_->add_option("--parallel", v_.parallel, "Games played at a time")
                  ->check(CLI::Range(1, 16));
  half_time_ = run_->add_option("--half-time", v_.half_time, "Half time of every game, seconds")
                   ->check(CLI::Range(1, 3600));
  seed_ = run_->add_option("--seed", v_.seed, "Seed every game's seed is derived from")
              ->check(CLI::Range(0LL, 2147483647LL));
  run_->add_flag("--wait", v_.wait,
                 "Follow it to its end with a progress line (games done, running, ETA), then "
                 "print its report");

  list_ = experiment_->add_subcommand("list", "Experiments, newest first");
  limit_ = list_->add_option("--limit", v_.limit, "Rows per page (1-1000)")
               ->check(CLI::Range(1, 1000));
  offset_ = list_->add_option("--offset", v_.offset, "Rows to skip")->check(CLI::NonNegativeNumber);

  plans_ = experiment_->add_subcommand(
      "plans", "The ready-made plans (with --json: their documents, for --plan-file)");

  const auto with_id = [this](CLI::App* command) {
    command->add_option("experiment", v_.id, "Experiment id")
        ->required()
        ->check(CLI::Range(1LL, 9223372036854775807LL));
    return command;
  };
  show_ = with_id(experiment_->add_subcommand("show", "An experiment's progress and games"));
  stop_ = with_id(experiment_->add_subcommand(
      "stop", "Stop an experiment: its running games stop, finished ones are kept"));
  report_ = with_id(experiment_->add_subcommand(
      "report", "An experiment's statistics over its finished games"));
  report_
      ->add_option("--format", v_.format,
                   "table (ours beside the thesis' Table 5.2), json, csv (one row per game), or "
                   "html (a self-contained page with the tables and histograms)")
      ->check(CLI::IsMember({"table", "json", "csv", "html"}))
      ->capture_default_str();

  import_ = experiment_->add_subcommand(
      "import",
      "Merge shard result bundles (hamr-manager run-shard --out DIR) into the manager's history");
  import_
      ->add_option("bundles", v_.bundles,
                   "Bundle directories, as the manager's machine sees them (relative paths are "
                   "taken from here)")
      ->required();
  into_ = import_
              ->add_option("--experiment", v_.into,
                           "The experiment to merge into (default: the newest of the bundles' "
                           "plan, else a new one)")
              ->check(CLI::Range(1LL, 9223372036854775807LL));
}

bool ExperimentCommands::parsed() const { return experiment_->parsed(); }

tl::expected<void, std::string> ExperimentCommands::fill(Invocation& invocation) const {
  auto& request = invocation.request;
  auto& options = invocation.experiment;
  invocation.view = View::Experiment;
  const std::string one = fmt::format("{}/{}", kExperiments, v_.id);
  if (run_->parsed()) {
    if (plan_->count() == 0 && plan_file_->count() == 0) {
      return tl::make_unexpected(
          std::string("experiment run needs --plan NAME or --plan-file FILE"));
    }
    nlohmann::json body = nlohmann::json::object();
    if (plan_->count() > 0) {
      body["plan"] = v_.plan;
    }
    if (games_->count() > 0) {
      body["games"] = v_.games;
    }
    if (parallel_->count() > 0) {
      body["parallel"] = v_.parallel;
    }
    if (half_time_->count() > 0) {
      body["half_time"] = v_.half_time;
    }
    if (seed_->count() > 0) {
      body["seed"] = v_.seed;
    }
    request = {"POST", kExperiments, body.dump()};
    options = {ExperimentOptions::Action::Created, v_.wait, v_.plan_file};
  } else if (list_->parsed()) {
    std::string query;
    if (limit_->count() > 0) {
      query += fmt::format("limit={}", v_.limit);
    }
    if (offset_->count() > 0) {
      query += fmt::format("{}offset={}", query.empty() ? "" : "&", v_.offset);
    }
    request = {"GET", query.empty() ? kExperiments : fmt::format("{}?{}", kExperiments, query),
               std::nullopt};
    options.action = ExperimentOptions::Action::List;
  } else if (plans_->parsed()) {
    request = {"GET", "/api/v1/experiment-plans", std::nullopt};
    options.action = ExperimentOptions::Action::Plans;
  } else if (show_->parsed()) {
    request = {"GET", one, std::nullopt};
    options.action = ExperimentOptions::Action::Details;
  } else if (stop_->parsed()) {
    request = {"POST", one + "/stop", std::nullopt};
    options.action = ExperimentOptions::Action::Stopping;
  } else if (import_->parsed()) {
    nlohmann::json paths = nlohmann::json::array();
    for (const auto& bundle : v_.bundles) {
      std::error_code error;
      const auto absolute = std::filesystem::absolute(bundle, error);
      paths.push_back((error ? std::filesystem::path(bundle) : absolute.lexically_normal())
                          .string());
    }
    nlohmann::json body = {{"bundles", std::move(paths)}};
    if (into_->count() > 0) {
      body["experiment"] = v_.into;
    }
    request = {"POST", fmt::format("{}/import", kExperiments), body.dump()};
    options.action = ExperimentOptions::Action::Imported;
  } else if (report_->parsed()) {
    if (v_.format == "csv" || v_.format == "html") {
      request = {"GET", fmt::format("{}/report.{}", one, v_.format), std::nullopt};
      invocation.view = View::Text;
    } else {
      request = {"GET", one + "/report", std::nullopt};
      if (v_.format == "json") {
        invocation.view = View::Text;
      }
      options.action = ExperimentOptions::Action::Report;
    }
  }
  return {};
}

tl::expected<void, std::string> load_plan_file(Invocation& invocation) {
  const std::string& path = invocation.experiment.plan_file;
  if (invocation.view != View::Experiment || path.empty() || !invocation.request.body) {
    return {};
  }
  std::ifstream in(path);
  if (!in) {
    return tl::make_unexpected(fmt::format("--plan-file {}: cannot be read", path));
  }
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  auto plan = nlohmann::json::parse(text, nullptr, false);
  if (!plan.is_object()) {
    return tl::make_unexpected(
        fmt::format("--plan-file {}: not a JSON object (a plan document: name, studied, arms…)",
                    path));
  }
  auto body = nlohmann::json::parse(*invocation.request.body);
  body["plan"] = std::move(plan);
  invocation.request.body = body.dump();
  return {};
}

}  // namespace hamr::cli
