#include "accuracy_models.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/calibration_cache.hpp"
#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/storage/accuracy_model_store.hpp"
#include "refusal.hpp"

namespace meniscus::daemon {
namespace {

constexpr std::uint32_t kDefaultLimit = 100;
constexpr std::uint32_t kMaxLimit = 10000;
// Names and paths; control characters would break the one-per-line storage of fitted_on.
constexpr std::size_t kMaxTextLength = 1000;
constexpr int kMaxFittedOn = 64;

}  // namespace

std::string model_label(const v1::StoredAccuracyModel& stored) {
  std::string label = "model " + std::to_string(stored.id());
  if (!stored.name().empty()) label += " (" + stored.name() + ")";
  return label;
}

AccuracyModels::AccuracyModels(const std::string& db_path, storage::Writer& writer)
    : writer_(writer), reader_(storage::Database::open(db_path)) {}

ActiveModel AccuracyModels::active() {
  ActiveModel active;
  if (auto stored = storage::AccuracyModelStore(reader_).active()) {
    active.model = std::move(*stored->mutable_model());
    active.id = stored->id();
    active.label = model_label(*stored);
  } else {
    active.model = accuracy::default_model();
    active.label = "shipped default";
  }
  CalibrationInUse in_use{std::nullopt, accuracy::kShippedCoefficients};
  if (calibration_ != nullptr) in_use = calibration_->in_use();
  if (in_use.calibration) active.model = accuracy::calibrated(active.model, *in_use.calibration);
  active.calibration = std::move(in_use.calibration);
  active.calibration_label = std::move(in_use.label);
  return active;
}

bool AccuracyModels::handle(const v1::Request& request, const std::string& client,
                            v1::Reply& reply) {
  switch (request.body_case()) {
    case v1::Request::kPutAccuracyModel:
      *reply.mutable_put_accuracy_model() =
          put(request.put_accuracy_model(), request.request_id(), client);
      return true;
    case v1::Request::kListAccuracyModels:
      *reply.mutable_list_accuracy_models() = list(request.list_accuracy_models());
      return true;
    case v1::Request::kQuoteScene:
      *reply.mutable_quote_scene() = quote(request.quote_scene());
      return true;
    default:
      return false;
  }
}

v1::PutAccuracyModelReply AccuracyModels::put(const v1::PutAccuracyModel& put,
                                              const std::string& request_id,
                                              const std::string& client) {
  if (!put.has_model())
    throw Refusal(v1::Error::INVALID_ARGUMENT, "a PutAccuracyModel needs a model", "model");
  if (const auto problem = accuracy::check_model(put.model())) {
    const std::string field = "model." + problem->field;
    throw Refusal(v1::Error::INVALID_ARGUMENT, field + " " + problem->message, field);
  }
  check_text(request_id, kMaxTextLength, "request_id");
  check_text(put.name(), kMaxTextLength, "name");
  check_text(put.origin(), kMaxTextLength, "origin");
  if (put.fitted_on_size() > kMaxFittedOn)
    throw Refusal(v1::Error::INVALID_ARGUMENT,
                  "at most " + std::to_string(kMaxFittedOn) + " fitted_on entries", "fitted_on");
  storage::NewAccuracyModel row;
  row.request_id = request_id;
  row.client = client;
  row.name = put.name();
  row.origin = put.origin();
  for (const auto& scene : put.fitted_on()) {
    check_text(scene, kMaxTextLength, "fitted_on");
    row.fitted_on.push_back(scene);
  }
  row.model = put.model();
  const storage::SavedAccuracyModel saved =
      writer_.run([&](storage::Database& db) { return storage::AccuracyModelStore(db).save(row); });
  if (!saved.duplicate)
    spdlog::info("{} stored by {} (from {}): accuracy-targeted scenes are resolved with it",
                 model_label(saved.stored), client, row.origin.empty() ? "?" : row.origin);
  v1::PutAccuracyModelReply reply;
  *reply.mutable_model() = saved.stored;
  reply.set_duplicate(saved.duplicate);
  return reply;
}

v1::ListAccuracyModelsReply AccuracyModels::list(const v1::ListAccuracyModels& list) {
  const std::uint32_t limit = list.limit() == 0 ? kDefaultLimit : std::min(list.limit(), kMaxLimit);
  v1::ListAccuracyModelsReply reply;
  for (auto& stored : storage::AccuracyModelStore(reader_).list(limit))
    *reply.add_models() = std::move(stored);
  *reply.mutable_shipped_default() = accuracy::default_model();
  return reply;
}

v1::QuoteSceneReply AccuracyModels::quote(const v1::QuoteScene& quote) {
  const ActiveModel model = active();
  v1::QuoteSceneReply reply;
  try {
    *reply.mutable_quote() = accuracy::quote_scene(quote.scene(), model.model);
    reply.mutable_quote()->set_calibration(model.calibration_label);
  } catch (const InputError& e) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, e.what(), e.field());
  }
  reply.set_accuracy_model_id(model.id.value_or(0));
  reply.set_accuracy_model(model.label);
  return reply;
}

}  // namespace meniscus::daemon
