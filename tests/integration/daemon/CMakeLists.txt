# The real meniscusd on loopback with a temporary database; each test starts and stops its own.
# The tests run the binaries: they are built first. The calibration test waits for the cost
# benchmark (about a minute of CPU), hence the timeout.
meniscus_add_test(NAME daemon_integration_tests LABEL integration TIMEOUT 300
  REQUIRES meniscusd meniscus
  SOURCES
    daemon_harness.cpp
    submit_result_test.cpp
    restart_test.cpp
    concurrency_test.cpp
    bad_frames_test.cpp
    cancel_test.cpp
    limits_test.cpp
    accuracy_job_test.cpp
    accuracy_model_test.cpp
    campaign_test.cpp
    calibration_test.cpp
  LIBS meniscus::bus meniscus::storage meniscus::runner meniscus::scene meniscus::accuracy
       meniscus::campaign
       Threads::Threads
  DEPENDS meniscusd meniscus)
