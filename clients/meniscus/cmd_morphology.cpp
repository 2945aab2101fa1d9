// `meniscus morphology SIDECAR.json|STACK.tif [--json] [--store]`: the liquid morphology of a
// segmented tomography volume (beads, liquid content, bridges and clusters per class), by the rule
// the simulation uses. No daemon needed, unless --store sends the result to meniscusd.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "meniscus/morphology/morphology_json.hpp"
#include "meniscus/morphology/tomography_analysis.hpp"
#include "meniscus/morphology/volume_files.hpp"
#include "subcommands.hpp"
#include "tomography_message.hpp"

namespace meniscus::cli {
namespace {

struct MorphologyArgs {
  std::string volume;
  bool json = false;
  bool store = false;
  std::string name;
  std::string material;
  ApiOptions api;
};

void print_text(const morphology::TomographyMorphology& m) {
  std::cout << fmt::format(
      "{}: {} beads (d = {:.4g} m, {:.1f} voxels per diameter), liquid "
      "content {:.4f}",
      m.source, m.beads, m.mean_diameter_m, m.voxels_per_diameter, m.liquid_content);
  if (m.metadata.liquid_content)
    std::cout << fmt::format(" (nominal {:.4g})", *m.metadata.liquid_content);
  if (m.metadata.strain) std::cout << fmt::format(", strain {:.4g}", *m.metadata.strain);
  std::cout << "\n\n"
            << fmt::format("{:<14} {:>6} {:>8} {:>6} {:>9} {:>8} {:>12}\n", "class", "beads",
                           "contacts", "count", "frequency", "per bead", "volume m^3");
  for (const morphology::ClassRow& row : m.table.rows) {
    std::cout << fmt::format("{:<14} {:>6.3g} {:>8.3g} {:>6} {:>9.3f} {:>8.3f} {:>12.4g}\n",
                             morphology::name(row.morphology), row.beads, row.contacts, row.count,
                             row.frequency, row.per_bead, row.volume_m3);
  }
  std::cout << fmt::format("\nmerged liquid fraction {:.3f}; {} liquid bodies without a class\n",
                           m.table.merged_liquid_fraction, m.table.unattached);
  for (const std::string& warning : m.warnings) std::cout << "warning: " << warning << "\n";
}

int run_morphology(const MorphologyArgs& args) {
  const morphology::PhaseVolume volume = morphology::read_volume(args.volume);
  const morphology::TomographyMorphology result = morphology::analyse_volume(volume);
  if (args.json) {
    std::cout << morphology::tomography_json(result).dump(2) << "\n";
  } else {
    print_text(result);
  }
  if (args.store) {
    v1::Request request;
    *request.mutable_put_tomography()->mutable_morphology() =
        tomography_message(result, volume.voxel_size_m, args.name, args.material);
    const v1::StoredTomography stored =
        call_daemon(args.api, std::move(request)).put_tomography().stored();
    // On stderr with --json, so that stdout stays one JSON document.
    (args.json ? std::cerr : std::cout)
        << "stored as tomography " << stored.id() << " (" << stored.morphology().name() << ")\n";
  }
  return 0;
}

}  // namespace

void register_morphology(CLI::App& app, Context& context) {
  auto args = std::make_shared<MorphologyArgs>();
  CLI::App* cmd = app.add_subcommand("morphology",
                                     "bridges and liquid clusters of a segmented tomography "
                                     "volume, per class (no daemon unless --store)");
  cmd->add_option("VOLUME", args->volume, "a raw volume's JSON sidecar, or a TIFF stack")
      ->required();
  cmd->add_flag("--json", args->json, "print the result as JSON");
  cmd->add_flag("--store", args->store,
                "also store the result in meniscusd's database (for `meniscus report`)");
  cmd->add_option("--name", args->name,
                  "the sample's label when stored (default: the file's stem)");
  cmd->add_option("--material", args->material, "the beads' material when stored (e.g. PS, glass)");
  set_daemon_callback(*cmd, context, args->api, "morphology",
                      [args] { return run_morphology(*args); });
}

}  // namespace meniscus::cli
