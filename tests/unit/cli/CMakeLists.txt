if(NOT TARGET meniscus_cli_outbox)
  return()
endif()
meniscus_add_test(NAME cli_outbox_tests LABEL unit
  SOURCES outbox_test.cpp
  LIBS meniscus_cli_outbox)
