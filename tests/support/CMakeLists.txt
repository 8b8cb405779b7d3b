# hamr::test_support — test doubles and a small scripted RCSS client library.
hamr_add_library(test_support
  SOURCES
    udp_client.cpp
  DEPS Boost::boost Threads::Threads)
