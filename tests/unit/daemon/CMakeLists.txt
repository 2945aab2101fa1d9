# Pieces of meniscusd tested without the daemon.
meniscus_add_test(NAME daemon_unit_tests LABEL unit
  SOURCES block_series_cache_test.cpp slurm_commands_test.cpp job_pricing_test.cpp
    machine_calibration_test.cpp access_rules_test.cpp
    request_queue_test.cpp tomography_requests_test.cpp
  LIBS meniscus::storage meniscusd_core
  INCLUDE ${PROJECT_SOURCE_DIR}/services/meniscusd ${PROJECT_SOURCE_DIR}/tests/unit/storage)
