# `meniscus run` against bad inputs, through the binary: exit codes and messages of bad scenes,
# step limits, unwritable or full output folders.
meniscus_add_test(NAME cli_run_tests LABEL integration REQUIRES meniscus TIMEOUT 600
  SOURCES run_bad_scenes_test.cpp run_outputs_test.cpp cli_runner.cpp
  LIBS meniscus::scene meniscus::proto meniscus::common
  DEPENDS meniscus
  INCLUDE ${PROJECT_SOURCE_DIR}/tests/unit  # the helpers shared by areas: support/
  DEFINITIONS MENISCUS_CLI_PATH="$<TARGET_FILE:meniscus>"
              CLI_TEST_SCENES_DIR="${PROJECT_SOURCE_DIR}/tests/data/scenes")
