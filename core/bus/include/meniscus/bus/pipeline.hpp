#pragma once
// Several requests in flight on one DEALER, each reply matched to its request by request_id
// (design.md: every reply echoes it). For a stream of idempotent requests, such as acquisition
// batches, where waiting for each reply before sending the next leaves both sides idle by turns.
// What to resend after a timeout is the caller's decision: reset() forgets what is in flight.
#include <chrono>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <zmq.hpp>

#include "meniscus/bus/client.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::bus {

class Pipeline {
 public:
  // Uses the options' endpoint and client name (timeout and attempts are the caller's business).
  explicit Pipeline(ClientOptions options = {});
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Queues `request` (a fresh request_id and the client name are set when empty) and returns
  // its request_id without waiting.
  std::string send(v1::Request request);

  // The next reply to a request in flight, in whatever order they come, or nothing once
  // `timeout` has passed. Replies to requests not in flight (late answers from before a reset)
  // are dropped.
  std::optional<v1::Reply> receive(std::chrono::milliseconds timeout);

  // Forgets every request in flight and closes the socket; the next send opens a new one, so
  // that their late replies cannot arrive.
  void reset();

  std::size_t in_flight() const { return in_flight_.size(); }
  const ClientOptions& options() const { return options_; }

 private:
  void open_socket();

  ClientOptions options_;
  zmq::context_t context_;
  std::optional<zmq::socket_t> socket_;
  std::set<std::string> in_flight_;
};

}  // namespace meniscus::bus
