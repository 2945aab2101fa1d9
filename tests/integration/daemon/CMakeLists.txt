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
    morphology_store_test.cpp
  LIBS meniscus::bus meniscus::storage meniscus::runner meniscus::scene meniscus::accuracy
       meniscus::campaign meniscus::morphology
       Threads::Threads
  DEPENDS meniscusd meniscus)

# LD_PRELOAD'ed into meniscusd by disk_full_test.cpp: ENOSPC on the database while a flag exists.
add_library(meniscus_disk_full_shim MODULE disk_full_shim.cpp)
target_link_libraries(meniscus_disk_full_shim PRIVATE ${CMAKE_DL_LIBS})

# Safe on a network: CURVE keys and roles, ownership, revocation, one daemon per database, and
# the daemon's own limits (ids, frames, text in logs).
meniscus_add_test(NAME security_integration_tests LABEL integration TIMEOUT 300
  REQUIRES meniscusd meniscus
  SOURCES
    daemon_harness.cpp
    curve_daemon.cpp
    curve_test.cpp
    daemon_limits_test.cpp
    disk_full_test.cpp
  LIBS meniscus::bus meniscus::storage meniscus::runner meniscus::scene meniscus::experiment
       Threads::Threads
  DEFINITIONS MENISCUS_DISK_FULL_SHIM="$<TARGET_FILE:meniscus_disk_full_shim>"
  DEPENDS meniscusd meniscus meniscus_disk_full_shim)
