# Acquisition end to end: inspect, and acquire into a real meniscusd on loopback (the daemon
# harness of tests/integration/daemon); the layouts and damaged files are written by the unit
# tests' helpers (tests/unit/acquisition/test_support).
if(NOT TARGET meniscusd OR NOT TARGET meniscus)
  return()
endif()
meniscus_add_test(NAME acquisition_integration_tests LABEL integration TIMEOUT 120
  SOURCES
    ../daemon/daemon_harness.cpp
    ../../unit/acquisition/test_support.cpp
    acquire_support.cpp
    acquisition_test.cpp
    bad_inputs_test.cpp
    layouts_test.cpp
  LIBS meniscus::bus meniscus::storage meniscus::experiment meniscus::runner meniscus::scene
       Threads::Threads)
target_include_directories(acquisition_integration_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/../daemon ${PROJECT_SOURCE_DIR}/tests/unit/acquisition)
target_compile_definitions(acquisition_integration_tests PRIVATE
  ACQUISITION_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/rheometer")
add_dependencies(acquisition_integration_tests meniscusd meniscus)
