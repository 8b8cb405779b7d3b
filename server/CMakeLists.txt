# hamr-manager: storage, process supervision, match runner, HTTP/WebSocket, API, app.
add_subdirectory(store)
add_subdirectory(supervisor)
add_subdirectory(rcssserver)
add_subdirectory(match)
add_subdirectory(net)
add_subdirectory(api)
add_subdirectory(experiment)
add_subdirectory(app)
