meniscus_add_test(NAME rheology_tests LABEL unit
  SOURCES
    annular_cell_test.cpp
    block_statistic_test.cpp
    cohesion_test.cpp
    control_numbers_test.cpp
    friction_fits_test.cpp
    least_squares_test.cpp
    rheometer_truth_test.cpp
    steady_window_test.cpp
    student_t_test.cpp
  LIBS meniscus::rheology
  INCLUDE ${PROJECT_SOURCE_DIR}/tests/unit)  # the helpers shared by areas: support/
