// `meniscus steady RUN [--json]`: a run's steady states per block, the fields of `inspect`.
#include <fmt/format.h>
#include <google/protobuf/struct.pb.h>

#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/proto/json.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct SteadyArgs {
  ApiOptions api;
  std::uint64_t run_id = 0;
  bool json = false;
};

int show(const SteadyArgs& args) {
  v1::Request request;
  request.mutable_get_run_steady()->set_run_id(args.run_id);
  const v1::Reply reply = call_daemon(args.api, std::move(request));
  const auto& steady = reply.get_run_steady();
  if (args.json) {
    // {"run": id, "blocks": [{"block", "name", "steady": {...} or null, "note"}]}
    google::protobuf::Struct out;
    auto& fields = *out.mutable_fields();
    fields["run"].set_number_value(static_cast<double>(args.run_id));
    fields["file"].set_string_value(steady.run().file());
    auto& blocks = *fields["blocks"].mutable_list_value();
    for (const auto& block : steady.blocks()) {
      auto& b = *blocks.add_values()->mutable_struct_value()->mutable_fields();
      b["block"].set_number_value(block.block());
      b["name"].set_string_value(block.block_name());
      b["note"].set_string_value(block.note());
      if (!block.has_steady()) {
        b["steady"].set_null_value(google::protobuf::NULL_VALUE);
        continue;
      }
      google::protobuf::Struct values;
      if (!proto::from_json(experiment::to_json(block.steady(), false), values,
                            proto::UnknownFields::kRejected)
               .ok()) {
        throw std::runtime_error("internal: cannot re-read a steady state");
      }
      if (block.steady().dry()) {
        (*values.mutable_fields())["reduced_pressure"].set_null_value(google::protobuf::NULL_VALUE);
      }
      *b["steady"].mutable_struct_value() = values;
    }
    std::cout << experiment::to_json(out, true) << "\n";
    return 0;
  }
  std::cout << "run " << args.run_id << " (" << steady.run().file() << "), " << steady.blocks_size()
            << " blocks\n";
  for (const auto& block : steady.blocks()) {
    if (!block.has_steady()) {
      std::cout << fmt::format("{:>3} {}: no steady state ({})\n", block.block(),
                               block.block_name(), block.note());
      continue;
    }
    const auto& s = block.steady();
    std::cout << fmt::format(
        "{:>3} {}: mu_eff = {:.4f} ± {:.4f} (std {:.4f}), phi = {:.4f} ± {:.5f} (std {:.5f}), "
        "I = {:.4g}, {}sigma_n = {:.4g} Pa, tau = {:.4g} Pa, gamma_dot = {:.4g} 1/s, strain "
        "{:.4g}..{:.4g}\n",
        block.block(), block.block_name(), s.mu_eff(), s.mu_eff_err(), s.mu_eff_std(),
        s.solid_fraction(), s.solid_fraction_err(), s.solid_fraction_std(), s.inertial_number(),
        s.dry() ? "" : fmt::format("P* = {:.4g}, ", s.reduced_pressure()), s.normal_stress_pa(),
        s.shear_stress_pa(), s.shear_rate_per_s(), s.strain_window().from_strain(),
        s.strain_window().to_strain());
  }
  return 0;
}

}  // namespace

void register_steady(CLI::App& app, Context& context) {
  auto args = std::make_shared<SteadyArgs>();
  CLI::App* cmd = app.add_subcommand("steady", "show the steady states of an experiment run");
  cmd->add_option("RUN", args->run_id, "run id")->required();
  cmd->add_flag("--json", args->json, "print JSON");
  set_daemon_callback(*cmd, context, args->api, "steady", [args] { return show(*args); });
}

}  // namespace meniscus::cli
