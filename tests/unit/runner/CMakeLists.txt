# The runner's defences: checksummed checkpoints (a damaged one is refused as corrupt, older ones
# without a checksum still resume), the step limits it applies before any step, and the
# morphology output.
meniscus_add_test(NAME runner_tests LABEL unit
  SOURCES checkpoint_checksum_test.cpp run_limits_test.cpp morphology_output_test.cpp
  LIBS meniscus::runner meniscus::scene meniscus::common
  INCLUDE ${PROJECT_SOURCE_DIR}/tests/unit  # the helpers shared by areas: support/
  DEFINITIONS RUNNER_TEST_SCENES_DIR="${PROJECT_SOURCE_DIR}/tests/data/scenes")
