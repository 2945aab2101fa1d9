# Rheometer conversions, steady-state statistics and constitutive fits (physics.md sections 1, 5-7).
# Shared by the engine, the daemon and the acquisition adapter: depends on nothing but common and Eigen.
add_library(meniscus_rheology
  src/annular_cell.cpp
  src/block_statistic.cpp
  src/cohesion.cpp
  src/control_numbers.cpp
  src/friction_fits.cpp
  src/least_squares.cpp
  src/rheometer_reading.cpp
  src/steady_state.cpp
  src/steady_window.cpp
  src/student_t.cpp)
add_library(meniscus::rheology ALIAS meniscus_rheology)
target_include_directories(meniscus_rheology PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meniscus_rheology
  PUBLIC meniscus::common Eigen3::Eigen
  PRIVATE meniscus_warnings)
target_compile_features(meniscus_rheology PUBLIC cxx_std_20)
