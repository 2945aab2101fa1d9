meniscus_add_test(NAME campaign_tests LABEL unit
  SOURCES grid_test.cpp scene_key_test.cpp campaign_quote_test.cpp cohesion_fit_test.cpp
          campaign_status_test.cpp campaign_report_test.cpp
  LIBS meniscus::campaign meniscus::twin meniscus::accuracy meniscus::scene meniscus::common)
