include(GoogleTest)

# meniscus_add_test(NAME name LABEL label SOURCES ... LIBS ... [TIMEOUT s])
# One executable per area; each gtest case becomes a ctest test with the given label.
function(meniscus_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock meniscus_warnings)
  target_compile_definitions(${T_NAME} PRIVATE
    MENISCUS_EXAMPLES_DIR="${MENISCUS_EXAMPLES_DIR}"
    MENISCUS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MENISCUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area unit integration validation hard)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
