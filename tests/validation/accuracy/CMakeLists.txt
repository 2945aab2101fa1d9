meniscus_add_test(NAME accuracy_validation LABEL validation TIMEOUT 3600
  SOURCES targeted_runs_validation.cpp
  LIBS meniscus::runner meniscus::accuracy meniscus::scene meniscus::common)
