# hamr::server_experiment_stats — the statistics of an experiment's arms and
# of comparisons between them (docs/statistics.md); distributions from
# Boost.Math, results as values with errors, JSON for the report.
find_package(nlohmann_json 3 REQUIRED)
hamr_add_library(server_experiment_stats
  SOURCES
    stats/bootstrap.cpp
    stats/chi_squared_normality.cpp
    stats/cohens_d.cpp
    stats/experiment_statistics.cpp
    stats/holm.cpp
    stats/mann_whitney_u.cpp
    stats/sample.cpp
    stats/shapiro_wilk.cpp
    stats/stats_error.cpp
    stats/thesis_z_test.cpp
    stats/welch_t_test.cpp
  DEPS nlohmann_json::nlohmann_json Boost::boost)

# hamr::server_experiment_report — what is derived from the report JSON: the
# per-k summary of the arms that kill robots, and the report as a
# self-contained HTML page (GET /experiments/{id}/report.html); the API's
# handlers link it, so it depends on nothing of the manager.
hamr_add_library(server_experiment_report
  SOURCES kill_summary.cpp report_html.cpp
  DEPS nlohmann_json::nlohmann_json fmt::fmt)

# hamr::server_experiment — experiments (docs/experiments.md): plans as data
# (validated as POST /matches validates a match), their store tables, and
# the runner that plays their games as manager matches, K at a time.
find_package(spdlog REQUIRED)
find_package(SQLiteCpp REQUIRED)
hamr_add_library(server_experiment
  SOURCES
    bundle_import.cpp
    bundle_manifest.cpp
    disk_need.cpp
    experiment_store.cpp
    experiments.cpp
    plan.cpp
    possession.cpp
    shard.cpp
  DEPS
    hamr::server_experiment_stats
    hamr::server_experiment_report
    hamr::server_api
    hamr::server_match
    hamr::server_net
    hamr::server_store
    SQLiteCpp
    nlohmann_json::nlohmann_json
    spdlog::spdlog
    fmt::fmt
    Threads::Threads)
# The bundles' manifests name the programs' version.
target_compile_definitions(hamr_server_experiment PRIVATE
  HAMR_PROGRAM_VERSION="${PROJECT_VERSION}")
