# The rcssserver pieces without an rcssserver (CI has none): its report
# lines as it wrote them, the environment it is started with, and the
# loopback preload library loaded into a probe program.
hamr_add_test(server_rcssserver_test
  SOURCES
    loopback_bind_test.cpp
    rcssserver_launch_test.cpp
    rcssserver_report_test.cpp
  DEPS hamr::server_rcssserver)

# The probe is built without the sanitizers: a sanitized program refuses a
# preloaded library ahead of its runtime.
add_executable(hamr-bind-probe bind_probe.cpp)
target_compile_definitions(server_rcssserver_test PRIVATE
  HAMR_BIND_PROBE_PATH="$<TARGET_FILE:hamr-bind-probe>"
  HAMR_LOOPBACK_BIND_PATH="$<TARGET_FILE:hamr-loopback-bind>")
add_dependencies(server_rcssserver_test hamr-bind-probe hamr-loopback-bind)
