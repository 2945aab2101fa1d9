// `meniscus scene auto --sample SAMPLE.json (--state STATE.json [--block NAME] | --inertial-number
// I
// --reduced-pressure P | --normal-stress S) [--inertial-number I] [--dry] [--preset quick]`: the
// scene (protobuf JSON of meniscus.v1.Scene) that meniscusd's auto-simulation would submit for a
// state, built by the twin's own auto_simulation_scene. The state is one block's steady state
// from `meniscus inspect --json` (the whole output and a block name, or the block's "steady"
// object), or given by numbers. No daemon needed.
#include <google/protobuf/util/json_util.h>

#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "client_common.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/twin/auto_scene.hpp"
#include "meniscus/twin/stored_points.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct SceneAutoArgs {
  std::string sample_path;
  std::string state_path;  // "-": standard input
  std::string block;
  std::optional<double> inertial_number;
  std::optional<double> reduced_pressure;
  std::optional<double> normal_stress_pa;
  bool dry = false;
  std::string preset = "quick";
};

std::string read_state_text(const std::string& path) {
  if (path != "-") return experiment::read_file_bytes(path);
  return {std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
}

template <class Message>
std::optional<Message> parse_strict(const std::string& json) {
  Message message;
  if (!google::protobuf::util::JsonStringToMessage(json, &message).ok()) return std::nullopt;
  return message;
}

// The block --block names (its name, else its number: 1 is the first block), or nullptr.
const v1::InspectedBlock* find_block(const v1::Inspection& inspection, const std::string& block) {
  for (const auto& b : inspection.blocks())
    if (b.name() == block) return &b;
  if (block.empty() || block.find_first_not_of("0123456789") != std::string::npos) return nullptr;
  const auto number = std::stoul(block);
  if (number < 1 || number > static_cast<unsigned long>(inspection.blocks_size())) return nullptr;
  return &inspection.blocks(static_cast<int>(number - 1));
}

// The steady state of the block --block names, or of the only block that has one.
v1::SteadyState steady_of(const v1::Inspection& inspection, const std::string& block) {
  if (!block.empty()) {
    const v1::InspectedBlock* chosen = find_block(inspection, block);
    if (chosen == nullptr)
      throw InputError("--block", "no block \"" + block + "\" in the inspection (a name, or 1 to " +
                                      std::to_string(inspection.blocks_size()) + ")");
    if (!chosen->has_steady())
      throw InputError("--block", "block \"" + chosen->name() +
                                      "\" has no steady state: " + chosen->steady_note());
    return chosen->steady();
  }
  std::vector<const v1::InspectedBlock*> steady;
  for (const auto& b : inspection.blocks())
    if (b.has_steady()) steady.push_back(&b);
  if (steady.size() != 1)
    throw InputError("--block", steady.empty()
                                    ? "no block of the inspection has a steady state"
                                    : std::to_string(steady.size()) +
                                          " blocks have a steady state: name one, or give its "
                                          "number (1 is the first block)");
  return steady.front()->steady();
}

// --state: `meniscus inspect --json` (with --block) or one block's "steady" object.
v1::SteadyState load_state(const SceneAutoArgs& args) {
  const std::string text = read_state_text(args.state_path);
  if (const auto inspection = parse_strict<v1::Inspection>(text);
      inspection && inspection->blocks_size() > 0)
    return steady_of(*inspection, args.block);
  if (!args.block.empty())
    throw InputError("--block", "--state " + args.state_path +
                                    " is one steady state, not an inspection with blocks");
  if (const auto steady = parse_strict<v1::SteadyState>(text)) return *steady;
  throw InputError("--state", args.state_path +
                                  " is neither `meniscus inspect --json` output nor one block's "
                                  "steady state");
}

// The state as meniscusd's twin takes it from an experiment's steady state: its I, its P* when
// the block is wet, and its sigma_n.
twin::TargetState target_of(const v1::SteadyState& steady, const twin::SampleDescription& sample) {
  twin::TargetState state;
  state.inertial_number = steady.inertial_number();
  if (!steady.dry() && twin::material_of(sample).wet())
    state.reduced_pressure = steady.reduced_pressure();
  state.normal_stress_pa = steady.normal_stress_pa();
  return state;
}

void require_positive(const std::optional<double>& value, const char* option) {
  if (value && !(*value > 0)) throw InputError(option, "must be positive");
}

int run_scene_auto(const SceneAutoArgs& args) {
  const auto preset = twin::parse_accuracy_preset(args.preset);
  if (!preset)
    throw InputError("--preset", "\"" + args.preset + "\" is neither quick nor standard");
  require_positive(args.inertial_number, "--inertial-number");
  require_positive(args.reduced_pressure, "--reduced-pressure");
  require_positive(args.normal_stress_pa, "--normal-stress");
  if (args.state_path.empty() && !args.inertial_number)
    throw InputError("--state/--inertial-number", "give a state file or the state's numbers");

  twin::SampleDescription sample =
      twin::sample_description(experiment::load_sample_file(args.sample_path));
  twin::TargetState state;
  if (!args.state_path.empty()) {
    state = target_of(load_state(args), sample);
  } else {
    state.reduced_pressure = args.reduced_pressure;
    state.normal_stress_pa = args.normal_stress_pa;
  }
  if (args.inertial_number) state.inertial_number = *args.inertial_number;
  if (args.dry) {
    // The same grains without their liquid: the dry reference at the state's sigma_n.
    sample.name += ", dry (liquid left out)";
    sample.liquid.reset();
    sample.liquid_content = 0;
    state.reduced_pressure.reset();
  }
  const bool wet = twin::material_of(sample).wet();
  if (!state.normal_stress_pa && (!wet || !state.reduced_pressure))
    throw InputError(wet ? "--reduced-pressure/--normal-stress" : "--normal-stress",
                     wet ? "the wet sample's state needs P* or sigma_n"
                         : "a dry scene needs the state's sigma_n");
  std::cout << scene::scene_to_json(twin::auto_simulation_scene(sample, state, *preset)) << "\n";
  return 0;
}

}  // namespace

void register_scene(CLI::App& app, Context& context) {
  CLI::App* group =
      app.add_subcommand("scene", "scenes built by the project's own rules (no daemon)");
  group->require_subcommand(1);

  auto args = std::make_shared<SceneAutoArgs>();
  CLI::App* cmd = group->add_subcommand(
      "auto", "print the scene meniscusd's auto-simulation submits for a state (protobuf JSON)");
  cmd->add_option("--sample", args->sample_path, "sample file (JSON)")->required();
  auto* state = cmd->add_option(
      "--state", args->state_path,
      "`meniscus inspect --json` output, or one block's \"steady\" object from it (- for stdin)");
  cmd->add_option("--block", args->block,
                  "with an inspection: the block whose steady state to take, by name or number (1 "
                  "is the first)")
      ->needs(state);
  cmd->add_option("--inertial-number", args->inertial_number,
                  "the state's I (with --state: this I instead of the block's)");
  cmd->add_option("--reduced-pressure", args->reduced_pressure, "the state's P* (wet sample)")
      ->excludes(state);
  cmd->add_option("--normal-stress", args->normal_stress_pa, "the state's sigma_n [Pa]")
      ->excludes(state);
  cmd->add_flag("--dry", args->dry,
                "the sample's grains without the liquid, at the state's sigma_n (the dry "
                "reference)");
  cmd->add_option("--preset", args->preset, "accuracy preset: quick or standard")
      ->capture_default_str();
  cmd->callback([args, &context] {
    context.exit_code = run_client_command("scene auto", [&] { return run_scene_auto(*args); });
  });
}

}  // namespace meniscus::cli
