# hamr::agent_coach — the team's online coach (`hamr-agent --coach`): the
# heterogeneous player types chosen before the kick-off by the formations'
# roles, sent with change_player_type.
find_package(nlohmann_json 3 REQUIRED)
hamr_add_library(agent_coach
  SOURCES
    online_coach.cpp
    type_assignment.cpp
  DEPS hamr::agent_net hamr::agent_sequencer hamr::rcss_params hamr::rcss_sensors
       nlohmann_json::nlohmann_json fmt::fmt)
