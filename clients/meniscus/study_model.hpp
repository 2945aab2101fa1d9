#pragma once
// The cost and error model that `meniscus study accuracy` fits from its rows (OUT/model.json).
#include <string>
#include <vector>

#include "meniscus/v1/accuracy.pb.h"
#include "study_row.hpp"

namespace meniscus::cli {

// Fitted from the rows that finished; terms the rows cannot resolve keep the shipped defaults,
// and with no finished row the model is the defaults. `scene` names the study's scene file in
// the model's source text.
v1::CostAndErrorModel fitted_model(const std::vector<StudyRow>& rows, const std::string& scene);

}  // namespace meniscus::cli
