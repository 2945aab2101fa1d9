#pragma once
// The seed paper's Fig. 4 for the report: the frequency of each liquid morphology (bridge, trimer,
// pentamer, larger, ...) against shear strain, one figure per liquid content, with the
// tomography volumes as points at their strain and each simulation as a line over the steady
// window it averaged.
#include <span>
#include <string>
#include <vector>

#include "meniscus/twin/report_data.hpp"
#include "meniscus/v1/morphology.pb.h"

namespace meniscus::twin {

struct SimulatedMorphologyRun {
  std::string label;  // e.g. "job 7", in the series' names
  double liquid_content = 0;
  double from_strain = 0;  // the steady window the morphology is averaged over
  double to_strain = 0;
  v1::SimulatedMorphology morphology;
};

// The volume's nominal liquid content (its sidecar's), else the one measured on its voxels.
double liquid_content_of(const v1::TomographyMorphology& tomography);

// Volumes without a strain are left out (a point needs its x); liquid contents within
// `liquid_content_rel` of a group's smallest share its figure. Classes that no volume and no
// simulation ever holds are left out.
std::vector<FigureData> morphology_figures(std::span<const v1::TomographyMorphology> tomographies,
                                           std::span<const SimulatedMorphologyRun> simulations,
                                           double liquid_content_rel = 0.10);

}  // namespace meniscus::twin
