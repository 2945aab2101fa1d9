meniscus_add_test(NAME twin_tests LABEL unit REQUIRES meniscus::twin
  SOURCES
    comparator_test.cpp
    law_interpolation_test.cpp
    auto_scene_test.cpp
    report_data_test.cpp
    morphology_figures_test.cpp
  LIBS meniscus::twin meniscus::scene)
