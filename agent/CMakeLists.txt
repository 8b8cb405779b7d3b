# hamr-agent — one HAMR robot. One library per layer.
add_subdirectory(world)
add_subdirectory(controller)
add_subdirectory(coordinator)
add_subdirectory(net)
add_subdirectory(controller/behaviors)
add_subdirectory(telemetry)
add_subdirectory(sequencer)
add_subdirectory(deliberator)
add_subdirectory(robot)
add_subdirectory(coach)

# hamr-agent — the robot program (thin main around hamr::agent_robot).
find_package(CLI11 REQUIRED)
hamr_add_executable(hamr-agent
  SOURCES main.cpp
  DEPS hamr::agent_robot hamr::agent_coach CLI11::CLI11)
