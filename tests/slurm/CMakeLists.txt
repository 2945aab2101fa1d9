# Tests against a real single-node Slurm started by deploy/slurm-local.sh (root and the Debian
# slurm-wlm and munge packages; skipped otherwise). They share one local cluster's name and
# CPUs, so no two run at once.
set(MENISCUS_SLURM_LOCAL ${PROJECT_SOURCE_DIR}/deploy/slurm-local.sh)

add_test(NAME slurm_local_smoke
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/local_slurm_smoke.sh ${MENISCUS_SLURM_LOCAL})
set_tests_properties(slurm_local_smoke PROPERTIES
  LABELS slurm TIMEOUT 120 RESOURCE_LOCK slurm SKIP_RETURN_CODE 77)

# meniscusd's Slurm executor end to end (the daemon on loopback, its jobs on the local cluster).
# Each test case starts and stops its own local cluster (about 2 s).
if(TARGET meniscusd AND TARGET meniscus)
  add_executable(slurm_executor_tests slurm_executor_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/integration/daemon/daemon_harness.cpp)
  target_link_libraries(slurm_executor_tests PRIVATE meniscus::bus meniscus::storage
    meniscus::runner meniscus::scene Threads::Threads GTest::gtest GTest::gtest_main meniscus_warnings)
  target_include_directories(slurm_executor_tests PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/integration/daemon)
  target_compile_definitions(slurm_executor_tests PRIVATE
    MENISCUS_SLURM_LOCAL="${MENISCUS_SLURM_LOCAL}"
    MENISCUS_EXAMPLES_DIR="${MENISCUS_EXAMPLES_DIR}"
    MENISCUS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/integration/daemon/data"
    MENISCUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(slurm_executor_tests
    PROPERTIES LABELS slurm TIMEOUT 600 RESOURCE_LOCK slurm
    DISCOVERY_TIMEOUT 60)
  add_dependencies(slurm_executor_tests meniscusd meniscus)
endif()
