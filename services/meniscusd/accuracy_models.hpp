#pragma once
// The cost and error models on the daemon: PutAccuracyModel, ListAccuracyModels, QuoteScene, and
// the model a submit resolves an accuracy target with (the newest stored, else the shipped one,
// with the CPU costs of the machine's calibration in use: machine_calibration.hpp).
// Served on the api thread with a read connection of its own; saves go through the writer.
#include <cstdint>
#include <optional>
#include <string>

#include "machine_calibration.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

struct ActiveModel {
  v1::CostAndErrorModel model;      // with the calibration's CPU costs
  std::optional<std::uint64_t> id;  // nullopt: the shipped default
  std::string label;                // Job.accuracy_model: "model 3 (dry study)", "shipped default"
  std::optional<v1::CostCalibration> calibration;  // nullopt: the shipped coefficients
  std::string calibration_label;                   // Quote.calibration
};

class AccuracyModels {
 public:
  AccuracyModels(const std::string& db_path, storage::Writer& writer);

  // The calibration that prices quotes and submits (not owned); without one, the shipped
  // coefficients do. Set before the api starts.
  void set_calibration(const MachineCalibration* calibration) { calibration_ = calibration; }

  // The model a scene submitted now is resolved with.
  ActiveModel active();

  // False when the request is not one of these. Throws Refusal for a bad request.
  bool handle(const v1::Request& request, const std::string& client, v1::Reply& reply);

 private:
  v1::PutAccuracyModelReply put(const v1::PutAccuracyModel& put, const std::string& request_id,
                                const std::string& client);
  v1::ListAccuracyModelsReply list(const v1::ListAccuracyModels& list);
  v1::QuoteSceneReply quote(const v1::QuoteScene& quote);

  storage::Writer& writer_;
  storage::Database reader_;
  const MachineCalibration* calibration_ = nullptr;
};

// "model 3 (dry study)", or "model 3" without a name.
std::string model_label(const v1::StoredAccuracyModel& stored);

}  // namespace meniscus::daemon
