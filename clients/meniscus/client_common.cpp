#include "client_common.hpp"

#include <charconv>
#include <cmath>
#include <ctime>
#include <iostream>

#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"

namespace meniscus::cli {

void add_api_options(CLI::App& command, ApiOptions& options, bool with_events) {
  command.add_option("--api", options.api, "meniscusd request endpoint")->capture_default_str();
  command.add_option("--timeout", options.timeout_s, "seconds to wait for each reply")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 3600.0));
  command
      .add_option("--key", options.key_file,
                  "this client's CURVE key pair (NAME.key of `meniscus keys new`), for a "
                  "daemon with --curve-secret")
      ->envname("MENISCUS_KEY");
  command
      .add_option("--server-key", options.server_key_file,
                  "the daemon's public key (its .pub file), with --key")
      ->envname("MENISCUS_SERVER_KEY");
  if (with_events) {
    command.add_option("--events", options.events,
                       "meniscusd event endpoint (default: --api with the next port)");
  }
}

std::optional<bus::CurveClientKeys> client_keys(const ApiOptions& options) {
  if (options.key_file.empty() && options.server_key_file.empty()) return std::nullopt;
  if (options.key_file.empty() || options.server_key_file.empty()) {
    throw InputError(options.key_file.empty() ? "--key" : "--server-key",
                     "--key and --server-key go together (MENISCUS_KEY, MENISCUS_SERVER_KEY)");
  }
  return bus::read_client_keys(options.key_file, options.server_key_file);
}

bus::ClientOptions client_options(const ApiOptions& options) {
  bus::ClientOptions client;
  client.endpoint = options.api;
  client.timeout = std::chrono::milliseconds(std::lround(options.timeout_s * 1000));
  client.curve = client_keys(options);
  return client;
}

bus::Client make_client(const ApiOptions& options) {
  return bus::Client(client_options(options));
}

bus::EventSubscriber make_subscriber(const ApiOptions& options) {
  return bus::EventSubscriber(events_endpoint(options), client_keys(options));
}

std::string events_endpoint(const ApiOptions& options) {
  if (!options.events.empty()) return options.events;
  // tcp://HOST:PORT -> tcp://HOST:PORT+1, as the daemon's defaults pair them.
  const auto colon = options.api.rfind(':');
  int port = 0;
  if (options.api.starts_with("tcp://") && colon != std::string::npos) {
    const char* begin = options.api.data() + colon + 1;
    const char* end = options.api.data() + options.api.size();
    const auto [last, error] = std::from_chars(begin, end, port);
    if (error == std::errc() && last == end && port > 0 && port < 65535) {
      return options.api.substr(0, colon + 1) + std::to_string(port + 1);
    }
  }
  return bus::kDefaultEventsEndpoint;
}

int run_client_command(const std::string& name, const std::function<int()>& body) {
  // Messages may quote a file or what a daemon was sent: printed without their control bytes.
  const std::string prefix = "meniscus " + name + ": ";
  try {
    return body();
  } catch (const bus::RequestError& e) {
    std::cerr << prefix << printable(e.what(), true) << "\n";
    return e.error().code() == v1::Error::INVALID_ARGUMENT ? 2 : 1;
  } catch (const InputError& e) {
    std::cerr << prefix << printable(e.what(), true) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << prefix << printable(e.what(), true) << "\n";
    return 1;
  }
}

void set_client_callback(CLI::App& command, Context& context, const std::string& name,
                         std::function<int()> body) {
  command.callback([&context, name, body = std::move(body)] {
    context.exit_code = run_client_command(name, body);
  });
}

void set_daemon_callback(CLI::App& command, Context& context, ApiOptions& api,
                         const std::string& name, std::function<int()> body, bool with_events) {
  add_api_options(command, api, with_events);
  set_client_callback(command, context, name, std::move(body));
}

v1::Reply call_daemon(bus::Client& client, v1::Request request) {
  v1::Reply reply = client.call(std::move(request));
  if (reply.has_error()) throw bus::RequestError(reply.error());
  return reply;
}

v1::Reply call_daemon(const ApiOptions& api, v1::Request request) {
  bus::Client client = make_client(api);
  return call_daemon(client, std::move(request));
}

bool is_final(v1::JobState state) {
  return state == v1::JOB_STATE_DONE || state == v1::JOB_STATE_FAILED ||
         state == v1::JOB_STATE_CANCELLED;
}

std::string local_time(std::int64_t unix_ms) {
  if (unix_ms <= 0) return "-";
  const std::time_t seconds = unix_ms / 1000;
  std::tm local{};
  localtime_r(&seconds, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &local);
  return text;
}

}  // namespace meniscus::cli
