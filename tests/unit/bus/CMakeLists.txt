meniscus_add_test(NAME bus_tests LABEL unit
  SOURCES framing_test.cpp client_test.cpp pipeline_test.cpp curve_keys_test.cpp
  LIBS meniscus::bus meniscus::common Threads::Threads)
