# hamr::agent_coordinator — the Coordinator layer: the say-message codec,
# task utilities, the marking assignment and the decentralised task auction.
hamr_add_library(agent_coordinator
  SOURCES
    auction.cpp
    marking.cpp
    message_codec.cpp
    task.cpp
    utility.cpp
  DEPS hamr::agent_world Eigen3::Eigen fmt::fmt)
