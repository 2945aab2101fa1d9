if(NOT TARGET meniscus::runner)
  return()  # the runner library is not in this tree yet
endif()
# The acquisition client's outbox, a library of its own so that it is testable alone.
meniscus_add_library(meniscus_cli_outbox STATIC INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES outbox.cpp
  PUBLIC meniscus::proto
  PRIVATE meniscus::common meniscus::experiment)

# The report files: figures through gnuplot with the CSV behind each, for `report`, `study
# accuracy` and `campaign report`; a library of its own so that the writing is testable alone.
meniscus_add_library(meniscus_cli_figures STATIC INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES gnuplot.cpp report_writer.cpp campaign_report_files.cpp
  PUBLIC meniscus::twin meniscus::campaign meniscus::proto
  PRIVATE meniscus::common fmt::fmt)

add_executable(meniscus
  main.cpp
  cmd_run.cpp
  progress_bar.cpp
  cmd_submit.cpp
  cmd_watch.cpp
  cmd_jobs.cpp
  cmd_result.cpp
  cmd_cancel.cpp
  client_common.cpp
  client_watch.cpp
  cmd_inspect.cpp
  export_input.cpp
  cmd_acquire.cpp
  sample_maker.cpp
  sample_sender.cpp
  pacer.cpp
  cmd_runs.cpp
  cmd_steady.cpp
)
target_link_libraries(meniscus PRIVATE meniscus::runner meniscus::accuracy meniscus::scene CLI11::CLI11 spdlog::spdlog meniscus_warnings)
target_link_libraries(meniscus PRIVATE meniscus::bus)
target_link_libraries(meniscus PRIVATE meniscus::experiment meniscus_cli_outbox)
# The twin's commands: report (and compare).
target_sources(meniscus PRIVATE cmd_report.cpp cmd_compare.cpp)
target_link_libraries(meniscus PRIVATE meniscus::twin_store meniscus_cli_figures)
# Accuracy studies (`study accuracy`): runs locally with the runner, logic in meniscus::accuracy.
target_sources(meniscus PRIVATE cmd_study.cpp study_row.cpp study_runs.cpp study_table.cpp
  study_figures.cpp study_model.cpp)
# Cost and error models in the daemon (`model push`, `model list`; study --store-model).
target_sources(meniscus PRIVATE cmd_model.cpp model_push.cpp)
# Scenes by the project's rules (`scene auto`: the twin's auto-simulation scene for a state).
target_sources(meniscus PRIVATE cmd_scene.cpp)
# Campaigns (`campaign submit|status|list|cancel|report`): grid, quotes, order and the report's
# numbers in meniscus::campaign. nlohmann-json writes the status JSON with the grid's axes in grid
# order (a protobuf Struct is a map and prints in no fixed order).
target_sources(meniscus PRIVATE cmd_campaign.cpp campaign_queries.cpp campaign_view.cpp
  cmd_campaign_report.cpp)
target_link_libraries(meniscus PRIVATE meniscus::campaign nlohmann_json::nlohmann_json)
# This machine's cost calibration (`calibrate`): the benchmark in meniscus::runner, the cache in
# meniscus::accuracy.
target_sources(meniscus PRIVATE cmd_calibrate.cpp)
# Access: CURVE keys (`keys new|allow|revoke|list|whoami`; --db works on the file) and a queued
# job's priority.
target_sources(meniscus PRIVATE cmd_keys.cpp cmd_priority.cpp)
target_link_libraries(meniscus PRIVATE meniscus::storage)
# Tomography volumes (`morphology`): readers and analysis in meniscus::morphology.
target_sources(meniscus PRIVATE cmd_morphology.cpp tomography_message.cpp)
target_link_libraries(meniscus PRIVATE meniscus::morphology)
