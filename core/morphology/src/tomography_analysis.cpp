#include "meniscus/morphology/tomography_analysis.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

namespace meniscus::morphology {

namespace {

struct BodyScan {
  std::size_t voxels = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<std::size_t> beads;
  bool touches_face = false;
};

double mean_diameter_voxels(const std::vector<Bead>& beads) {
  double sum = 0;
  std::size_t whole = 0;
  for (const Bead& bead : beads) {
    if (bead.cut) continue;
    sum += 2 * bead.radius_voxels;
    ++whole;
  }
  if (whole > 0) return sum / static_cast<double>(whole);
  for (const Bead& bead : beads) sum += 2 * bead.radius_voxels;
  return beads.empty() ? 0 : sum / static_cast<double>(beads.size());
}

}  // namespace

TomographyMorphology analyse_volume(const PhaseVolume& volume, const AnalysisOptions& options) {
  const VolumeShape& shape = volume.shape;
  const double voxel_volume = volume.voxel_size_m * volume.voxel_size_m * volume.voxel_size_m;
  TomographyMorphology out;
  out.source = volume.source;
  out.metadata = volume.metadata;
  out.warnings = volume.warnings;
  out.separation = separate_beads(volume, options.beads);
  const std::vector<Bead>& beads = out.separation.beads;
  const auto inside = [&](const Eigen::Vector3d& p) {
    return in_region(volume.metadata.region, shape, volume.voxel_size_m, p.z(), p.y(), p.x());
  };

  const double diameter = mean_diameter_voxels(beads);
  out.mean_diameter_m = diameter * volume.voxel_size_m;
  out.voxels_per_diameter = diameter;
  for (const Bead& bead : beads) out.beads += inside(bead.centre_voxels) ? 1 : 0;

  // The liquid content over the region's voxels.
  double liquid_voxels = 0;
  double bead_voxels = 0;
  for (std::size_t z = 0; z < shape.nz; ++z) {
    for (std::size_t y = 0; y < shape.ny; ++y) {
      for (std::size_t x = 0; x < shape.nx; ++x) {
        const Phase phase = volume.phases[shape.index(z, y, x)];
        if (phase == Phase::air) continue;
        if (!in_region(volume.metadata.region, shape, volume.voxel_size_m,
                       static_cast<double>(z) + 0.5, static_cast<double>(y) + 0.5,
                       static_cast<double>(x) + 0.5)) {
          continue;
        }
        (phase == Phase::liquid ? liquid_voxels : bead_voxels) += 1;
      }
    }
  }
  out.liquid_content = bead_voxels > 0 ? liquid_voxels / bead_voxels : 0;

  // Liquid bodies and the beads each touches (across a face).
  std::vector<std::uint8_t> liquid(shape.voxels());
  for (std::size_t i = 0; i < liquid.size(); ++i) liquid[i] = volume.phases[i] == Phase::liquid;
  const Components bodies = label_components(liquid, shape, options.liquid_connectivity);
  std::vector<BodyScan> scans(bodies.count);
  const auto faces = neighbour_offsets(Connectivity::faces);
  for (std::size_t z = 0; z < shape.nz; ++z) {
    for (std::size_t y = 0; y < shape.ny; ++y) {
      for (std::size_t x = 0; x < shape.nx; ++x) {
        const std::size_t here = shape.index(z, y, x);
        if (bodies.labels[here] == 0) continue;
        BodyScan& scan = scans[bodies.labels[here] - 1];
        ++scan.voxels;
        scan.sum += Eigen::Vector3d(static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5,
                                    static_cast<double>(z) + 0.5);
        if (on_face(shape, z, y, x)) scan.touches_face = true;
        for_each_neighbour(shape, z, y, x, faces, [&](std::size_t there) {
          const std::uint32_t bead = out.separation.labels[there];
          if (bead != 0) scan.beads.push_back(bead - 1);
        });
      }
    }
  }

  const double contact_gap = std::max(1.5, options.contact_gap_fraction * diameter);
  std::vector<LiquidBody> classed;
  std::size_t touching_faces = 0;
  std::size_t irregular = 0;
  for (BodyScan& scan : scans) {
    if (scan.voxels < options.min_body_voxels) {
      ++out.specks;
      continue;
    }
    std::sort(scan.beads.begin(), scan.beads.end());
    scan.beads.erase(std::unique(scan.beads.begin(), scan.beads.end()), scan.beads.end());
    MeasuredBody body;
    body.voxels = scan.voxels;
    body.volume_m3 = static_cast<double>(scan.voxels) * voxel_volume;
    body.beads = scan.beads;
    body.touches_face = scan.touches_face;
    for (std::size_t a = 0; a < body.beads.size(); ++a) {
      for (std::size_t b = a + 1; b < body.beads.size(); ++b) {
        const Bead& first = beads[body.beads[a]];
        const Bead& second = beads[body.beads[b]];
        const double gap = (first.centre_voxels - second.centre_voxels).norm() -
                           first.radius_voxels - second.radius_voxels;
        if (gap < contact_gap) ++body.contacts;
      }
    }
    body.morphology = classify(body.beads.size(), body.contacts);
    const bool counted = inside(scan.sum / static_cast<double>(scan.voxels));
    if (counted) {
      classed.push_back({body.beads.size(), body.contacts, body.volume_m3});
      touching_faces += body.touches_face ? 1 : 0;
      irregular += body.morphology == MorphologyClass::irregular ? 1 : 0;
    }
    out.bodies.push_back(std::move(body));
  }
  out.table = tabulate(classed, out.beads);

  if (!beads.empty() && diameter < options.min_voxels_per_diameter) {
    out.warnings.push_back(fmt::format(
        "only {:.1f} voxels per bead diameter (at least {:.0f} wanted): bridges thinner than a "
        "voxel are lost and nearby ones may merge",
        diameter, options.min_voxels_per_diameter));
  }
  if (out.specks > 0) {
    out.warnings.push_back(fmt::format("{} liquid specks under {} voxels left out", out.specks,
                                       options.min_body_voxels));
  }
  if (out.table.unattached > 0) {
    out.warnings.push_back(fmt::format(
        "{} liquid bodies wet no bead-bead contact (drops on one bead, or liquid in the air): "
        "no class, {:.3g} m^3",
        out.table.unattached, out.table.unattached_volume_m3));
  }
  if (touching_faces > 0) {
    out.warnings.push_back(fmt::format(
        "{} liquid bodies touch a face of the volume: their class may be cut short (a region of "
        "interest away from the faces avoids it)",
        touching_faces));
  }
  if (irregular > 0) {
    out.warnings.push_back(fmt::format(
        "{} liquid bodies touch beads away from their contacts (class irregular)", irregular));
  }
  return out;
}

}  // namespace meniscus::morphology
