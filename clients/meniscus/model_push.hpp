#pragma once
// Puts a cost and error model into meniscusd (PutAccuracyModel), shared by `meniscus model push`
// and `meniscus study accuracy --store-model`.
#include <string>
#include <vector>

#include "meniscus/bus/client.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::cli {

struct ModelToPush {
  v1::CostAndErrorModel model;
  std::string name;
  std::string origin;                  // the file or the study folder
  std::vector<std::string> fitted_on;  // the scenes it was fitted on
};

// Throws bus::RequestError when the daemon refuses it (the field named), bus::BusError when it
// does not answer.
v1::PutAccuracyModelReply push_model(bus::Client& client, const ModelToPush& model);

// One line for stderr: "model 3 (dry study) stored in meniscusd: it now resolves ...".
std::string pushed_text(const v1::PutAccuracyModelReply& reply);

}  // namespace meniscus::cli
