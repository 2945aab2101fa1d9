# The vocabulary shared by every library: constants, error types, and the file formats every
# output uses (CSV records, whole-file atomic writes). Standard library only, so that core/dem
# may depend on it.
add_library(meniscus_common STATIC
  src/csv_writer.cpp
  src/atomic_file.cpp
)
add_library(meniscus::common ALIAS meniscus_common)
target_include_directories(meniscus_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(meniscus_common PUBLIC cxx_std_20)
target_link_libraries(meniscus_common PRIVATE meniscus_warnings)
