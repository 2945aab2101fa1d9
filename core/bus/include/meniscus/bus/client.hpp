#pragma once
// The client side of the bus, shared by the CLI and the tests: requests over a DEALER with a
// timeout and retries, events over a SUB.
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include <zmq.hpp>

#include "meniscus/bus/curve_keys.hpp"
#include "meniscus/bus/endpoints.hpp"
#include "meniscus/bus/framing.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::bus {

// The daemon could not be reached, or did not answer in time, or answered nonsense.
class BusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The daemon answered with an Error.
class RequestError : public std::runtime_error {
 public:
  explicit RequestError(v1::Error error);
  const v1::Error& error() const noexcept { return error_; }

 private:
  v1::Error error_;
};

struct ClientOptions {
  std::string endpoint = kDefaultApiEndpoint;
  std::chrono::milliseconds timeout{5000};  // per attempt
  int attempts = 3;
  std::string client_name;  // who is asking; empty means default_client_name()
  // Set for a daemon with CURVE on: the client's key pair and the server's public key.
  std::optional<CurveClientKeys> curve;
};

// A DEALER connected to options.endpoint with the bus's socket options (and CURVE when set).
zmq::socket_t open_dealer(zmq::context_t& context, const ClientOptions& options);

class Client {
 public:
  explicit Client(ClientOptions options = {});
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // Sends `request` and waits for the reply that echoes its request_id (a fresh one is set when
  // it has none; the client name too). After a timeout it resends the same request on a new
  // socket, which is safe because every request is idempotent (a SubmitJob by its request_id).
  // Throws BusError when no attempt is answered. The reply may hold an Error.
  v1::Reply call(v1::Request request);

  // Typed requests: throw RequestError when the daemon answers with an Error.
  v1::SubmitJobReply submit_job(v1::SubmitJob submit, std::string request_id = {});
  v1::Job get_job(std::uint64_t job_id, bool include_scene = false);
  std::vector<v1::Job> list_jobs(v1::ListJobs filter = {});
  v1::Job cancel_job(std::uint64_t job_id);
  v1::GetResultReply get_result(std::uint64_t job_id, bool include_series = false,
                                std::uint32_t max_points = 0);
  v1::Pong ping();
  v1::SubmitCampaignReply submit_campaign(v1::SubmitCampaign submit, std::string request_id = {});
  v1::CampaignStatus get_campaign(std::uint64_t campaign_id);
  std::vector<v1::CampaignStatus> list_campaigns(std::uint32_t limit = 0);
  v1::CampaignStatus cancel_campaign(std::uint64_t campaign_id);

  const ClientOptions& options() const { return options_; }

 private:
  void open_socket();
  v1::Reply expect(v1::Request request, v1::Reply::BodyCase expected);

  ClientOptions options_;
  zmq::context_t context_;
  std::optional<zmq::socket_t> socket_;
};

class EventSubscriber {
 public:
  explicit EventSubscriber(const std::string& endpoint = kDefaultEventsEndpoint,
                           const std::optional<CurveClientKeys>& curve = std::nullopt);
  // Topics are matched by prefix: "job/7/" receives job/7/progress and job/7/done.
  void subscribe(std::string_view topic_prefix);
  // The next event, or nothing once `timeout` has passed. Undecodable messages are skipped.
  std::optional<TopicEvent> receive(std::chrono::milliseconds timeout);

 private:
  zmq::context_t context_;
  zmq::socket_t socket_;
};

// 128 random bits in hex: unique enough to make a resent SubmitJob recognisable.
std::string new_request_id();
// "user@host", from the environment and the host name.
std::string default_client_name();

}  // namespace meniscus::bus
