# The twin end to end: `meniscus report` on a prepared database, and meniscusd's comparator on
# loopback (a quick simulation, a replayed log, auto-simulation).
meniscus_add_test(NAME twin_integration_tests LABEL integration TIMEOUT 600
  REQUIRES meniscusd meniscus meniscus::twin_store
  SOURCES ../daemon/daemon_harness.cpp report_test.cpp comparator_test.cpp scene_auto_test.cpp
  LIBS meniscus::twin_store meniscus::accuracy meniscus::bus meniscus::storage meniscus::runner meniscus::scene
       Threads::Threads
  DEPENDS meniscusd meniscus)
