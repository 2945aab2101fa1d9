#include "dashboard_server.hpp"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include "../refusal.hpp"
#include "event_stream.hpp"
#include "meniscus/bus/framing.hpp"
#include "meniscus/dashboard/assets.hpp"
#include "twin_figures.hpp"

namespace meniscus::daemon {
namespace {

// Each open page holds one thread with its event stream; the rest answer the queries.
constexpr std::size_t kThreads = 16;
constexpr std::chrono::milliseconds kStreamWait{500};  // how soon a stream notices stop()

constexpr const char* kJson = "application/json";

void send(httplib::Response& response, const ApiAnswer& answer) {
  response.status = answer.status;
  if (answer.next_offset) response.set_header("X-Next-Offset", std::to_string(*answer.next_offset));
  response.set_content(answer.json, kJson);
}

void refuse(httplib::Response& response, const Refusal& refusal) {
  send(response, error_answer(bus::make_error(refusal.code(), refusal.what(), refusal.field())));
}

// GET /api/events?topic=PREFIX&after=ID: what the log holds after ID (the oldest kept when
// absent), for a view that opens on something already under way (a running job's curve).
std::string logged_events_json(const EventLog& log, const QueryParams& params) {
  std::string topic;
  std::uint64_t after = 0;
  for (const auto& [name, value] : params) {
    if (name == "topic") {
      topic = value;
    } else if (name == "after") {
      const auto seq = log.seq_of(value);
      if (!seq)
        throw Refusal(v1::Error::INVALID_ARGUMENT,
                      "after: '" + value + "' is not an event id of this daemon", "after");
      after = *seq;
    } else {
      throw Refusal(v1::Error::INVALID_ARGUMENT, name + ": unknown parameter (known: topic, after)",
                    name);
    }
  }
  const EventPage page = log.after(after, topic);
  std::string json = "{\"newest_id\":" + nlohmann::json(log.id_of(page.newest_seq)).dump() +
                     ",\"gap\":" + (page.gap ? "true" : "false") + ",\"events\":[";
  for (std::size_t k = 0; k < page.events.size(); ++k)
    (json += k == 0 ? "" : ",") += page.events[k].json;
  return json + "]}";
}

}  // namespace

DashboardServer::DashboardServer(const HttpAddress& address, RequestCall call, EventLog& events,
                                 std::string db_path)
    : address_(address),
      call_(std::move(call)),
      events_(events),
      db_path_(std::move(db_path)),
      server_(std::make_unique<httplib::Server>()) {
  server_->new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  add_routes();
  if (address_.port == 0) {  // any free port (tests)
    address_.port = server_->bind_to_any_port(address_.host);
    if (address_.port > 0) return;
  } else if (server_->bind_to_port(address_.host, address_.port)) {
    return;
  }
  throw std::runtime_error("dashboard: cannot listen on " + address_.host + ":" +
                           std::to_string(address_.port) + " (in use?)");
}

DashboardServer::~DashboardServer() {
  stop();
}

void DashboardServer::start() {
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

void DashboardServer::stop() {
  events_.stop();  // the streams end within kStreamWait, so that the pool can join
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

std::string DashboardServer::url() const {
  const bool v6 = address_.host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + address_.host + "]" : address_.host) + ":" +
         std::to_string(address_.port) + "/";
}

void DashboardServer::add_routes() {
  for (const auto& asset : dashboard::assets()) {
    const std::string path = asset.path == "/index.html" ? "/" : std::string(asset.path);
    server_->Get(path, [&asset](const httplib::Request&, httplib::Response& response) {
      response.set_header("Cache-Control", "no-cache");
      response.set_content(asset.body.data(), asset.body.size(),
                           std::string(asset.content_type).c_str());
    });
  }
  for (const ApiRoute& route : api_routes()) {
    server_->Get(route.pattern, [this, &route](const httplib::Request& request,
                                               httplib::Response& response) {
      const std::string number = request.matches.size() > 1 ? request.matches[1].str() : "";
      send(response, answer_api(route, number, request.params, call_));
    });
  }
  server_->Get("/api/twin/figures",
               [this](const httplib::Request& request, httplib::Response& response) {
                 try {
                   response.set_content(twin_figures_json(db_path_, request.params), kJson);
                 } catch (const Refusal& refusal) {
                   refuse(response, refusal);
                 }
               });
  server_->Get("/api/events", [this](const httplib::Request& request, httplib::Response& response) {
    try {
      response.set_content(logged_events_json(events_, request.params), kJson);
    } catch (const Refusal& refusal) {
      refuse(response, refusal);
    }
  });
  server_->Get("/events", [this](const httplib::Request& request, httplib::Response& response) {
    // EventSource sends Last-Event-ID when it reconnects; a page that reopens its stream itself
    // passes the same as ?last_event_id=.
    std::optional<std::string> last_event_id;
    if (request.has_header("Last-Event-ID")) {
      last_event_id = request.get_header_value("Last-Event-ID");
    } else if (request.has_param("last_event_id")) {
      last_event_id = request.get_param_value("last_event_id");
    }
    auto stream = std::make_shared<EventStream>(events_, last_event_id);
    response.set_header("Cache-Control", "no-store");
    response.set_chunked_content_provider(
        "text/event-stream", [stream](std::size_t, httplib::DataSink& sink) {
          const std::string chunk = stream->next_chunk(kStreamWait);
          if (stream->finished()) {
            sink.done();
            return true;
          }
          return chunk.empty() || sink.write(chunk.data(), chunk.size());
        });
  });
  // Anything else under /api/ is a JSON 404, like the queries' own.
  server_->set_error_handler([](const httplib::Request& request, httplib::Response& response) {
    if (response.status == 404 && response.body.empty() && request.path.rfind("/api/", 0) == 0)
      send(response, error_answer(bus::make_error(v1::Error::NOT_FOUND,
                                                  "no endpoint " + request.path, "path")));
  });
  server_->set_exception_handler(
      [](const httplib::Request& request, httplib::Response& response, std::exception_ptr e) {
        std::string what = "unknown";
        try {
          std::rethrow_exception(e);
        } catch (const std::exception& error) {
          what = error.what();
        } catch (...) {
        }
        spdlog::error("dashboard: {} {}: {}", request.method, request.path, what);
        send(response, error_answer(bus::make_error(v1::Error::INTERNAL, what)));
      });
}

}  // namespace meniscus::daemon
