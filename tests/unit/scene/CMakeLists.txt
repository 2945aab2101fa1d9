meniscus_add_test(NAME scene_tests LABEL unit TIMEOUT 600
  SOURCES scene_fuzz_test.cpp strict_parsing_test.cpp meaningless_values_test.cpp
          step_limits_test.cpp
  LIBS meniscus::runner meniscus::scene meniscus::common
  INCLUDE ${PROJECT_SOURCE_DIR}/tests/unit)  # the helpers shared by areas: support/
