# The twin: matching experiment steady states to simulations, interpolation with the fitted laws,
# comparisons with uncertainties, auto-simulation scenes and the data behind the report figures.
# Pure library: no daemon, no SQLite, no ZeroMQ (protobuf only for the Scene it builds).
meniscus_add_library(meniscus_twin ALIAS meniscus::twin INCLUDE include
  SOURCES
    src/steady_point.cpp
    src/law_interpolation.cpp
    src/comparator.cpp
    src/auto_scene.cpp
    src/report_data.cpp
    src/report_selection.cpp
    src/morphology_figures.cpp
  PUBLIC meniscus::rheology meniscus::proto meniscus::common
  PRIVATE fmt::fmt)

# Adapter from stored rows (core/storage) to the twin's points, for the daemon and the CLI.
if(TARGET meniscus::storage)
  meniscus_add_library(meniscus_twin_store ALIAS meniscus::twin_store
    SOURCES src/stored_points.cpp
    PUBLIC meniscus::twin meniscus::storage meniscus::experiment)
endif()
