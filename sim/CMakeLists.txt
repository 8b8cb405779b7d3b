# hamr-sim — the RCSS-compatible soccer server. One library per subfolder;
# sim/match holds the server that ties them together and the thin main.cpp.
add_subdirectory(world)
add_subdirectory(physics)
add_subdirectory(referee)
add_subdirectory(sensors)
add_subdirectory(log)
add_subdirectory(net)
add_subdirectory(clock)
add_subdirectory(match)
