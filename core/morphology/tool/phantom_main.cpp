// `meniscus_phantom`: writes a phantom tomography volume with its sidecar and its truth, for
// trying `meniscus morphology` and for tests. The packing comes from a JSON file (read_packing)
// or is the generated set of motifs, one of each class.
#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/morphology/morphology_json.hpp"
#include "meniscus/morphology/phantom.hpp"
#include "meniscus/morphology/volume_files.hpp"

namespace {

namespace m = meniscus::morphology;

struct Options {
  std::string packing;
  std::filesystem::path out = "phantom";
  double diameter_m = 0.5e-3;
  double voxels_per_diameter = 20;
  double blur_voxels = 0.5;
  double noise = 0.05;
  std::uint64_t seed = 1;
  bool tiff = false;
  bool uint16 = false;
};

int run(const Options& o) {
  const m::PhantomPacking packing =
      o.packing.empty()
          ? m::motif_packing(
                o.diameter_m,
                {m::PhantomMotif::bridge, m::PhantomMotif::split_pair, m::PhantomMotif::open_trimer,
                 m::PhantomMotif::trimer, m::PhantomMotif::open_tetramer, m::PhantomMotif::tetramer,
                 m::PhantomMotif::pentamer, m::PhantomMotif::heptamer},
                0.6)
          : m::read_packing(o.packing);
  double diameter = o.diameter_m;
  if (!o.packing.empty()) {
    double sum = 0;
    for (const auto& sphere : packing.spheres) sum += 2 * sphere.radius_m;
    diameter =
        packing.spheres.empty() ? o.diameter_m : sum / static_cast<double>(packing.spheres.size());
  }
  m::PhantomImaging imaging;
  imaging.voxel_size_m = diameter / o.voxels_per_diameter;
  imaging.blur_voxels = o.blur_voxels;
  imaging.noise = o.noise;
  imaging.seed = o.seed;
  const m::Phantom phantom = m::make_phantom(packing, imaging);

  std::filesystem::create_directories(o.out);
  m::Sidecar sidecar;
  sidecar.file = o.tiff ? "phantom.tif" : "phantom.raw";
  sidecar.shape = phantom.volume.shape;
  sidecar.dtype = o.uint16 ? m::VoxelType::uint16 : m::VoxelType::uint8;
  sidecar.voxel_size_m = imaging.voxel_size_m;
  sidecar.metadata.liquid_content = phantom.liquid_content;
  m::write_volume(o.out / "phantom.json", sidecar, phantom.volume);
  nlohmann::ordered_json truth;
  truth["beads"] = packing.spheres.size();
  truth["liquid_content"] = phantom.liquid_content;
  truth["classes"] = m::classes_json(phantom.truth);
  truth["merged_liquid_fraction"] = phantom.truth.merged_liquid_fraction;
  meniscus::write_file_atomically(o.out / "truth.json", truth.dump(2) + "\n");
  std::cout << fmt::format("wrote {} ({} x {} x {} voxels of {:.3g} m) and {}\n",
                           (o.out / "phantom.json").string(), sidecar.shape.nz, sidecar.shape.ny,
                           sidecar.shape.nx, sidecar.voxel_size_m, (o.out / "truth.json").string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "meniscus_phantom: a phantom tomography volume of wet beads with a known morphology"};
  Options o;
  app.add_option(
      "--packing", o.packing,
      "packing JSON {box_m, contact_angle_rad, spheres: [[x, y, z, r]], bridges: [[i, j, "
      "volume_m3]]}; default: one motif of each class");
  app.add_option("--out", o.out, "output folder")->capture_default_str();
  app.add_option("--diameter", o.diameter_m, "grain diameter of the generated motifs, m")
      ->capture_default_str();
  app.add_option("--voxels-per-diameter", o.voxels_per_diameter)->capture_default_str();
  app.add_option("--blur", o.blur_voxels, "Gaussian blur, voxels")->capture_default_str();
  app.add_option("--noise", o.noise, "noise on each phase's fraction")->capture_default_str();
  app.add_option("--seed", o.seed)->capture_default_str();
  app.add_flag("--tiff", o.tiff, "write a TIFF stack instead of raw voxels");
  app.add_flag("--uint16", o.uint16, "16-bit voxels");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const meniscus::InputError& e) {
    std::cerr << "meniscus_phantom: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "meniscus_phantom: " << e.what() << "\n";
    return 1;
  }
}
