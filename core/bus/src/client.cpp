#include "meniscus/bus/client.hpp"

#include <pwd.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <random>
#include <zmq_addon.hpp>

namespace meniscus::bus {
RequestError::RequestError(v1::Error error)
    : std::runtime_error(error.message()), error_(std::move(error)) {}

Client::Client(ClientOptions options) : options_(std::move(options)), context_(1) {
  if (options_.client_name.empty()) options_.client_name = default_client_name();
  if (options_.attempts < 1) options_.attempts = 1;
}

zmq::socket_t open_dealer(zmq::context_t& context, const ClientOptions& options) {
  zmq::socket_t socket(context, zmq::socket_type::dealer);
  socket.set(zmq::sockopt::linger, 0);  // a closed socket drops what the daemon never took
  socket.set(zmq::sockopt::maxmsgsize, kMaxMessageBytes);
  if (options.curve) set_client_curve(socket, *options.curve);
  socket.connect(options.endpoint);
  return socket;
}

void Client::open_socket() {
  socket_.emplace(open_dealer(context_, options_));
}

v1::Reply Client::call(v1::Request request) {
  if (request.request_id().empty()) request.set_request_id(new_request_id());
  if (request.client().empty()) request.set_client(options_.client_name);
  for (int attempt = 0; attempt < options_.attempts; ++attempt) {
    if (!socket_) open_socket();
    // Without ZMQ_IMMEDIATE a DEALER queues the message until the daemon is up, so a send only
    // fails on a bug; the timeout below covers an absent daemon.
    zmq::send_multipart(*socket_, encode_request(request));
    const auto deadline = std::chrono::steady_clock::now() + options_.timeout;
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      std::array<zmq::pollitem_t, 1> items{{{socket_->handle(), 0, ZMQ_POLLIN, 0}}};
      zmq::poll(items.data(), items.size(), left);
      if ((items[0].revents & ZMQ_POLLIN) == 0) continue;
      Frames frames;
      if (!zmq::recv_multipart(*socket_, std::back_inserter(frames))) continue;
      auto reply = decode_reply(frames);
      // A late answer to an earlier attempt or request is not ours: keep waiting.
      if (reply && reply->request_id() == request.request_id()) return *std::move(reply);
    }
    socket_.reset();  // the next attempt starts clean, so stale replies cannot reach it
  }
  throw BusError("no reply from " + options_.endpoint + " after " +
                 std::to_string(options_.attempts) + " attempts of " +
                 std::to_string(options_.timeout.count()) + " ms (is meniscusd running?)");
}

v1::Reply Client::expect(v1::Request request, v1::Reply::BodyCase expected) {
  v1::Reply reply = call(std::move(request));
  if (reply.has_error()) throw RequestError(reply.error());
  if (reply.body_case() != expected) {
    throw BusError("unexpected reply from " + options_.endpoint + " (body " +
                   std::to_string(reply.body_case()) + ")");
  }
  return reply;
}

v1::SubmitJobReply Client::submit_job(v1::SubmitJob submit, std::string request_id) {
  v1::Request request;
  request.set_request_id(std::move(request_id));
  *request.mutable_submit_job() = std::move(submit);
  return expect(std::move(request), v1::Reply::kSubmitJob).submit_job();
}

v1::Job Client::get_job(std::uint64_t job_id, bool include_scene) {
  v1::Request request;
  request.mutable_get_job()->set_job_id(job_id);
  request.mutable_get_job()->set_include_scene(include_scene);
  return expect(std::move(request), v1::Reply::kGetJob).get_job().job();
}

std::vector<v1::Job> Client::list_jobs(v1::ListJobs filter) {
  v1::Request request;
  *request.mutable_list_jobs() = std::move(filter);
  auto jobs = expect(std::move(request), v1::Reply::kListJobs).list_jobs().jobs();
  return {jobs.begin(), jobs.end()};
}

