#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "server/api/api_error.hpp"
#include "server/store/queries.hpp"

namespace hamr::server::api {

// What the experiment routes ask of the manager (docs/experiments.md),
// results in the contract's JSON or the ApiError to answer with. The body
// of a create is handed over as it came (parsed JSON): the plan's rules
// live with the experiments (server/experiment/plan.hpp). Implementations
// must be safe to call from several HTTP threads at once.
class ExperimentService {
 public:
  virtual ~ExperimentService() = default;

  // Validates the plan request, records the experiment and starts it; the
  // experiment object. request.invalid with every field error.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> create_experiment(
      const nlohmann::json& body) = 0;
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> list_experiments(
      const store::Page& page) = 0;
  // The ready-made plans, each as the plan document a create takes:
  // {"plans": [DOCUMENT...]}, by name.
  [[nodiscard]] virtual nlohmann::json plans() const = 0;
  // The experiment object with its games. experiment.not_found.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> experiment(std::int64_t id) = 0;
  // Stops its running games and keeps the finished; experiment.not_running
  // once over.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> stop_experiment(
      std::int64_t id) = 0;
  // The statistics of its finished games (JSON), and one CSV row per game.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> experiment_report(
      std::int64_t id) = 0;
  [[nodiscard]] virtual tl::expected<std::string, ApiError> experiment_report_csv(
      std::int64_t id) = 0;
  // Merges shard result bundles (docs/bundles.md) named by the body
  // {"bundles": [PATH...], "experiment": ID}; the import's result, or
  // request.invalid, bundle.invalid, bundle.schema_mismatch,
  // bundle.plan_mismatch, experiment.not_found, experiment.running.
  [[nodiscard]] virtual tl::expected<nlohmann::json, ApiError> import_bundles(
      const nlohmann::json& body) = 0;
};

}  // namespace hamr::server::api
