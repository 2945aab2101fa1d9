// `meniscus runs [--json]`: the experiment runs the daemon holds, newest first.
#include <fmt/format.h>
#include <google/protobuf/struct.pb.h>

#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct RunsArgs {
  ApiOptions api;
  std::uint32_t limit = 100;
  bool json = false;
};

std::string run_state_name(v1::RunState state) {
  switch (state) {
    case v1::RUN_STATE_ACQUIRING:
      return "acquiring";
    case v1::RUN_STATE_FINISHED:
      return "finished";
    case v1::RUN_STATE_ABORTED:
      return "aborted";
    default:
      return "unknown";
  }
}

int list(const RunsArgs& args) {
  v1::Request request;
  request.mutable_list_runs()->set_limit(args.limit);
  const v1::Reply reply = call_daemon(args.api, std::move(request));
  if (args.json) {
    // A JSON list of objects with numbers as numbers (protobuf prints uint64 as strings).
    google::protobuf::ListValue runs;
    for (const auto& run : reply.list_runs().runs()) {
      auto& fields = *runs.add_values()->mutable_struct_value()->mutable_fields();
      fields["id"].set_number_value(static_cast<double>(run.id()));
      fields["file"].set_string_value(run.file());
      fields["format"].set_string_value(run.format());
      fields["points"].set_number_value(static_cast<double>(run.points()));
      fields["status"].set_string_value(run_state_name(run.state()));
      fields["sha256"].set_string_value(run.file_sha256());
      fields["operator"].set_string_value(run.operator_name());
      fields["steady_states"].set_number_value(run.steady_states());
      fields["started_unix_ms"].set_number_value(static_cast<double>(run.started_unix_ms()));
      fields["finished_unix_ms"].set_number_value(static_cast<double>(run.finished_unix_ms()));
      fields["message"].set_string_value(run.message());
    }
    google::protobuf::Value value;
    *value.mutable_list_value() = runs;
    std::cout << experiment::to_json(value, true) << "\n";
    return 0;
  }
  std::cout << fmt::format("{:>6}  {:<9}  {:>8}  {:>6}  {:<11}  {:<12}  {}\n", "ID", "STATUS",
                           "POINTS", "STEADY", "FORMAT", "OPERATOR", "FILE");
  for (const auto& run : reply.list_runs().runs()) {
    std::cout << fmt::format("{:>6}  {:<9}  {:>8}  {:>6}  {:<11}  {:<12}  {}", run.id(),
                             run_state_name(run.state()), run.points(), run.steady_states(),
                             run.format(), run.operator_name(), run.file());
    if (!run.message().empty()) std::cout << "  (" << run.message() << ")";
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

void register_runs(CLI::App& app, Context& context) {
  auto args = std::make_shared<RunsArgs>();
  CLI::App* cmd = app.add_subcommand("runs", "list the experiment runs of meniscusd, newest first");
  cmd->add_option("--limit", args->limit, "at most this many runs")->capture_default_str();
  cmd->add_flag("--json", args->json, "print a JSON list");
  set_daemon_callback(*cmd, context, args->api, "runs", [args] { return list(*args); });
}

}  // namespace meniscus::cli
