# hamr::server_match — one match's life: MatchConfig, the monitor and
# trainer clients of the soccer server (both over a DatagramHandshakeClient),
# the MatchRunner that starts and follows the server, with one TeamLauncher
# per side (AgentTeam: hamr-agent robots; CommandTeam: an external team),
# the MatchRegistry, and the check of a match's options by hamr-sim.
find_package(nlohmann_json 3 REQUIRED)
hamr_add_library(server_match
  SOURCES
    agent_team.cpp
    command_placeholders.cpp
    command_team.cpp
    frame.cpp
    match_config.cpp
    match_registry.cpp
    match_runner.cpp
    match_state.cpp
    monitor_client.cpp
    rcg_replay.cpp
    server_option_check.cpp
    team_launcher.cpp
    trainer_client.cpp
    datagram_handshake_client.cpp
  DEPS hamr::server_supervisor hamr::server_rcssserver hamr::rcss_core hamr::rcss_params nlohmann_json::nlohmann_json Boost::boost)
