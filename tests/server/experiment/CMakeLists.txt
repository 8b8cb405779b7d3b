# Unit tests of the experiment statistics against reference values computed
# independently (scipy, statsmodels, GNU Octave's statistics package), each
# cited at its test, and against the thesis' own Table 5.6.
hamr_add_test(server_experiment_stats_test
  SOURCES
    stats/bootstrap_test.cpp
    stats/chi_squared_normality_test.cpp
    stats/experiment_statistics_test.cpp
    stats/holm_test.cpp
    stats/sample_test.cpp
    stats/shapiro_wilk_test.cpp
    stats/thesis_z_test_test.cpp
    stats/two_sample_test.cpp
  DEPS hamr::server_experiment_stats)

# Experiment plans (ready-made plans, overrides, derived seeds, faults, field
# errors, the default parallel), the possession tally of a game, the
# record's repair at a manager's start and a schema-0003 experiment upgraded.
find_package(SQLiteCpp REQUIRED)
hamr_add_test(server_experiment_plan_test
  SOURCES disk_need_test.cpp experiment_store_test.cpp plan_test.cpp possession_test.cpp
  DEPS hamr::server_experiment SQLiteCpp)

# The report as an HTML page (one histogram per arm, escaped plan texts, no
# external resource) and its per-k summary of the arms that kill robots.
hamr_add_test(server_experiment_report_html_test
  SOURCES kill_summary_test.cpp report_html_test.cpp
  DEPS hamr::server_experiment_report)

# Shards and bundles (docs/bundles.md): every game in exactly one shard,
# plan digests and manifests; imports equal to the local run's report,
# idempotent, and refusing bundles of another plan or schema version.
hamr_add_test(server_experiment_bundle_test
  SOURCES shard_test.cpp bundle_import_test.cpp
  DEPS hamr::server_experiment SQLiteCpp)
