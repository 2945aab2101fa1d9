# Runs a scene from start to summary; shared by `meniscus run` and the daemon's workers. Also the
# cost calibration benchmark, which runs scenes. libsodium checksums the checkpoints.
meniscus_add_library(meniscus_runner STATIC ALIAS meniscus::runner INCLUDE include PRIVATE_INCLUDE src
  SOURCES src/runner.cpp src/run_state.cpp src/output.cpp src/series.cpp src/calibrate.cpp
    src/morphology_sampler.cpp
  PUBLIC meniscus::proto meniscus::common
  PRIVATE meniscus::accuracy meniscus::scene meniscus::dem meniscus::rheology meniscus::morphology
          spdlog::spdlog
          PkgConfig::SODIUM)
target_compile_definitions(meniscus_runner PRIVATE MENISCUS_ENGINE_VERSION="${MENISCUS_ENGINE_VERSION}")