v1::Job Client::cancel_job(std::uint64_t job_id) {
  v1::Request request;
  request.mutable_cancel_job()->set_job_id(job_id);
  return expect(std::move(request), v1::Reply::kCancelJob).cancel_job().job();
}

v1::SubmitCampaignReply Client::submit_campaign(v1::SubmitCampaign submit, std::string request_id) {
  v1::Request request;
  request.set_request_id(std::move(request_id));
  *request.mutable_submit_campaign() = std::move(submit);
  return expect(std::move(request), v1::Reply::kSubmitCampaign).submit_campaign();
}

v1::CampaignStatus Client::get_campaign(std::uint64_t campaign_id) {
  v1::Request request;
  request.mutable_get_campaign()->set_campaign_id(campaign_id);
  return expect(std::move(request), v1::Reply::kGetCampaign).get_campaign().campaign();
}

std::vector<v1::CampaignStatus> Client::list_campaigns(std::uint32_t limit) {
  v1::Request request;
  request.mutable_list_campaigns()->set_limit(limit);
  auto campaigns =
      expect(std::move(request), v1::Reply::kListCampaigns).list_campaigns().campaigns();
  return {campaigns.begin(), campaigns.end()};
}

v1::CampaignStatus Client::cancel_campaign(std::uint64_t campaign_id) {
  v1::Request request;
  request.mutable_cancel_campaign()->set_campaign_id(campaign_id);
  return expect(std::move(request), v1::Reply::kCancelCampaign).cancel_campaign().campaign();
}

v1::GetResultReply Client::get_result(std::uint64_t job_id, bool include_series,
                                      std::uint32_t max_points) {
  v1::Request request;
  auto& body = *request.mutable_get_result();
  body.set_job_id(job_id);
  body.set_include_series(include_series);
  body.set_max_points(max_points);
  return expect(std::move(request), v1::Reply::kGetResult).get_result();
}

v1::Pong Client::ping() {
  v1::Request request;
  request.mutable_ping();
  return expect(std::move(request), v1::Reply::kPong).pong();
}

EventSubscriber::EventSubscriber(const std::string& endpoint,
                                 const std::optional<CurveClientKeys>& curve)
    : context_(1), socket_(context_, zmq::socket_type::sub) {
  socket_.set(zmq::sockopt::linger, 0);
  socket_.set(zmq::sockopt::maxmsgsize, kMaxMessageBytes);
  if (curve) set_client_curve(socket_, *curve);
  socket_.connect(endpoint);
}

void EventSubscriber::subscribe(std::string_view topic_prefix) {
  socket_.set(zmq::sockopt::subscribe, topic_prefix);
}

std::optional<TopicEvent> EventSubscriber::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() < 0) return std::nullopt;
    std::array<zmq::pollitem_t, 1> items{{{socket_.handle(), 0, ZMQ_POLLIN, 0}}};
    zmq::poll(items.data(), items.size(), left);
    if ((items[0].revents & ZMQ_POLLIN) == 0) continue;
    Frames frames;
    if (!zmq::recv_multipart(socket_, std::back_inserter(frames))) continue;
    if (auto event = decode_event(frames)) return event;
  }
}

std::string new_request_id() {
  std::random_device random;
  std::string id;
  constexpr char kHex[] = "0123456789abcdef";
  for (int word = 0; word < 4; ++word) {
    std::uint32_t bits = random();
    for (int nibble = 0; nibble < 8; ++nibble, bits >>= 4) id += kHex[bits & 0xf];
  }
  return id;
}

std::string default_client_name() {
  const char* user = std::getenv("USER");
  if (user == nullptr || *user == '\0') {
    const passwd* entry = getpwuid(getuid());
    user = entry != nullptr ? entry->pw_name : nullptr;
  }
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) != 0) host[0] = '\0';
  return std::string(user != nullptr && *user != '\0' ? user : "unknown") + "@" +
         (host[0] != '\0' ? host.data() : "localhost");
}

}  // namespace meniscus::bus
