#pragma once
// The simulation's liquid clusters: two bridges on the same grain belong to one cluster when their
// wetted caps on that grain overlap, that is when their half-filling angles on that grain add up to
// more than the angle between their directions (Scheel et al., Nature Materials 7, 189, 2008); a
// cluster is a connected set of bridges. A pure function of the bridges, so that the engine hookup
// and the tests call the same code.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "meniscus/morphology/class_table.hpp"

namespace meniscus::morphology {

struct BridgeRecord {
  std::size_t grain_i = 0;
  std::size_t grain_j = 0;
  Eigen::Vector3d direction_ij{1, 0, 0};  // unit, from grain i's centre towards grain j's
  double half_filling_angle_i = 0;        // rad, the wetted cap's half-angle on grain i
  double half_filling_angle_j = 0;        // rad, on grain j
  double volume_m3 = 0;
};

struct Cluster {
  std::vector<std::size_t> bridges;  // indices into the bridge list, ascending
  std::vector<std::size_t> grains;   // grain ids, ascending
  double volume_m3 = 0;
};

// Whether bridges `a` and `b`, both on `grain`, have overlapping wetted caps there.
bool caps_overlap(const BridgeRecord& a, const BridgeRecord& b, std::size_t grain);

// The clusters, ordered by their first bridge.
std::vector<Cluster> find_clusters(std::span<const BridgeRecord> bridges);

// The clusters as liquid bodies (grains wetted, bridges held, volume) for tabulate().
std::vector<LiquidBody> cluster_bodies(std::span<const Cluster> clusters);

// find_clusters, then tabulate: the classes with count, frequency and volume, and
// merged_liquid_fraction.
ClassTable classify_bridges(std::span<const BridgeRecord> bridges, std::size_t grains_in_sample);

}  // namespace meniscus::morphology
