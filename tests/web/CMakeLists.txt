# Browser tests of the web console: node runs console.test.mjs, which drives
# Debian's chromium through playwright-core against a real hamr-manager and a
# real synchronous match. node_modules is not committed: run
# `npm ci --prefix tests/web` once before ctest (scripts/test does).
if(TARGET hamr-manager)
  find_program(HAMR_NODE node)
  if(HAMR_NODE)
    add_test(NAME web.console
      COMMAND ${HAMR_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/console.test.mjs
        --manager $<TARGET_FILE:hamr-manager>
        --sim $<TARGET_FILE:hamr-sim>
        --agent $<TARGET_FILE:hamr-agent>
        --web-root ${PROJECT_SOURCE_DIR}/web
        --artifacts ${PROJECT_BINARY_DIR}/test-artifacts/web
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(web.console PROPERTIES LABELS integration TIMEOUT 300)
  else()
    message(WARNING "node not found: the web console's browser test is not registered")
  endif()
endif()
