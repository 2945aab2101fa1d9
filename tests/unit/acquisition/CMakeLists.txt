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
  LIBS meniscus::acquisition)
# meniscus_add_test's MENISCUS_TEST_DATA_DIR is taken relative to the calling folder, so name the
# sample files' folder explicitly.
target_compile_definitions(acquisition_tests PRIVATE
  ACQUISITION_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/rheometer")
# The number-style detector is internal, but tested directly.
target_include_directories(acquisition_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/acquisition/src)
