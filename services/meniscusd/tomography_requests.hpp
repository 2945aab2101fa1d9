#pragma once
// The liquid morphology of tomography volumes on the bus: PutTomography (a lab's analysed volume,
// `meniscus morphology VOLUME --store`) and ListTomographies (the report, the dashboard).
#include <string>

#include "access_rules.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

class TomographyRequests {
 public:
  TomographyRequests(const std::string& db_path, storage::Writer& writer);

  // False when the request is not one of these. Throws Refusal for a bad one.
  bool handle(const v1::Request& request, const Caller& caller, v1::Reply& reply);

 private:
  storage::Writer& writer_;
  storage::Database reader_;
};

}  // namespace meniscus::daemon
