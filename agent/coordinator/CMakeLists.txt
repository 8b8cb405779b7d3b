# hamr::agent_coordinator — the Coordinator layer: the say-message codec,
# task utilities, the marking assignment and the decentralised task auction.
hamr_add_library(agent_coordinator
  SOURCES
    message_codec.cpp
  DEPS hamr::agent_world Eigen3::Eigen fmt::fmt)
