# Unit tests of the API: request validation, and the router with every
# handler over a real Manager on a temporary database (no processes).
hamr_add_test(server_api_test
  SOURCES
    api_test.cpp
    list_query_test.cpp
    match_request_test.cpp
    task_request_test.cpp
    team_catalog_test.cpp
  DEPS hamr::server_api hamr::server_app ZLIB::ZLIB)
