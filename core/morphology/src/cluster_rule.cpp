#include "meniscus/morphology/cluster_rule.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "meniscus/morphology/disjoint_sets.hpp"

namespace meniscus::morphology {

namespace {

// The bridge's direction and cap half-angle seen from `grain` (one of its two grains).
Eigen::Vector3d direction_from(const BridgeRecord& bridge, std::size_t grain) {
  return grain == bridge.grain_i ? bridge.direction_ij : Eigen::Vector3d(-bridge.direction_ij);
}
double cap_angle_on(const BridgeRecord& bridge, std::size_t grain) {
  return grain == bridge.grain_i ? bridge.half_filling_angle_i : bridge.half_filling_angle_j;
}

}  // namespace

bool caps_overlap(const BridgeRecord& a, const BridgeRecord& b, std::size_t grain) {
  const double cosine =
      std::clamp(direction_from(a, grain).dot(direction_from(b, grain)), -1.0, 1.0);
  return cap_angle_on(a, grain) + cap_angle_on(b, grain) > std::acos(cosine);
}

std::vector<Cluster> find_clusters(std::span<const BridgeRecord> bridges) {
  // The bridges on each grain; only pairs that share a grain can merge.
  std::map<std::size_t, std::vector<std::size_t>> on_grain;
  for (std::size_t b = 0; b < bridges.size(); ++b) {
    on_grain[bridges[b].grain_i].push_back(b);
    on_grain[bridges[b].grain_j].push_back(b);
  }
  DisjointSets sets(bridges.size());
  for (const auto& [grain, members] : on_grain) {
    for (std::size_t m = 0; m < members.size(); ++m) {
      for (std::size_t n = m + 1; n < members.size(); ++n) {
        if (caps_overlap(bridges[members[m]], bridges[members[n]], grain)) {
          sets.unite(members[m], members[n]);
        }
      }
    }
  }
  std::map<std::size_t, std::size_t> cluster_of_root;
  std::vector<Cluster> clusters;
  for (std::size_t b = 0; b < bridges.size(); ++b) {
    const auto [it, inserted] = cluster_of_root.try_emplace(sets.find(b), clusters.size());
    if (inserted) clusters.emplace_back();
    Cluster& cluster = clusters[it->second];
    cluster.bridges.push_back(b);
    cluster.grains.push_back(bridges[b].grain_i);
    cluster.grains.push_back(bridges[b].grain_j);
    cluster.volume_m3 += bridges[b].volume_m3;
  }
  for (Cluster& cluster : clusters) {
    std::sort(cluster.grains.begin(), cluster.grains.end());
    cluster.grains.erase(std::unique(cluster.grains.begin(), cluster.grains.end()),
                         cluster.grains.end());
  }
  return clusters;
}

std::vector<LiquidBody> cluster_bodies(std::span<const Cluster> clusters) {
  std::vector<LiquidBody> bodies;
  bodies.reserve(clusters.size());
  for (const Cluster& cluster : clusters) {
    bodies.push_back({cluster.grains.size(), cluster.bridges.size(), cluster.volume_m3});
  }
  return bodies;
}

ClassTable classify_bridges(std::span<const BridgeRecord> bridges, std::size_t grains_in_sample) {
  const std::vector<Cluster> clusters = find_clusters(bridges);
  const std::vector<LiquidBody> bodies = cluster_bodies(clusters);
  return tabulate(bodies, grains_in_sample);
}

}  // namespace meniscus::morphology
