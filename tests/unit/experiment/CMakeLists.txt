meniscus_add_test(NAME experiment_tests LABEL unit
  SOURCES sha256_test.cpp systematic_budget_test.cpp
  LIBS meniscus::experiment)
