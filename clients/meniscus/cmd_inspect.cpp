// `meniscus inspect FILE [--cell CELL.json --sample SAMPLE.json] [--json]`: what a rheometer export
// holds (format, encoding, blocks, columns, units, points, annular-cell channels) and, with a cell
// and a sample, each block's steady state, by the same code the daemon runs. No daemon needed.
#include <fmt/format.h>
#include <google/protobuf/struct.pb.h>

#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "export_input.hpp"
#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/experiment/block_steady_state.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/proto/json.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct InspectArgs {
  std::string file;
  std::string cell_path;
  std::string sample_path;
  ExportInputOptions input;
  bool json = false;
};

std::vector<std::string> channel_names(const std::vector<acquisition::Channel>& channels) {
  std::vector<std::string> out;
  for (const auto channel : channels) out.emplace_back(acquisition::to_string(channel));
  return out;
}

v1::Inspection inspect(const InspectArgs& args) {
  const std::string bytes = experiment::read_file_bytes(args.file);
  const acquisition::Export document =
      acquisition::parse_export(bytes, args.file, to_parse_options(args.input));
  const auto channels = acquisition::required_annular_channels(document);

  std::optional<rheology::AnnularCell> cell;
  std::optional<rheology::GranularSample> sample;
  if (!args.cell_path.empty()) {
    cell = experiment::to_annular_cell(experiment::load_cell_file(args.cell_path));
    sample = experiment::to_granular_sample(experiment::load_sample_file(args.sample_path));
  }

  v1::Inspection out;
  out.set_file(args.file);
  out.set_format(std::string(acquisition::to_string(document.format)));
  out.set_encoding(std::string(acquisition::to_string(document.encoding)));
  out.set_locale(describe_locale(document));
  for (const auto& issue : document.issues) out.add_issues(issue.to_string(args.file));
  for (std::size_t b = 0; b < document.blocks.size(); ++b) {
    const auto& block = document.blocks[b];
    v1::InspectedBlock* inspected = out.add_blocks();
    inspected->set_name(block.name);
    inspected->set_test(block.test);
    inspected->set_line(static_cast<std::uint32_t>(block.line));
    for (const auto& column : block.columns) {
      inspected->add_columns(column.label);
      inspected->add_units(column.unit);
    }
    inspected->set_points(static_cast<std::uint32_t>(block.points.size()));
    inspected->set_invalid_points(static_cast<std::uint32_t>(block.invalid_points));
    inspected->set_skipped_rows(static_cast<std::uint32_t>(block.skipped_rows));
    const auto& report = channels.blocks[b];
    for (const auto& c : report.channels) {
      if (c.availability == acquisition::Availability::present) {
        inspected->add_channels_present(std::string(acquisition::to_string(c.channel)));
      }
    }
    for (const auto& name : channel_names(report.missing())) inspected->add_channels_missing(name);
    for (const auto& name : channel_names(report.derivable())) {
      inspected->add_channels_derivable(name);
    }
    if (!cell) continue;
    if (!report.usable()) {
      inspected->set_steady_note(
          "missing: " + fmt::format("{}", fmt::join(channel_names(report.missing()), ", ")));
      continue;
    }
    const auto analysed = experiment::analyse_export_block(block, b, args.file, *cell, *sample);
    for (const auto& problem : analysed.problems) out.add_issues(problem);
    if (analysed.steady.steady) {
      *inspected->mutable_steady() = *analysed.steady.steady;
    } else {
      inspected->set_steady_note(analysed.steady.note);
    }
  }
  return out;
}

// The report as protobuf JSON, with "steady": null where a block has none (protobuf leaves an
// unset message out; the interface promises the key).
std::string to_json_with_nulls(const v1::Inspection& inspection) {
  google::protobuf::Struct tree;
  const std::string json = experiment::to_json(inspection, false);
  if (!proto::from_json(json, tree, proto::UnknownFields::kRejected).ok()) {
    throw std::runtime_error("internal: cannot re-read the inspection JSON");
  }
  auto& blocks = *(*tree.mutable_fields())["blocks"].mutable_list_value();
  for (int b = 0; b < blocks.values_size(); ++b) {
    auto& fields = *blocks.mutable_values(b)->mutable_struct_value()->mutable_fields();
    if (!inspection.blocks(b).has_steady()) {
      fields["steady"].set_null_value(google::protobuf::NULL_VALUE);
    } else if (inspection.blocks(b).steady().dry()) {
      (*fields["steady"].mutable_struct_value()->mutable_fields())["reduced_pressure"]
          .set_null_value(google::protobuf::NULL_VALUE);
    }
  }
  return experiment::to_json(tree, true);
}

