#pragma once
// Touching beads form one connected solid region in a segmented volume; this splits it into beads
// for near-monodisperse spheres: one seed at each maximum of the distance to the non-solid phases
// (a sphere's centre), then a flood from the seeds down the distance (a marker watershed), so that
// two touching beads part at their neck.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "meniscus/morphology/phase_volume.hpp"

namespace meniscus::morphology {

struct BeadSeparationOptions {
  // A seed must be at least this fraction of the largest bead's radius deep in the solid.
  double min_seed_depth = 0.5;
  // Of two maxima closer than this fraction of the largest radius, the shallower is dropped (the
  // plateau of voxels round one centre, or a bump on a bead).
  double min_seed_spacing = 0.8;
};

struct Bead {
  Eigen::Vector3d centre_voxels;  // (x, y, z), a voxel's centre at (x + 0.5, ...)
  double radius_voxels = 0;
  std::size_t voxels = 0;
  bool cut = false;  // touches a face of the volume: its centre and radius come from its seed
};

struct BeadSeparation {
  std::vector<std::uint32_t> labels;  // 0: not a bead voxel; else 1 + index into beads
  std::vector<Bead> beads;
};

BeadSeparation separate_beads(const PhaseVolume& volume, const BeadSeparationOptions& options = {});

}  // namespace meniscus::morphology
