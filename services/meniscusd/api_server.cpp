#include "api_server.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <zmq_addon.hpp>

#include "meniscus/bus/framing.hpp"
#include "zap_handler.hpp"

namespace meniscus::daemon {
namespace {

constexpr std::chrono::milliseconds kStopCheckInterval{100};
// Replies a connection may leave unread: a client that sends and never reads costs the daemon at
// most this many replies (libzmq drops the rest for that peer), not its memory.
constexpr int kMaxOutstandingReplies = 100;
// Requests read ahead per connection; beyond them TCP holds the sender back. With frames up to
// bus::kMaxMessageBytes this bounds what one connection can make the daemon hold (128 MiB).
constexpr int kMaxQueuedRequests = 8;
// Requests taken off the socket before they are served, so that acquisition requests can go
// first (request_queue.hpp): bounded in count and in bytes (one connection's read-ahead).
constexpr std::size_t kMaxPendingRequests = 512;
constexpr auto kMaxPendingBytes = static_cast<std::size_t>(kMaxQueuedRequests * bus::kMaxMessageBytes);

std::string frame_property(zmq::message_t& frame, const char* property, const char* otherwise) {
  try {
    return frame.gets(property);
  } catch (const zmq::error_t&) {
    return otherwise;  // Peer-Address: not a TCP peer; User-Id: no CURVE
  }
}

}  // namespace

ApiServer::ApiServer(zmq::context_t& context, const std::string& endpoint, RequestHandler& handler,
                     const std::optional<bus::CurveKeyPair>& curve)
    : socket_(context, zmq::socket_type::router),
      handler_(handler),
      pending_(kMaxPendingRequests, kMaxPendingBytes) {
  socket_.set(zmq::sockopt::linger, 0);
  // Oversized messages cost the sender its connection, not the daemon its memory.
  socket_.set(zmq::sockopt::maxmsgsize, bus::kMaxMessageBytes);
  socket_.set(zmq::sockopt::sndhwm, kMaxOutstandingReplies);
  socket_.set(zmq::sockopt::rcvhwm, kMaxQueuedRequests);
  if (curve) bus::set_server_curve(socket_, *curve, kZapDomain);
  socket_.bind(endpoint);
}

ApiServer::~ApiServer() {
  stop();
}

void ApiServer::start() {
  thread_ = std::thread([this] { loop(); });
}

void ApiServer::stop() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

void ApiServer::loop() {
  while (!stopping_) {
    std::array<zmq::pollitem_t, 1> items{{{socket_.handle(), 0, ZMQ_POLLIN, 0}}};
    try {
      // Waits only when nothing is left to serve.
      const auto wait = pending_.empty() ? kStopCheckInterval : std::chrono::milliseconds{0};
      if (!pending_.full()) zmq::poll(items.data(), items.size(), wait);
      if ((items[0].revents & ZMQ_POLLIN) != 0) receive_available();
      if (auto next = pending_.pop()) serve(std::move(*next));
    } catch (const std::exception& e) {
      // Whatever a peer sent, the api goes on serving the others.
      spdlog::error("api: {}", e.what());
    }
  }
  socket_.close();
}

void ApiServer::receive_available() {
  while (!pending_.full()) {
    bus::Frames frames;
    if (!zmq::recv_multipart(socket_, std::back_inserter(frames), zmq::recv_flags::dontwait)) {
      return;
    }
    ReceivedRequest received;
    received.peer = Peer{"unknown", ""};
    for (const zmq::message_t& frame : frames) received.bytes += frame.size();
    if (!frames.empty()) {
      received.peer.address = frame_property(frames.back(), "Peer-Address", "unknown");
      received.peer.key_name = frame_property(frames.back(), "User-Id", "");
    }
    received.routed = bus::decode_routed_request(frames);
    if (received.routed.return_path.empty()) continue;  // nobody to answer
    pending_.push(std::move(received));
  }
}

void ApiServer::serve(ReceivedRequest received) {
  bus::RoutedRequest& routed = received.routed;
  v1::Reply reply;
  if (routed.request) {
    reply = handler_.handle(*routed.request, received.peer);
  } else {
    spdlog::debug("api: bad frames from {}: {}", received.peer.address, routed.error.message());
    reply.set_request_id(routed.request_id);
    *reply.mutable_error() = routed.error;
  }
  zmq::send_multipart(socket_, bus::encode_routed_reply(std::move(routed.return_path), reply),
                      zmq::send_flags::dontwait);
}

}  // namespace meniscus::daemon
