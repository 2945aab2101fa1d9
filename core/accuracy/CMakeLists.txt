# What accuracy costs: the cost and error model, the choice of a configuration for an accuracy
# target (quotes), and accuracy studies. Depends on the scene planner only (never on the runner).
add_library(meniscus_accuracy STATIC
  src/model.cpp
  src/choose.cpp
  src/study.cpp
  src/calibration.cpp
)
add_library(meniscus::accuracy ALIAS meniscus_accuracy)
target_include_directories(meniscus_accuracy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meniscus_accuracy PUBLIC meniscus::proto meniscus::common
  PRIVATE meniscus::scene meniscus::dem spdlog::spdlog meniscus_warnings)
