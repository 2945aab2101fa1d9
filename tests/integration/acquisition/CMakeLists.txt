# Acquisition end to end: inspect, and acquire into a real meniscusd on loopback (the daemon
# harness of tests/integration/daemon); the layouts and damaged files are written by the unit
# tests' helpers (tests/unit/acquisition/test_support).
meniscus_add_test(NAME acquisition_integration_tests LABEL integration TIMEOUT 120
  REQUIRES meniscusd meniscus
  SOURCES
    ../daemon/daemon_harness.cpp
    ../../unit/acquisition/test_support.cpp
    acquire_support.cpp
    acquisition_test.cpp
    bad_inputs_test.cpp
    layouts_test.cpp
  LIBS meniscus::bus meniscus::storage meniscus::experiment meniscus::runner meniscus::scene
       Threads::Threads
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/../daemon ${PROJECT_SOURCE_DIR}/tests/unit/acquisition
  DEFINITIONS ACQUISITION_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/rheometer"
  DEPENDS meniscusd meniscus)
