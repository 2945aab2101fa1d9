meniscus_add_test(NAME common_tests LABEL unit
  SOURCES
    csv_writer_test.cpp
    atomic_file_test.cpp
    printable_test.cpp
  LIBS meniscus::common
  INCLUDE ${PROJECT_SOURCE_DIR}/tests/unit)  # the helpers shared by areas: support/
