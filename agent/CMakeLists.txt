# hamr-agent — one HAMR robot. One library per layer.
add_subdirectory(world)
add_subdirectory(controller)
add_subdirectory(coordinator)
add_subdirectory(net)
add_subdirectory(controller/behaviors)
add_subdirectory(telemetry)
add_subdirectory(sequencer)
add_subdirectory(deliberator)
