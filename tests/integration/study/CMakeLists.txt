# `meniscus study accuracy` end to end on a tiny dry scene: table, figures, model, resumption.
if(NOT TARGET meniscus)
  return()
endif()
meniscus_add_test(NAME study_integration_tests LABEL integration TIMEOUT 300
  SOURCES
    ../daemon/daemon_harness.cpp
    study_test.cpp
  LIBS meniscus::accuracy meniscus::bus meniscus::runner meniscus::scene meniscus::common
       Threads::Threads)
add_dependencies(study_integration_tests meniscus)
