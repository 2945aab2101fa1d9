include(GoogleTest)

# meniscus_add_test(NAME name LABEL label SOURCES ... LIBS ... [TIMEOUT s])
# One executable per area; each gtest case becomes a ctest test with the given label.
# For development trees where another area is mid-edit: skip a test whose sources are missing
# instead of failing the configure. Off by default, so CI never silently runs fewer tests.
option(MENISCUS_SKIP_INCOMPLETE_TESTS "skip test executables with missing sources" OFF)

function(meniscus_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(MENISCUS_SKIP_INCOMPLETE_TESTS)
    foreach(source ${T_SOURCES})
      if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
        message(WARNING "skipping ${T_NAME}: ${source} is missing")
        return()
      endif()
    endforeach()
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock meniscus_warnings)
  target_compile_definitions(${T_NAME} PRIVATE
    MENISCUS_EXAMPLES_DIR="${MENISCUS_EXAMPLES_DIR}"
    MENISCUS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"  # the calling folder's data/
    MENISCUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area unit integration validation hard slurm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
