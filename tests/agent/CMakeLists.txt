add_subdirectory(world)
add_subdirectory(controller)
add_subdirectory(coordinator)
add_subdirectory(net)
