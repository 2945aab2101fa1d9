# Accuracy studies: --vary parsing, the configuration list, the reference, errors, the Pareto
# front and the model fit (pure logic, no runs).
meniscus_add_test(NAME accuracy_study_tests LABEL unit
  SOURCES study_test.cpp
  LIBS meniscus::accuracy meniscus::scene meniscus::common
  INCLUDE ${PROJECT_SOURCE_DIR}/tests/unit)  # the helpers shared by areas: support/

# Cost calibration: applying, refining and storing a machine's CPU cost coefficients.
meniscus_add_test(NAME accuracy_calibration_tests LABEL unit
  SOURCES calibration_test.cpp
  LIBS meniscus::runner meniscus::accuracy meniscus::scene meniscus::common)

# The machine's calibration cache: its path, load and save, calibrations of other machines.
meniscus_add_test(NAME accuracy_calibration_cache_tests LABEL unit
  SOURCES calibration_cache_test.cpp
  LIBS meniscus::accuracy meniscus::scene meniscus::common)
