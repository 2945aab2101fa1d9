meniscus_add_test(NAME scene_tests LABEL unit TIMEOUT 600
  SOURCES scene_fuzz_test.cpp
  LIBS meniscus::runner meniscus::scene meniscus::common)
