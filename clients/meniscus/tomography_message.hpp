#pragma once
// A tomography volume's analysed morphology as the bus stores it
// (meniscus.v1.TomographyMorphology).
#include <string>

#include "meniscus/morphology/tomography_analysis.hpp"
#include "meniscus/v1/morphology.pb.h"

namespace meniscus::cli {

// `name` and `material` label the sample (the name defaults to the file's stem).
v1::TomographyMorphology tomography_message(const morphology::TomographyMorphology& analysed,
                                            double voxel_size_m, const std::string& name,
                                            const std::string& material);

}  // namespace meniscus::cli
