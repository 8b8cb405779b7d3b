# hamr::test_http — synchronous Beast HTTP and WebSocket clients for tests of
# the manager (net, API, CLI).
hamr_add_library(test_http
  SOURCES
    http_client.cpp
    websocket_client.cpp
  DEPS Boost::boost Threads::Threads)
