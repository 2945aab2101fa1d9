meniscus_add_test(NAME accuracy_integration_tests LABEL integration TIMEOUT 600
  SOURCES quote_against_run_test.cpp
  LIBS meniscus::runner meniscus::accuracy meniscus::scene meniscus::common)

# The CLI's local quote priced with this machine's cached calibration (runs the meniscus binary).
meniscus_add_test(NAME accuracy_quote_calibration_tests LABEL integration REQUIRES meniscus
  SOURCES quote_calibration_cli_test.cpp
  LIBS meniscus::accuracy meniscus::scene meniscus::proto meniscus::common
  DEPENDS meniscus
  DEFINITIONS MENISCUS_CLI_PATH="$<TARGET_FILE:meniscus>")
