# hamr::server_rcssserver — what the manager does for a real rcssserver
# (docs/rcssserver.md): the environment it starts it with (its own
# configuration folder, sockets kept on loopback) and the reading of its
# report lines (missed cycles, giving up on silent clients, its seed).
hamr_add_library(server_rcssserver
  SOURCES
    rcssserver_launch.cpp
    rcssserver_report.cpp)

# libhamr-loopback-bind.so, preloaded into rcssserver: bind() of an "any"
# address becomes loopback. Built without the sanitizers (it is loaded into
# a program built without them) and with the C library's bind() found at
# run time.
add_library(hamr-loopback-bind MODULE loopback_bind.cpp)
target_compile_options(hamr-loopback-bind PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wconversion -Wold-style-cast
    -fvisibility=hidden>)
target_link_libraries(hamr-loopback-bind PRIVATE ${CMAKE_DL_LIBS})
