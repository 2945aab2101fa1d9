#pragma once
// Test volumes with a known answer: a packing of spheres with pendular bridges (the toroidal
// meniscus of a given volume) and merged clusters, rasterised at a chosen voxel size with partial
// volumes, blurred, given noise and segmented again, as a tomography pipeline would see it.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "meniscus/morphology/class_table.hpp"
#include "meniscus/morphology/cluster_rule.hpp"
#include "meniscus/morphology/phase_volume.hpp"

namespace meniscus::morphology {

struct PhantomSphere {
  Eigen::Vector3d centre_m;
  double radius_m = 0;
};

struct PhantomBridge {
  std::size_t grain_i = 0;
  std::size_t grain_j = 0;
  double volume_m3 = 0;
};

struct PhantomPacking {
  Eigen::Vector3d box_m{0, 0, 0};  // the volume spans [0, box) on each axis
  double contact_angle = 0;        // rad
  std::vector<PhantomSphere> spheres;
  std::vector<PhantomBridge> bridges;
};

struct PhantomImaging {
  double voxel_size_m = 0;
  int supersampling = 4;     // points per voxel edge for the partial volumes
  double blur_voxels = 0.3;  // Gaussian sigma of the scanner's blur
  double noise = 0.05;       // standard deviation added to each phase's fraction
  std::uint64_t seed = 1;
};

struct Phantom {
  PhaseVolume volume;                 // segmented: bead past half, else liquid or air
  std::vector<BridgeRecord> bridges;  // the packing's bridges with their half-filling angles
  ClassTable truth;                   // the cluster rule on those bridges
  double liquid_content = 0;          // liquid / bead volume from the partial volumes, before blur
};

// The bridges of a packing as the cluster rule takes them: direction, half-filling angles from
// the toroidal meniscus of each bridge's volume at its gap.
std::vector<BridgeRecord> bridge_records(const PhantomPacking& packing);

// Rasterises the packing. Where two bridges on a grain merge by the cluster rule, a band of
// liquid (0.3 d thick, half as wide as the smaller cap) joins their caps along the grain, so that
// the merged cluster is one body in the image as it is one in the rule.
Phantom make_phantom(const PhantomPacking& packing, const PhantomImaging& imaging);

// The motifs a generated packing is made of: one liquid body each, of a known class.
enum class PhantomMotif {
  bridge,         // 2 grains, one bridge
  split_pair,     // 3 grains in a line, two bridges whose caps stay apart on the middle grain
  open_trimer,    // the same L, the bridges merged on the corner
  trimer,         // a triangle of touching grains, three merged bridges
  open_tetramer,  // a chain of 4 bent at right angles
  tetramer,       // a square ring of 4
  pentamer,       // two triangles sharing a side
  heptamer,       // three triangles in a strip: 5 grains, 7 bridges (class larger)
};

// Motifs of equal grains of `diameter_m`, laid on a grid with `spacing` diameters between their
// bounding boxes, in a box with a margin round them.
PhantomPacking motif_packing(double diameter_m, const std::vector<PhantomMotif>& motifs,
                             double spacing = 1.0);

// A packing from JSON: {"box_m": [x, y, z], "contact_angle_rad": 0, "spheres": [[x, y, z, r],
// ...], "bridges": [[i, j, volume_m3], ...]}; InputError names the file and the field.
PhantomPacking read_packing(const std::filesystem::path& path);

}  // namespace meniscus::morphology
