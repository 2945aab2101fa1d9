# Numerical stability of the hard cases (issue: strong cohesion, quasistatic flow, stiff grains
# and more). Part of the default test run; each case takes seconds.
meniscus_add_test(NAME hard_cases_tests LABEL hard TIMEOUT 300
  SOURCES hard_cases_test.cpp
  LIBS meniscus::runner meniscus::scene meniscus::common)
