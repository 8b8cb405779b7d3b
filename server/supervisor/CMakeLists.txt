# hamr::server_supervisor — child processes (process groups, pidfd exit
# watch, stdin/stdout pipes, stderr logs) and the UDP port-block pool.
hamr_add_library(server_supervisor
  SOURCES
    port_pool.cpp
    process.cpp
  DEPS Boost::boost Threads::Threads)
