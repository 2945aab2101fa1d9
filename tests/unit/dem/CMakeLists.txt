# DEM engine unit tests: analytic contact mechanics, conservation laws, neighbour search,
# determinism, checkpoints, scene validation and the capillary laws (issues 2 and 3).
meniscus_add_test(NAME dem_tests LABEL unit
  SOURCES
    hertz_collision_test.cpp
    sliding_test.cpp
    energy_test.cpp
    neighbor_list_test.cpp
    run_reproducibility_test.cpp
    engine_checkpoint_test.cpp
    scene_validation_test.cpp
    capillary_test.cpp
    measurement_test.cpp
    work_split_test.cpp
    contact_batch_test.cpp
    pair_screen_test.cpp
    series_record_test.cpp
  LIBS meniscus::dem meniscus::scene meniscus::runner
  TIMEOUT 300
  # White-box tests of the pair law include the engine's private headers.
  INCLUDE ${PROJECT_SOURCE_DIR}/core/dem/src
  # MENISCUS_TEST_DATA_DIR is the calling folder's data/: name ours.
  DEFINITIONS DEM_TEST_SCENES_DIR="${PROJECT_SOURCE_DIR}/tests/data/scenes")
# Compiled as the engine is (core/dem/CMakeLists.txt): without contraction, so
# that bit-for-bit comparisons of two evaluators compare the evaluators.
target_link_libraries(dem_tests PRIVATE meniscus_dem_floating_point)
if(TARGET meniscus)
  # The scene-validation test checks the CLI's exit code.
  add_dependencies(dem_tests meniscus)
  target_compile_definitions(dem_tests PRIVATE MENISCUS_CLI_PATH="$<TARGET_FILE:meniscus>")
endif()

# Issue 18: no file in core/dem over 400 lines.
add_test(NAME dem_file_lengths
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/core/dem -DMAX_LINES=400
          -P ${CMAKE_CURRENT_SOURCE_DIR}/file_length_check.cmake)
set_tests_properties(dem_file_lengths PROPERTIES LABELS unit)
