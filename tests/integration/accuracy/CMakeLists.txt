meniscus_add_test(NAME accuracy_integration_tests LABEL integration TIMEOUT 600
  SOURCES quote_against_run_test.cpp
  LIBS meniscus::runner meniscus::accuracy meniscus::scene meniscus::common)
