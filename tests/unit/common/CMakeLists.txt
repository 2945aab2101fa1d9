meniscus_add_test(NAME common_tests LABEL unit
  SOURCES
    csv_writer_test.cpp
    atomic_file_test.cpp
  LIBS meniscus::common)
