# The dashboard's HTTP server without a browser: endpoints (status codes, paging, filters, bad
# parameters), the event stream's resume, the address rule.
if(NOT TARGET meniscusd_core)
  return()
endif()
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
meniscus_add_test(NAME dashboard_unit_tests LABEL unit
  SOURCES endpoints_test.cpp event_stream_test.cpp http_address_test.cpp
  LIBS meniscusd_core meniscus::storage PkgConfig::HTTPLIB
  INCLUDE ${PROJECT_SOURCE_DIR}/services/meniscusd)
