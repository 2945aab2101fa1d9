#include "morphology_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/morphology/cluster_rule.hpp"
#include "meniscus/morphology/toroidal_bridge.hpp"

namespace meniscus::runner {
namespace {

// The wetted caps' half-angles of a bridge at `gap_m` (0 for grains in contact). Near rupture the
// toroidal profile can have no solution at the engine's gap (the engine's rupture distance, Lian
// et al. 1993, is not the toroidal one); the caps then keep the angles they have at contact,
// which is what the bridge wetted while it formed.
std::pair<double, double> cap_angles(double volume_m3, double radius_i, double radius_j,
                                     double gap_m, double contact_angle) {
  try {
    return morphology::half_filling_angles(volume_m3, radius_i, radius_j, std::max(gap_m, 0.0),
                                           contact_angle);
  } catch (const InputError&) {
    return morphology::half_filling_angles(volume_m3, radius_i, radius_j, 0.0, contact_angle);
  }
}

}  // namespace

MorphologySample sample_morphology(const dem::Engine& engine) {
  MorphologySample s;
  const auto& capillary = engine.params().effects.get<dem::Capillary>();
  if (!capillary) return s;  // dry: no liquid (plan_run refuses this)
  const dem::CapillaryParams& liquid = *capillary;
  const dem::Particles& grains = engine.particles();
  std::vector<morphology::BridgeRecord> records;
  std::vector<std::size_t> bridges_on(grains.size(), 0);
  for (const dem::LiquidBridge& b : engine.liquid_bridges()) {
    ++bridges_on[b.grain_i];
    ++bridges_on[b.grain_j];
    morphology::BridgeRecord& r = records.emplace_back();
    r.grain_i = b.grain_i;
    r.grain_j = b.grain_j;
    r.direction_ij = Eigen::Vector3d(b.direction_ij.x(), b.direction_ij.y(), b.direction_ij.z());
    std::tie(r.half_filling_angle_i, r.half_filling_angle_j) =
        cap_angles(liquid.bridge_volume_m3, grains.radius[b.grain_i], grains.radius[b.grain_j],
                   b.gap_m, liquid.contact_angle_rad);
    r.volume_m3 = liquid.bridge_volume_m3;
  }
  const morphology::ClassTable table = morphology::classify_bridges(records, grains.size());
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const morphology::ClassRow& row = table.rows[k];
    s.count[k] = static_cast<double>(row.count);
    s.volume_m3[k] = row.volume_m3;
    s.grains[k] = row.beads * static_cast<double>(row.count);
    s.bridges[k] = row.contacts * static_cast<double>(row.count);
  }
  s.clusters = static_cast<double>(table.morphologies);
  s.liquid_volume_m3 = table.liquid_volume_m3;
  s.merged_volume_m3 = table.merged_liquid_fraction * table.liquid_volume_m3;
  s.bridge_count = static_cast<double>(records.size());
  for (const std::size_t n : bridges_on)
    s.grains_with_bridges[std::min(n, MorphologySample::kMaxBridgesPerGrain)] += 1;
  return s;
}

v1::SimulatedMorphology summarize_morphology(std::span<const MorphologySample> samples,
                                             std::size_t grains) {
  MorphologySample sum;
  for (const MorphologySample& s : samples) {
    for (std::size_t k = 0; k < MorphologySample::kClasses; ++k) {
      sum.count[k] += s.count[k];
      sum.volume_m3[k] += s.volume_m3[k];
      sum.grains[k] += s.grains[k];
      sum.bridges[k] += s.bridges[k];
    }
    sum.clusters += s.clusters;
    sum.liquid_volume_m3 += s.liquid_volume_m3;
    sum.merged_volume_m3 += s.merged_volume_m3;
    sum.bridge_count += s.bridge_count;
    for (std::size_t b = 0; b < s.grains_with_bridges.size(); ++b)
      sum.grains_with_bridges[b] += s.grains_with_bridges[b];
  }
  const double n = static_cast<double>(samples.size());
  v1::SimulatedMorphology out;
  out.set_samples(n);
  if (n == 0) return out;
  for (std::size_t k = 0; k < MorphologySample::kClasses; ++k) {
    v1::MorphologyClass& c = *out.add_classes();
    c.set_name(std::string(morphology::name(morphology::kMorphologyClasses[k])));
    c.set_count(sum.count[k] / n);
    c.set_frequency(sum.clusters > 0 ? sum.count[k] / sum.clusters : 0);
    c.set_volume_m3(sum.volume_m3[k] / n);
    c.set_beads(sum.count[k] > 0 ? sum.grains[k] / sum.count[k] : 0);
    c.set_contacts(sum.count[k] > 0 ? sum.bridges[k] / sum.count[k] : 0);
  }
  out.set_merged_liquid_fraction(
      sum.liquid_volume_m3 > 0 ? sum.merged_volume_m3 / sum.liquid_volume_m3 : 0);
  out.set_bridges_per_grain(grains > 0 ? 2 * sum.bridge_count / n / static_cast<double>(grains)
                                       : 0);
  std::size_t most = 0;  // the largest bin any grain was in
  for (std::size_t b = 0; b < sum.grains_with_bridges.size(); ++b)
    if (sum.grains_with_bridges[b] > 0) most = b;
  for (std::size_t b = 0; b <= most && grains > 0; ++b)
    out.add_bridges_per_grain_distribution(sum.grains_with_bridges[b] / n /
                                           static_cast<double>(grains));
  out.set_liquid_volume_per_bridge_m3(sum.bridge_count > 0 ? sum.liquid_volume_m3 / sum.bridge_count
                                                           : 0);
  return out;
}

}  // namespace meniscus::runner
