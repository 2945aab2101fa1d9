meniscus_add_test(NAME acquisition_tests LABEL unit
  SOURCES
    test_support.cpp
    annular_log_test.cpp
    bad_inputs_test.cpp
    encodings_test.cpp
    follower_test.cpp
    formats_test.cpp
    layouts_test.cpp
    mutation_test.cpp
    real_files_test.cpp
    units_test.cpp
  LIBS meniscus::acquisition
  # The number-style detector is internal, but tested directly.
  INCLUDE ${PROJECT_SOURCE_DIR}/core/acquisition/src
  # MENISCUS_TEST_DATA_DIR is the calling folder's data/: name the sample files' folder.
  DEFINITIONS ACQUISITION_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/rheometer")
