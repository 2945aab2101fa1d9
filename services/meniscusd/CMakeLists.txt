# meniscusd: the simulation job service (ROUTER api, scheduler, workers, SQLite writer, PUB events).
if(NOT TARGET meniscus::runner OR NOT TARGET meniscus::scene)
  return()  # the engine libraries are not in this tree yet
endif()

# The request side, socket-free: what each request does (request_handler.hpp) and what that
# calls, no api socket, workers or Slurm. A library of its own so that the request handler's fuzz
# target (tests/fuzz) builds only this part of the daemon.
meniscus_add_library(meniscusd_requests STATIC INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    daemon_config.cpp
    scheduler.cpp
    event_publisher.cpp
    request_handler.cpp
    run_ingest.cpp
    twin_queries.cpp
    accuracy_models.cpp
    refusal.cpp
    job_admission.cpp
    job_cancel.cpp
    campaign_progress.cpp
    campaign_requests.cpp
    machine_calibration.cpp
    job_pricing.cpp
    access_rules.cpp
    key_requests.cpp
    tomography_requests.cpp
    zap_handler.cpp
    storage_retry.cpp
  PUBLIC meniscus::bus meniscus::storage meniscus::runner meniscus::accuracy meniscus::scene
         meniscus::experiment meniscus::campaign meniscus::common CLI11::CLI11 spdlog::spdlog Threads::Threads
         meniscus::twin_store)
target_compile_definitions(meniscusd_requests PRIVATE MENISCUS_VERSION="${PROJECT_VERSION}")

# The dashboard's HTTP server (--http): cpp-httplib as Debian builds it (a shared library).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# Everything but main(), so that tests can link the pieces.
meniscus_add_library(meniscusd_core STATIC INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    api_server.cpp
    request_queue.cpp
    worker_pool.cpp
    shutdown_signal.cpp
    twin_comparator.cpp
    job_finisher.cpp
    job_messages.cpp
    job_folder.cpp
    worker_mode.cpp
    child_process.cpp
    slurm_commands.cpp
    slurm_executor.cpp
    slurm_calibration.cpp
    network_exposure.cpp
    database_lock.cpp
    resume_or_restart.cpp
    http/http_address.cpp
    http/event_log.cpp
    http/event_stream.cpp
    http/query_fields.cpp
    http/api_routes.cpp
    http/twin_figures.cpp
    http/dashboard_server.cpp
  PUBLIC meniscusd_requests meniscus::dashboard_assets nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HTTPLIB)

add_executable(meniscusd main.cpp)
target_link_libraries(meniscusd PRIVATE meniscusd_core meniscus_warnings)
install(TARGETS meniscusd RUNTIME DESTINATION bin)
