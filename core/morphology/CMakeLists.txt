# Liquid morphology (issue 17): the class rule shared by the simulation and the tomography, the
# simulation's cluster rule, readers of segmented volumes (raw + JSON sidecar, TIFF stacks through
# libtiff), their analysis and the phantoms that test it. Depends on core/common only, plus
# libtiff, nlohmann-json (the sidecar), Eigen and fmt.
meniscus_add_library(meniscus_morphology STATIC ALIAS meniscus::morphology INCLUDE include
  SOURCES
    src/class_rule.cpp
    src/class_table.cpp
    src/disjoint_sets.cpp
    src/cluster_rule.cpp
    src/toroidal_bridge.cpp
    src/phase_volume.cpp
    src/phase_labels.cpp
    src/sidecar.cpp
    src/tiff_stack.cpp
    src/volume_files.cpp
    src/voxel_grid.cpp
    src/bead_separation.cpp
    src/tomography_analysis.cpp
    src/phantom.cpp
    src/phantom_packing.cpp
    src/morphology_json.cpp
  PUBLIC meniscus::common Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE TIFF::TIFF fmt::fmt)

# The phantom tool: a test volume with a known morphology, its sidecar and its truth.
add_executable(meniscus_phantom tool/phantom_main.cpp)
target_link_libraries(meniscus_phantom PRIVATE meniscus::morphology CLI11::CLI11 fmt::fmt meniscus_warnings)
