meniscus_add_test(NAME cli_outbox_tests LABEL unit REQUIRES meniscus_cli_outbox
  SOURCES outbox_test.cpp
  LIBS meniscus_cli_outbox)

meniscus_add_test(NAME cli_campaign_report_tests LABEL unit REQUIRES meniscus_cli_figures
  SOURCES campaign_report_files_test.cpp
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/../campaign
  LIBS meniscus_cli_figures meniscus::common)
