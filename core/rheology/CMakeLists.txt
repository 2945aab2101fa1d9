# Rheometer conversions, steady-state statistics and constitutive fits (physics.md sections 1, 5-7).
# Shared by the engine, the daemon and the acquisition adapter: depends on nothing but common and Eigen.
meniscus_add_library(meniscus_rheology ALIAS meniscus::rheology INCLUDE include
  SOURCES
    src/annular_cell.cpp
    src/block_statistic.cpp
    src/cohesion.cpp
    src/control_numbers.cpp
    src/friction_fits.cpp
    src/least_squares.cpp
    src/rheometer_reading.cpp
    src/steady_state.cpp
    src/steady_window.cpp
    src/student_t.cpp
  PUBLIC meniscus::common Eigen3::Eigen)
