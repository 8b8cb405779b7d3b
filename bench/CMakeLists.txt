add_subdirectory(core)
add_subdirectory(match)
add_subdirectory(agent)
