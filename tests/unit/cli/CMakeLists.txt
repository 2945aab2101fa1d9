meniscus_add_test(NAME cli_outbox_tests LABEL unit REQUIRES meniscus_cli_outbox
  SOURCES outbox_test.cpp
  LIBS meniscus_cli_outbox)