void print_text(const v1::Inspection& inspection) {
  std::cout << inspection.file() << ": " << inspection.format() << ", " << inspection.encoding()
            << ", " << inspection.locale() << ", " << inspection.blocks_size() << " blocks\n";
  for (const auto& block : inspection.blocks()) {
    std::cout << fmt::format("\n{} (line {}{}): {} points, {} invalid, {} skipped rows\n",
                             block.name(), block.line(),
                             block.test().empty() ? "" : ", test " + block.test(), block.points(),
                             block.invalid_points(), block.skipped_rows());
    std::cout << "  columns:";
    for (int c = 0; c < block.columns_size(); ++c) {
      std::cout << " " << block.columns(c);
      if (!block.units(c).empty()) std::cout << " [" << block.units(c) << "]";
      std::cout << (c + 1 < block.columns_size() ? "," : "");
    }
    std::cout << "\n  annular channels present: "
              << fmt::format("{}", fmt::join(block.channels_present(), ", "));
    if (block.channels_derivable_size() > 0) {
      std::cout << "; derivable: "
                << fmt::format("{}", fmt::join(block.channels_derivable(), ", "));
    }
    if (block.channels_missing_size() > 0) {
      std::cout << "; MISSING: " << fmt::format("{}", fmt::join(block.channels_missing(), ", "));
    }
    std::cout << "\n";
    if (block.has_steady()) {
      const auto& s = block.steady();
      std::cout << fmt::format(
          "  steady over strain {:.4g}..{:.4g} ({} points): mu_eff = {:.4f} ± {:.4f} (std {:.4f}), "
          "phi = {:.4f} ± {:.4f}, I = {:.4g}, {}tau = {:.4g} Pa, sigma_n = {:.4g} Pa, "
          "gamma_dot = {:.4g} 1/s, gap = {:.5g} m (std {:.2g}), torque std {:.2g} N m\n",
          s.strain_window().from_strain(), s.strain_window().to_strain(), s.samples(), s.mu_eff(),
          s.mu_eff_err(), s.mu_eff_std(), s.solid_fraction(), s.solid_fraction_err(),
          s.inertial_number(), s.dry() ? "" : fmt::format("P* = {:.4g}, ", s.reduced_pressure()),
          s.shear_stress_pa(), s.normal_stress_pa(), s.shear_rate_per_s(), s.gap_m(), s.gap_std_m(),
          s.torque_std_nm());
    } else if (!block.steady_note().empty()) {
      std::cout << "  no steady state: " << block.steady_note() << "\n";
    }
  }
  for (const auto& issue : inspection.issues()) std::cout << "issue: " << issue << "\n";
}

int run_inspect(const InspectArgs& args) {
  if (args.cell_path.empty() != args.sample_path.empty()) {
    throw InputError("--cell/--sample", "give both a cell and a sample file, or neither");
  }
  const v1::Inspection inspection = inspect(args);
  if (args.json) {
    std::cout << to_json_with_nulls(inspection) << "\n";
  } else {
    print_text(inspection);
  }
  return 0;
}

}  // namespace

void register_inspect(CLI::App& app, Context& context) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "show what a rheometer export holds and, with a cell and a sample, its steady "
      "states (no daemon)");
  cmd->add_option("FILE", args->file, "the rheometer export")->required();
  cmd->add_option("--cell", args->cell_path, "shear cell file (JSON)");
  cmd->add_option("--sample", args->sample_path, "sample file (JSON)");
  cmd->add_flag("--json", args->json, "print the report as JSON");
  add_export_input_options(*cmd, args->input);
  set_client_callback(*cmd, context, "inspect", [args] { return run_inspect(*args); });
}

}  // namespace meniscus::cli
