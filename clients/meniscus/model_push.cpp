#include "model_push.hpp"

#include "client_common.hpp"

namespace meniscus::cli {

v1::PutAccuracyModelReply push_model(bus::Client& client, const ModelToPush& model) {
  v1::Request request;
  v1::PutAccuracyModel& put = *request.mutable_put_accuracy_model();
  *put.mutable_model() = model.model;
  put.set_name(model.name);
  put.set_origin(model.origin);
  for (const auto& scene : model.fitted_on) put.add_fitted_on(scene);
  // call() keeps one request_id over its attempts: a resend after a lost reply stores it once.
  const v1::Reply reply = call_daemon(client, std::move(request));
  if (!reply.has_put_accuracy_model())
    throw bus::BusError("unexpected reply to PutAccuracyModel from " + client.options().endpoint);
  return reply.put_accuracy_model();
}

std::string pushed_text(const v1::PutAccuracyModelReply& reply) {
  const v1::StoredAccuracyModel& m = reply.model();
  std::string text = "model " + std::to_string(m.id());
  if (!m.name().empty()) text += " (" + m.name() + ")";
  text += reply.duplicate() ? " was already stored in meniscusd" : " stored in meniscusd";
  text += m.active() ? ": accuracy-targeted scenes submitted from now on are resolved with it"
                     : ": a newer model is the active one";
  return text;
}

}  // namespace meniscus::cli
