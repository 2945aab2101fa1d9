# `meniscus morphology` through the binary: a phantom's classes as JSON and as text, and bad
# volumes refused with exit code 2 and a message naming the file.
meniscus_add_test(NAME morphology_cli_tests LABEL integration REQUIRES meniscus TIMEOUT 300
  SOURCES morphology_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/integration/cli/cli_runner.cpp
  LIBS meniscus::morphology meniscus::scene meniscus::proto meniscus::common
  DEPENDS meniscus
  INCLUDE ${PROJECT_SOURCE_DIR}/tests/integration/cli  # cli_runner.hpp
  DEFINITIONS MENISCUS_CLI_PATH="$<TARGET_FILE:meniscus>"
              CLI_TEST_SCENES_DIR="${PROJECT_SOURCE_DIR}/tests/data/scenes")
