# Long DEM validation runs against published numbers and trends (issue 2). Run them with
#   ctest --test-dir build -L validation --output-on-failure
# (about two hours on 2 quiet cores, most of it the frictionless run at I = 0.001; the numbers
# are printed for docs/validation.md).
# MENISCUS_VALIDATION_THREADS=N sets the thread count (default 2; results do not depend on it).
meniscus_add_test(NAME dem_validation LABEL validation
  SOURCES dry_rheology_validation.cpp
  LIBS meniscus::runner meniscus::scene meniscus::rheology
  TIMEOUT 14400)
