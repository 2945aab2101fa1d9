# `meniscus study accuracy` end to end on a tiny dry scene: table, figures, model, resumption.
meniscus_add_test(NAME study_integration_tests LABEL integration TIMEOUT 300
  REQUIRES meniscus
  SOURCES ../daemon/daemon_harness.cpp study_test.cpp
  LIBS meniscus::accuracy meniscus::bus meniscus::runner meniscus::scene meniscus::common
       meniscus::storage
       Threads::Threads
  DEPENDS meniscus)
