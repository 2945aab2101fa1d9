#include "meniscus/bus/pipeline.hpp"

#include <array>
#include <zmq_addon.hpp>

namespace meniscus::bus {

Pipeline::Pipeline(ClientOptions options) : options_(std::move(options)), context_(1) {
  if (options_.client_name.empty()) options_.client_name = default_client_name();
}

void Pipeline::open_socket() {
  socket_.emplace(open_dealer(context_, options_));  // linger 0: a reset drops what was not taken
}

std::string Pipeline::send(v1::Request request) {
  if (request.request_id().empty()) request.set_request_id(new_request_id());
  if (request.client().empty()) request.set_client(options_.client_name);
  if (!socket_) open_socket();
  // As in Client::call: the DEALER queues the message until the daemon is there.
  zmq::send_multipart(*socket_, encode_request(request));
  in_flight_.insert(request.request_id());
  return request.request_id();
}

std::optional<v1::Reply> Pipeline::receive(std::chrono::milliseconds timeout) {
  if (!socket_) return std::nullopt;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    std::array<zmq::pollitem_t, 1> items{{{socket_->handle(), 0, ZMQ_POLLIN, 0}}};
    zmq::poll(items.data(), items.size(), std::max(left, std::chrono::milliseconds(0)));
    if ((items[0].revents & ZMQ_POLLIN) != 0) {
      Frames frames;
      if (zmq::recv_multipart(*socket_, std::back_inserter(frames))) {
        auto reply = decode_reply(frames);
        if (reply && in_flight_.erase(reply->request_id()) == 1) return reply;
      }
      continue;  // not ours: there may be time for the next one
    }
    if (left.count() <= 0) return std::nullopt;
  }
}

void Pipeline::reset() {
  socket_.reset();
  in_flight_.clear();
}

}  // namespace meniscus::bus
