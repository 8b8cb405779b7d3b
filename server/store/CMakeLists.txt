# hamr::server_store — SQLite storage of the manager: migrations, the single
# writer thread, telemetry mapping, read queries.

find_package(SQLiteCpp REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)

# Migrations, in order. Never edit a released one: append a new file.
set(HAMR_SCHEMA_MIGRATIONS
  ${PROJECT_SOURCE_DIR}/schema/0001_initial.sql
  ${PROJECT_SOURCE_DIR}/schema/0002_task_lifecycle.sql
  ${PROJECT_SOURCE_DIR}/schema/0003_experiments.sql
  ${PROJECT_SOURCE_DIR}/schema/0004_experiment_game_summary.sql
  ${PROJECT_SOURCE_DIR}/schema/0005_cycle_stats_by_match.sql
)

# Embed every migration as a raw string in a generated source file; editing
# a listed file re-runs the configure step.
set(migration_entries "")
foreach(sql_file IN LISTS HAMR_SCHEMA_MIGRATIONS)
  get_filename_component(sql_name ${sql_file} NAME)
  string(REGEX MATCH "^[0-9]+" sql_version ${sql_name})
  math(EXPR sql_version "${sql_version}")
  file(READ ${sql_file} sql_text)
  if(sql_text MATCHES "\\)hamr_sql\"")
    message(FATAL_ERROR "${sql_name} contains the raw string delimiter )hamr_sql\"")
  endif()
  string(APPEND migration_entries
    "    {${sql_version}, \"${sql_name}\", R\"hamr_sql(${sql_text})hamr_sql\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sql_file})
endforeach()
set(migrations_source ${CMAKE_CURRENT_BINARY_DIR}/embedded_migrations.cpp)
configure_file(embedded_migrations.cpp.in ${migrations_source} @ONLY)

hamr_add_library(server_store
  SOURCES
    bulk_insert.cpp
    checkpointer.cpp
    csv.cpp
    database.cpp
    message_tally.cpp
    migrations.cpp
    queries.cpp
    recorder.cpp
    robot_id.cpp
    task_agreement.cpp
    task_lifecycle.cpp
    telemetry_fields.cpp
    telemetry_writer.cpp
    ${migrations_source}
  DEPS
    SQLiteCpp
    SQLite::SQLite3
    nlohmann_json::nlohmann_json
    spdlog::spdlog
    fmt::fmt
    Threads::Threads
)
