#pragma once
// The morphology of a segmented tomography volume: beads separated, liquid bodies labelled in 3D,
// each classed by the beads it touches and the bead-bead contacts it wets (class_rule.hpp), with
// the measured liquid content and what makes the numbers doubtful.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/morphology/bead_separation.hpp"
#include "meniscus/morphology/class_table.hpp"
#include "meniscus/morphology/phase_volume.hpp"
#include "meniscus/morphology/voxel_grid.hpp"

namespace meniscus::morphology {

struct AnalysisOptions {
  // A pendular ring a voxel or two thick is drawn by voxels that often touch only by an edge or
  // a corner: with faces alone, one bridge falls apart into pieces at 10 voxels per diameter.
  // The price: two bodies less than a voxel apart count as one.
  Connectivity liquid_connectivity = Connectivity::neighbours;
  // Liquid bodies of fewer voxels are segmentation specks: counted in a warning, left out.
  std::size_t min_body_voxels = 4;
  // Two beads a body touches form a wetted contact when the gap between their surfaces is below
  // this fraction of the mean bead diameter (and never below 1.5 voxels, the resolution).
  double contact_gap_fraction = 0.1;
  // Fewer voxels per bead diameter than this gets a warning.
  double min_voxels_per_diameter = 10;
  BeadSeparationOptions beads;
};

struct MeasuredBody {
  std::size_t voxels = 0;
  double volume_m3 = 0;
  std::vector<std::size_t> beads;  // indices into the separation's beads, ascending
  std::size_t contacts = 0;
  std::optional<MorphologyClass> morphology;
  bool touches_face = false;
};

struct TomographyMorphology {
  std::string source;
  VolumeMetadata metadata;
  std::size_t beads = 0;       // bead centres in the region of interest
  double mean_diameter_m = 0;  // of the beads not cut by a face
  double voxels_per_diameter = 0;
  double liquid_content = 0;         // liquid / bead volume in the region (physics.md: epsilon)
  ClassTable table;                  // bodies whose centroid lies in the region
  std::vector<MeasuredBody> bodies;  // the same bodies, in label order
  std::size_t specks = 0;            // bodies under min_body_voxels, left out
  std::vector<std::string> warnings;
  BeadSeparation separation;  // kept for tests and figures
};

TomographyMorphology analyse_volume(const PhaseVolume& volume, const AnalysisOptions& options = {});

}  // namespace meniscus::morphology
