meniscus_add_test(NAME wet_validation LABEL validation TIMEOUT 7200
  SOURCES wet_validation_test.cpp
  LIBS meniscus::runner meniscus::scene meniscus::common)
