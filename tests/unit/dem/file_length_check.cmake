# Fails when a source file of core/dem is longer than MAX_LINES lines: the engine's parts stay
# small enough to read in one sitting (each file has one job, core/dem/README.md).
# Usage: cmake -DROOT=<core/dem> -DMAX_LINES=400 -P file_length_check.cmake
file(GLOB_RECURSE sources LIST_DIRECTORIES false "${ROOT}/*.hpp" "${ROOT}/*.cpp")
set(too_long "")
foreach(source IN LISTS sources)
  # Newlines counted (file(STRINGS) would drop the empty lines).
  file(READ "${source}" text)
  string(REGEX MATCHALL "\n" newlines "${text}")
  list(LENGTH newlines count)
  if(count GREATER MAX_LINES)
    file(RELATIVE_PATH name "${ROOT}" "${source}")
    list(APPEND too_long "${name} (${count} lines)")
  endif()
endforeach()
list(LENGTH sources checked)
if(checked EQUAL 0)
  message(FATAL_ERROR "no sources found under ${ROOT}")
endif()
if(too_long)
  list(JOIN too_long ", " listed)
  message(FATAL_ERROR "core/dem files over ${MAX_LINES} lines: ${listed}")
endif()
message(STATUS "${checked} core/dem sources, none over ${MAX_LINES} lines")
