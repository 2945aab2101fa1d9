#pragma once
// Counts, frequencies and liquid volumes per class of a set of liquid bodies: the record that the
// simulation's clusters and a tomography volume's liquid bodies both report.
#include <cstddef>
#include <span>
#include <vector>

#include "meniscus/morphology/class_rule.hpp"

namespace meniscus::morphology {

// One liquid body: a cluster of bridges, or a connected body of liquid voxels.
struct LiquidBody {
  std::size_t grains = 0;   // grains it wets
  std::size_t bridges = 0;  // grain-grain contacts (bridges) it holds
  double volume_m3 = 0;
};

struct ClassRow {
  MorphologyClass morphology = MorphologyClass::bridge;
  // The class's grains and bridges; for `larger` and `irregular` the mean over its bodies (0 when
  // it has none).
  double beads = 0;
  double contacts = 0;
  std::size_t count = 0;
  double frequency = 0;  // count / bodies that are a morphology (unattached ones left out)
  double volume_m3 = 0;  // the liquid of all the class's bodies
  double per_bead = 0;   // count / grains in the sample (the paper's "per bead")
};

struct ClassTable {
  std::vector<ClassRow> rows;    // one per class, in kMorphologyClasses order, empty ones included
  std::size_t morphologies = 0;  // bodies with a class
  std::size_t unattached = 0;    // bodies without one (a drop on one grain, a speck)
  double unattached_volume_m3 = 0;
  double liquid_volume_m3 = 0;  // all bodies
  // Liquid in bodies other than single bridges over all liquid: where the binary bridge model
  // stops describing the liquid (0 when there is no liquid).
  double merged_liquid_fraction = 0;
};

ClassTable tabulate(std::span<const LiquidBody> bodies, std::size_t grains_in_sample);

}  // namespace meniscus::morphology
