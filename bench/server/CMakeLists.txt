# The manager's benchmarks: WebSocket fan-out through the event hub on a real
# net::Server (stream_bench.cpp); on a real hamr-manager running live matches
# of hamr-sim and hamr-agent robots, the kill-robot call's latency
# (kill_bench.cpp) and the manager's memory under 100 stream clients
# (live_stream_bench.cpp); and http_load.sh, which loads a running
# hamr-manager with wrk. The C++ benchmarks' clients and process handling
# come from the test support libraries, so they are built only with the tests.
if(TARGET hamr::test_http)
  hamr_add_benchmark(server_stream_bench
    SOURCES stream_bench.cpp
    DEPS hamr::server_net hamr::test_http)
endif()

if(TARGET hamr::test_http AND TARGET hamr::test_support)
  find_package(nlohmann_json 3 REQUIRED)

  # A real hamr-manager child with its scratch directory and an API client.
  hamr_add_library(bench_live_manager
    SOURCES live_manager.cpp
    DEPS hamr::test_support hamr::test_http nlohmann_json::nlohmann_json)

  # A benchmark that runs the build's hamr-manager, hamr-sim and hamr-agent.
  function(hamr_add_live_manager_benchmark name source)
    hamr_add_benchmark(${name}
      SOURCES ${source}
      DEPS hamr::bench_live_manager)
    target_compile_definitions(${name} PRIVATE
      HAMR_MANAGER_PATH="$<TARGET_FILE:hamr-manager>"
      HAMR_SIM_PATH="$<TARGET_FILE:hamr-sim>"
      HAMR_AGENT_PATH="$<TARGET_FILE:hamr-agent>")
    add_dependencies(${name} hamr-manager hamr-sim hamr-agent)
  endfunction()

  hamr_add_live_manager_benchmark(server_kill_bench kill_bench.cpp)
  hamr_add_live_manager_benchmark(server_live_stream_bench live_stream_bench.cpp)
endif()
