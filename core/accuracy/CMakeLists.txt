# What accuracy costs: the cost and error model, the choice of a configuration for an accuracy
# target (quotes), per-machine cost calibration, and accuracy studies. Depends on the scene
# planner only (never on the runner).
meniscus_add_library(meniscus_accuracy STATIC ALIAS meniscus::accuracy INCLUDE include
  SOURCES src/model.cpp src/choose.cpp src/study.cpp src/calibration.cpp
  src/calibration_cache.cpp
  PUBLIC meniscus::proto meniscus::common
  PRIVATE meniscus::scene meniscus::dem spdlog::spdlog)
