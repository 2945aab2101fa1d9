#pragma once
// What the daemon subcommands (submit, watch, jobs, result, cancel) share: the --api option, the
// client, job ids and the mapping of failures to one line and an exit code.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <iostream>
#include <optional>
#include <string>

#include "meniscus/bus/client.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/runner/runner.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {

struct ApiOptions {
  std::string api = bus::kDefaultApiEndpoint;
  std::string events;  // empty: the api endpoint with the next port (the daemon's default pairing)
  double timeout_s = 5;
  std::string key_file;         // the client's own NAME.key (CURVE); env MENISCUS_KEY
  std::string server_key_file;  // the daemon's .pub; env MENISCUS_SERVER_KEY
};

// --api, --timeout, --key and --server-key; with `with_events`, --events too.
void add_api_options(CLI::App& command, ApiOptions& options, bool with_events = false);

// The CURVE keys of --key and --server-key; nullopt when neither is given (plain text).
std::optional<bus::CurveClientKeys> client_keys(const ApiOptions& options);
// The bus options of every client: endpoint, timeout, keys.
bus::ClientOptions client_options(const ApiOptions& options);
bus::Client make_client(const ApiOptions& options);
bus::EventSubscriber make_subscriber(const ApiOptions& options);
std::string events_endpoint(const ApiOptions& options);

// Runs `body` and turns what it throws into one line on stderr ("meniscus NAME: ...") and an exit
// code: 2 for bad input (a scene, an invalid argument), 1 for anything else.
int run_client_command(const std::string& name, const std::function<int()>& body);

// Makes `body`, run by run_client_command, the callback of `command`; its exit code goes to
// `context`.
void set_client_callback(CLI::App& command, Context& context, const std::string& name,
                         std::function<int()> body);
// The same for a command that talks to meniscusd: adds its --api options first.
void set_daemon_callback(CLI::App& command, Context& context, ApiOptions& api,
                         const std::string& name, std::function<int()> body,
                         bool with_events = false);

// Sends `request` and returns the reply; throws bus::RequestError when the daemon answers with
// an Error.
v1::Reply call_daemon(bus::Client& client, v1::Request request);
v1::Reply call_daemon(const ApiOptions& api, v1::Request request);

// What --json prints for a list of messages: a JSON array, one protobuf JSON object a line.
template <typename Messages>
void print_json_list(const Messages& messages) {
  std::cout << "[";
  bool first = true;
  for (const auto& message : messages) {
    std::cout << (first ? "\n  " : ",\n  ") << proto::to_json(message);
    first = false;
  }
  std::cout << (first ? "]\n" : "\n]\n");
}

bool is_final(v1::JobState state);  // done, failed or cancelled

// "2026-12-13 17:07:00" in local time; "-" for 0 (not yet).
std::string local_time(std::int64_t unix_ms);

}  // namespace meniscus::cli
