#pragma once

#include <vector>

#include "server/api/experiment_service.hpp"
#include "server/api/match_service.hpp"
#include "server/api/route.hpp"

namespace hamr::server::api::handlers {

// The routes of each handler family, bound to `service` (which must outlive
// the routes). Paths are the contract's, under /api/v1.

// GET /health, GET /openapi.json.
[[nodiscard]] std::vector<Route> health_routes(MatchService& service);
// POST/GET /matches, GET /matches/{id}, POST /matches/{id}/stop, GET /teams.
[[nodiscard]] std::vector<Route> match_routes(MatchService& service);
// GET /matches/{id}/robots, POST .../{robot}/kill, .../restart, GET .../log.
[[nodiscard]] std::vector<Route> robot_routes(MatchService& service);
// POST/GET /matches/{id}/tasks, GET/DELETE /matches/{id}/tasks/{task}.
[[nodiscard]] std::vector<Route> task_routes(MatchService& service);
// GET /matches/{id}/{events,utilities,bids,awards,messages,summary},
// .../message-counts, .../message-series, .../utility-series.
[[nodiscard]] std::vector<Route> history_routes(MatchService& service);
// GET /matches/{id}/log.rcg, GET /matches/{id}/log.rcl, GET /matches/{id}/frames.
[[nodiscard]] std::vector<Route> game_log_routes(MatchService& service);
// POST/GET /experiments, GET /experiments/{id}, POST .../stop, GET .../report[.csv].
[[nodiscard]] std::vector<Route> experiment_routes(ExperimentService& service);

}  // namespace hamr::server::api::handlers
