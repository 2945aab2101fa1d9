meniscus_add_test(NAME morphology_tests LABEL unit
  SOURCES
    class_rule_test.cpp
    cluster_rule_test.cpp
    toroidal_bridge_test.cpp
    voxel_grid_test.cpp
    volume_files_test.cpp
    phantom_analysis_test.cpp
  LIBS meniscus::morphology meniscus::common)
