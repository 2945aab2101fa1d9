# The dashboard in a real browser: Debian's headless Chromium driven by playwright-core (npm,
# pinned by services/dashboard/package-lock.json; no browser download) against a real meniscusd
# on loopback with a temporary database. Screenshots of each view go to screenshots/ here.
if(NOT TARGET meniscusd OR NOT TARGET meniscus OR NOT MENISCUS_DASHBOARD_NODE_MODULES)
  return()
endif()
find_program(MENISCUS_NODE node REQUIRED)
add_test(NAME dashboard_browser_test
  COMMAND ${MENISCUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.test.mjs)
set_tests_properties(dashboard_browser_test PROPERTIES
  LABELS browser
  TIMEOUT 300
  ENVIRONMENT "MENISCUSD=$<TARGET_FILE:meniscusd>;MENISCUS=$<TARGET_FILE:meniscus>;MENISCUS_NODE_MODULES=${MENISCUS_DASHBOARD_NODE_MODULES};MENISCUS_EXAMPLES=${MENISCUS_EXAMPLES_DIR};MENISCUS_TINY_SCENE=${PROJECT_SOURCE_DIR}/tests/integration/daemon/data/tiny-dry.json;MENISCUS_SCREENSHOTS=${CMAKE_CURRENT_BINARY_DIR}/screenshots;MENISCUS_CHROMIUM=/usr/bin/chromium")
