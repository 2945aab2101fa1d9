# Acquisition end to end: inspect, and acquire into a real meniscusd on loopback (the daemon
# harness of tests/integration/daemon).
if(NOT TARGET meniscusd OR NOT TARGET meniscus)
  return()
endif()
meniscus_add_test(NAME acquisition_integration_tests LABEL integration TIMEOUT 120
  SOURCES
    ../daemon/daemon_harness.cpp
    acquisition_test.cpp
  LIBS meniscus::bus meniscus::storage meniscus::experiment meniscus::runner meniscus::scene
       Threads::Threads)
target_include_directories(acquisition_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../daemon)
add_dependencies(acquisition_integration_tests meniscusd meniscus)
