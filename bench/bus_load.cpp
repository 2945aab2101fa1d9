// Load on meniscusd's bus: CLIENTS concurrent clients, each with its own connection, for SECONDS:
// nine in ten query (jobs, one job, runs, ping: what dashboards and scripts poll) at RATE
// requests per second each; one in ten submits a job and cancels it, once every 25 periods (a
// submit is priced and admitted, tens of ms of the api thread, and labs submit by the minute).
// Every request is timed; one that gets no reply (after the client's own resends) is counted as
// lost. Prints one JSON object: counts per kind, lost, error codes, and p50/p99/max latency.
// Usage: bus_load --api EP --reader-key K --submitter-key K --server-key PUB
//                 [--clients 100] [--rate 5] [--seconds 20] [--scene FILE]
// bench/bus_load.sh starts a CURVE daemon, makes the keys and runs this beside `meniscus acquire`.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "meniscus/bus/client.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace {

using namespace meniscus;
using Clock = std::chrono::steady_clock;

struct Tally {
  std::mutex mutex;
  std::vector<double> latencies_ms;
  std::map<std::string, long> sent_by_kind;
  std::map<std::string, long> errors_by_code;
  long lost = 0;

  void add(const std::string& kind, double ms, const v1::Reply* reply) {
    std::lock_guard lock(mutex);
    ++sent_by_kind[kind];
    if (reply == nullptr) {
      ++lost;
      return;
    }
    latencies_ms.push_back(ms);
    if (reply->has_error()) ++errors_by_code[v1::Error::Code_Name(reply->error().code())];
  }
};

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
  return values[index];
}

struct Options {
  std::string api;
  std::string reader_key;
  std::string submitter_key;
  std::string server_key;
  std::string scene_file;
  int clients = 100;
  double rate = 5;
  double seconds = 20;
};

void run_client(const Options& options, int index, Tally& tally, const v1::Scene& scene) {
  bus::ClientOptions client_options;
  client_options.endpoint = options.api;
  client_options.timeout = std::chrono::milliseconds(5000);
  client_options.attempts = 3;
  const bool submits = index % 10 == 0;  // one client in ten submits
  client_options.curve = bus::read_client_keys(submits ? options.submitter_key : options.reader_key,
                                               options.server_key);
  bus::Client client(client_options);
  std::mt19937 random(static_cast<unsigned>(index));
  const auto period = std::chrono::duration<double>((submits ? 25.0 : 1.0) / options.rate);
  const auto end = Clock::now() + std::chrono::duration<double>(options.seconds);
  auto next = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                 period * std::uniform_real_distribution<>(0, 1)(random));
  std::uint64_t last_job = 0;
  while (next < end) {
    std::this_thread::sleep_until(next);
    next += std::chrono::duration_cast<Clock::duration>(period);
    v1::Request request;
    std::string kind;
    const int pick = std::uniform_int_distribution<>(0, 9)(random);
    if (submits && last_job != 0) {
      kind = "cancel";
      request.mutable_cancel_job()->set_job_id(last_job);
    } else if (submits) {
      kind = "submit";
      *request.mutable_submit_job()->mutable_scene() = scene;
    } else if (pick < 4) {
      kind = "list_jobs";
      request.mutable_list_jobs()->set_limit(20);
    } else if (pick < 6) {
      kind = "get_job";
      request.mutable_get_job()->set_job_id(1);
    } else if (pick < 8) {
      kind = "list_runs";
      request.mutable_list_runs();
    } else {
      kind = "ping";
      request.mutable_ping();
    }
    const auto start = Clock::now();
    try {
      const v1::Reply reply = client.call(request);
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      tally.add(kind, ms, &reply);
      if (kind == "submit" && reply.has_submit_job()) last_job = reply.submit_job().job().id();
      if (kind == "cancel") last_job = 0;
    } catch (const bus::BusError&) {
      tally.add(kind, 0, nullptr);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"bus_load: concurrent clients on meniscusd's bus"};
  app.add_option("--api", options.api)->required();
  app.add_option("--reader-key", options.reader_key)->required();
  app.add_option("--submitter-key", options.submitter_key)->required();
  app.add_option("--server-key", options.server_key)->required();
  app.add_option("--scene", options.scene_file)->required();
  app.add_option("--clients", options.clients)->check(CLI::Range(1, 1000));
  app.add_option("--rate", options.rate, "requests per second of each client")
      ->check(CLI::Range(0.1, 1000.0));
  app.add_option("--seconds", options.seconds)->check(CLI::Range(1.0, 600.0));
  CLI11_PARSE(app, argc, argv);

  const v1::Scene scene = scene::load_scene_file(options.scene_file);
  Tally tally;
  std::vector<std::thread> threads;
  const auto start = Clock::now();
  for (int i = 0; i < options.clients; ++i) {
    threads.emplace_back([&, i] { run_client(options, i, tally, scene); });
  }
  for (auto& thread : threads) thread.join();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  long sent = 0;
  std::string kinds;
  for (const auto& [kind, count] : tally.sent_by_kind) {
    sent += count;
    kinds += (kinds.empty() ? "" : ", ") + ("\"" + kind + "\": " + std::to_string(count));
  }
  std::string errors;
  for (const auto& [code, count] : tally.errors_by_code) {
    errors += (errors.empty() ? "" : ", ") + ("\"" + code + "\": " + std::to_string(count));
  }
  std::printf(
      "{\"clients\": %d, \"rate_per_client\": %g, \"wall_s\": %.2f, \"requests\": %ld, "
      "\"answered\": %zu, \"lost\": %ld, \"by_kind\": {%s}, \"errors\": {%s}, "
      "\"latency_ms\": {\"p50\": %.2f, \"p99\": %.2f, \"max\": %.2f}}\n",
      options.clients, options.rate, wall, sent, tally.latencies_ms.size(), tally.lost,
      kinds.c_str(), errors.c_str(), percentile(tally.latencies_ms, 0.5),
      percentile(tally.latencies_ms, 0.99), percentile(tally.latencies_ms, 1.0));
  return tally.lost == 0 ? 0 : 1;
}
