# How the project declares its targets. Each kind of declaration is written once here, so that a
# folder's CMakeLists.txt says only what is its own: sources, dependencies, labels, timeouts.
include_guard(GLOBAL)
include(GoogleTest)

# meniscus_add_subdirectories(): every child folder that has a CMakeLists.txt, in name order.
# A macro, so that the children see this folder's scope as they would with add_subdirectory.
macro(meniscus_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(child ${children})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endmacro()

# meniscus_add_library(target [STATIC | INTERFACE] [ALIAS name] [SOURCES file...]
#                      [INCLUDE dir...] [PRIVATE_INCLUDE dir...] [PUBLIC lib...] [PRIVATE lib...])
# Relative folders are the calling folder's. Every library asks its users for C++20; a compiled
# one is built with the project's warnings.
function(meniscus_add_library target)
  cmake_parse_arguments(L "STATIC;INTERFACE" "ALIAS" "SOURCES;INCLUDE;PRIVATE_INCLUDE;PUBLIC;PRIVATE"
    ${ARGN})
  if(L_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${L_INCLUDE})
    target_compile_features(${target} INTERFACE cxx_std_20)
  else()
    if(L_STATIC)
      add_library(${target} STATIC ${L_SOURCES})
    else()
      add_library(${target} ${L_SOURCES})
    endif()
    if(L_INCLUDE OR L_PRIVATE_INCLUDE)
      target_include_directories(${target} PUBLIC ${L_INCLUDE} PRIVATE ${L_PRIVATE_INCLUDE})
    endif()
    target_compile_features(${target} PUBLIC cxx_std_20)
    target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE} meniscus_warnings)
  endif()
  if(L_ALIAS)
    add_library(${L_ALIAS} ALIAS ${target})
  endif()
endfunction()

# meniscus_add_test(NAME name LABEL label SOURCES file... LIBS lib... [TIMEOUT s]
#                   [REQUIRES target...] [DEPENDS target...] [INCLUDE dir...]
#                   [DEFINITIONS definition...])
# One executable per area; each gtest case becomes a ctest test with the given label.
# REQUIRES: leave the test out of a tree without these targets. DEPENDS: targets the tests run
# (built first). INCLUDE, DEFINITIONS: private to the test executable.
# For development trees where another area is mid-edit: skip a test whose sources are missing
# instead of failing the configure. Off by default, so CI never silently runs fewer tests.
option(MENISCUS_SKIP_INCOMPLETE_TESTS "skip test executables with missing sources" OFF)

function(meniscus_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS;REQUIRES;DEPENDS;INCLUDE;DEFINITIONS"
    ${ARGN})
  foreach(required ${T_REQUIRES})
    if(NOT TARGET ${required})
      return()
    endif()
  endforeach()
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
    MENISCUS_BINARY_DIR="${PROJECT_BINARY_DIR}"
    ${T_DEFINITIONS})
  if(T_INCLUDE)
    target_include_directories(${T_NAME} PRIVATE ${T_INCLUDE})
  endif()
  if(T_DEPENDS)
    add_dependencies(${T_NAME} ${T_DEPENDS})
  endif()
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()
