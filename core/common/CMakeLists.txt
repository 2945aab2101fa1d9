# Small header-only vocabulary shared by every library: constants, error types, and the formulas
# of the control numbers and the bridge (core/dem may depend on nothing else).
add_library(meniscus_common INTERFACE)
add_library(meniscus::common ALIAS meniscus_common)
target_include_directories(meniscus_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(meniscus_common INTERFACE cxx_std_20)
