#pragma once
// A ROUTER on a free loopback port answering each request as a script says, on a thread of its
// own: the daemon's side of the bus for the client library's tests.
#include <array>
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>
#include <zmq_addon.hpp>

#include "meniscus/bus/framing.hpp"

namespace meniscus::bus {

class ScriptedRouter {
 public:
  // One reply to the request, or none (a lost request).
  using Answer = std::function<std::optional<v1::Reply>(const v1::Request&, int count)>;
  // Replies sent in this order to the peer of the request: any number, to any earlier request
  // (replies held back and sent out of order).
  using Answers = std::function<std::vector<v1::Reply>(const v1::Request&, int count)>;

  explicit ScriptedRouter(Answer answer)
      : ScriptedRouter(Answers([answer = std::move(answer)](const v1::Request& request, int count) {
          auto reply = answer(request, count);
          return reply ? std::vector<v1::Reply>{*std::move(reply)} : std::vector<v1::Reply>{};
        })) {}
  explicit ScriptedRouter(Answers answers) : answers_(std::move(answers)) {
    socket_.set(zmq::sockopt::linger, 0);
    socket_.bind("tcp://127.0.0.1:*");
    endpoint_ = socket_.get(zmq::sockopt::last_endpoint);
    thread_ = std::thread([this] { serve(); });
  }
  ~ScriptedRouter() {
    stop_ = true;
    thread_.join();
  }
  ScriptedRouter(const ScriptedRouter&) = delete;
  ScriptedRouter& operator=(const ScriptedRouter&) = delete;

  const std::string& endpoint() const { return endpoint_; }
  int requests() const { return count_; }

 private:
  void serve() {
    while (!stop_) {
      std::array<zmq::pollitem_t, 1> items{{{socket_.handle(), 0, ZMQ_POLLIN, 0}}};
      zmq::poll(items.data(), 1, std::chrono::milliseconds(20));
      if ((items[0].revents & ZMQ_POLLIN) == 0) continue;
      Frames frames;
      (void)zmq::recv_multipart(socket_, std::back_inserter(frames));
      RoutedRequest routed = decode_routed_request(frames);
      if (!routed.request) continue;
      for (const v1::Reply& reply : answers_(*routed.request, ++count_)) {
        Frames path;
        for (const auto& frame : routed.return_path) path.emplace_back(frame.data(), frame.size());
        zmq::send_multipart(socket_, encode_routed_reply(std::move(path), reply));
      }
    }
  }

  Answers answers_;
  zmq::context_t context_{1};
  zmq::socket_t socket_{context_, zmq::socket_type::router};
  std::string endpoint_;
  std::atomic<bool> stop_{false};
  std::atomic<int> count_{0};
  std::thread thread_;
};

}  // namespace meniscus::bus
