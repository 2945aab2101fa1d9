# libFuzzer targets of every reader of outside bytes (docs/fuzzing.md): the rheometer formats and
# the column mapping, scenes, accuracy models, the bus framing and the daemon's request handler.
# Built only with MENISCUS_FUZZ (deploy/build-fuzz.sh); the target `fuzz_targets` builds them all
# and only the libraries they link.
add_custom_target(fuzz_targets)

set(MENISCUS_FUZZ_SECONDS 5 CACHE STRING "seconds of each fuzz target's short run (ctest -L fuzz)")

# Symbolized stack traces in crash reports.
find_program(MENISCUS_LLVM_SYMBOLIZER NAMES llvm-symbolizer-14 llvm-symbolizer
  PATHS /usr/lib/llvm-14/bin)
set(fuzz_environment UBSAN_OPTIONS=print_stacktrace=1)
if(MENISCUS_LLVM_SYMBOLIZER)
  list(APPEND fuzz_environment ASAN_SYMBOLIZER_PATH=${MENISCUS_LLVM_SYMBOLIZER})
endif()

# What every target shares: quiet logs (LLVMFuzzerInitialize) and the report of a broken promise.
# An object library, so that LLVMFuzzerInitialize is linked even though no target calls it.
add_library(meniscus_fuzz_support OBJECT fuzz_support.cpp)
target_include_directories(meniscus_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meniscus_fuzz_support PUBLIC spdlog::spdlog protobuf::libprotobuf
  PRIVATE meniscus_warnings)

# meniscus_add_fuzz_target(NAME name SOURCES file... LIBS lib... [DICT file] [DEFINITIONS def...])
# The executable fuzz_<name> and its short run, a ctest test of label `fuzz`: MENISCUS_FUZZ_SECONDS
# of fuzzing from the committed seeds corpus/<name> with the dictionary dict/<DICT>. Inputs it
# finds go to the build tree's fuzz-corpus/<name> (emptied before each short run by the fixture
# fuzz_fresh_corpus), never into the committed seeds; a crashing input to fuzz-artifacts/. Each target is a line of the build tree's fuzz-targets.tsv (name,
# executable, corpus, seeds, environment, options): deploy/run-fuzz.sh, the long run, reads it
# and so runs with the same options.
function(meniscus_add_fuzz_target)
  cmake_parse_arguments(F "" "NAME;DICT" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  set(target fuzz_${F_NAME})
  add_executable(${target} ${F_SOURCES})
  target_link_libraries(${target} PRIVATE ${F_LIBS} meniscus_fuzz_support meniscus_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE
    MENISCUS_EXAMPLES_DIR="${MENISCUS_EXAMPLES_DIR}" ${F_DEFINITIONS})
  add_dependencies(fuzz_targets ${target})

  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_NAME})
  set(found ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/${F_NAME})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/fuzz-artifacts)
  file(MAKE_DIRECTORY ${found} ${artifacts})
  set(options -timeout=25 -rss_limit_mb=2048 -print_final_stats=1
      -artifact_prefix=${artifacts}/${F_NAME}-)
  if(F_DICT)
    list(APPEND options -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${F_DICT})
  endif()
  add_test(NAME ${target}
    COMMAND ${target} -max_total_time=${MENISCUS_FUZZ_SECONDS} ${options} ${found} ${seeds})
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 300
    ENVIRONMENT "${fuzz_environment}" FIXTURES_REQUIRED fuzz_fresh_corpus)
  set_property(GLOBAL APPEND PROPERTY MENISCUS_FUZZ_CORPUS_FOLDERS ${found})
  list(JOIN options " " option_text)
  list(JOIN fuzz_environment " " environment_text)
  set_property(GLOBAL APPEND_STRING PROPERTY MENISCUS_FUZZ_TARGET_LINES
    "${F_NAME}\t$<TARGET_FILE:${target}>\t${found}\t${seeds}\t${environment_text}\t${option_text}\n")
endfunction()

# The rheometer exports: one target per format reader (the format given, as `--format` does) and
# one for auto-detection, all from one source; the generic CSV reader with its column mapping.
# Each also checks the follower against the whole-file parse.
add_library(meniscus_fuzz_export STATIC export_target.cpp)
target_link_libraries(meniscus_fuzz_export PUBLIC meniscus::acquisition meniscus_fuzz_support
  PRIVATE meniscus_warnings)
foreach(format rheocompass rheoplus rspace trios auto_detect)
  meniscus_add_fuzz_target(NAME ${format} SOURCES fuzz_export_format.cpp
    LIBS meniscus_fuzz_export DICT rheometer.dict DEFINITIONS MENISCUS_FUZZ_FORMAT=${format})
endforeach()
meniscus_add_fuzz_target(NAME generic_csv SOURCES fuzz_generic_csv.cpp
  LIBS meniscus_fuzz_export DICT rheometer.dict)

meniscus_add_fuzz_target(NAME scene SOURCES fuzz_scene.cpp LIBS meniscus::scene DICT scene.dict)
meniscus_add_fuzz_target(NAME accuracy_model SOURCES fuzz_accuracy_model.cpp
  LIBS meniscus::accuracy meniscus::scene DICT accuracy_model.dict)
meniscus_add_fuzz_target(NAME bus_framing SOURCES fuzz_bus_framing.cpp LIBS meniscus::bus)
meniscus_add_fuzz_target(NAME request_handler SOURCES fuzz_request_handler.cpp
  LIBS meniscusd_requests)

get_property(corpus_folders GLOBAL PROPERTY MENISCUS_FUZZ_CORPUS_FOLDERS)
list(JOIN corpus_folders "," corpus_folders)  # a ';' would split the argument
add_test(NAME fuzz_fresh_corpus COMMAND ${CMAKE_COMMAND} -DFOLDERS=${corpus_folders}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/fresh_corpus.cmake)
set_tests_properties(fuzz_fresh_corpus PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_fresh_corpus)

get_property(target_lines GLOBAL PROPERTY MENISCUS_FUZZ_TARGET_LINES)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/fuzz-targets.tsv CONTENT "${target_lines}")
