#include "meniscus/morphology/bead_separation.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

#include "meniscus/common/constants.hpp"
#include "meniscus/morphology/voxel_grid.hpp"

namespace meniscus::morphology {

namespace {

struct Coordinates {
  std::size_t z, y, x;
};

Coordinates coordinates_of(std::size_t index, const VolumeShape& shape) {
  return {index / (shape.ny * shape.nx), (index / shape.nx) % shape.ny, index % shape.nx};
}

Eigen::Vector3d centre_of(std::size_t index, const VolumeShape& shape) {
  const Coordinates c = coordinates_of(index, shape);
  return {static_cast<double>(c.x) + 0.5, static_cast<double>(c.y) + 0.5,
          static_cast<double>(c.z) + 0.5};
}

// The neighbours of the voxel at `index` (voxel_grid's for_each_neighbour by index).
template <typename Visit>
void for_each_neighbour(std::size_t index, const VolumeShape& shape,
                        const std::vector<std::array<int, 3>>& offsets, Visit&& visit) {
  const Coordinates c = coordinates_of(index, shape);
  morphology::for_each_neighbour(shape, c.z, c.y, c.x, offsets, std::forward<Visit>(visit));
}

bool on_face(std::size_t index, const VolumeShape& shape) {
  const Coordinates c = coordinates_of(index, shape);
  return morphology::on_face(shape, c.z, c.y, c.x);
}

// The seeds: local maxima of the depth, deep enough and apart, strongest first; then one more
// in each solid region that got none (a sliver of a bead at a face).
std::vector<std::size_t> find_seeds(const std::vector<double>& depth,
                                    const std::vector<std::uint8_t>& solid,
                                    const VolumeShape& shape,
                                    const BeadSeparationOptions& options) {
  const double deepest = std::sqrt(*std::max_element(depth.begin(), depth.end()));
  const double min_depth = options.min_seed_depth * deepest;
  const double min_spacing = options.min_seed_spacing * deepest;
  const auto around = neighbour_offsets(Connectivity::neighbours);
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (!solid[i] || std::sqrt(depth[i]) < min_depth) continue;
    bool highest = true;
    for_each_neighbour(i, shape, around,
                       [&](std::size_t n) { highest = highest && depth[n] <= depth[i]; });
    if (highest) candidates.push_back(i);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
  std::vector<std::size_t> seeds;
  for (const std::size_t candidate : candidates) {
    const Eigen::Vector3d here = centre_of(candidate, shape);
    const bool apart = std::none_of(seeds.begin(), seeds.end(), [&](std::size_t seed) {
      return (centre_of(seed, shape) - here).norm() < min_spacing;
    });
    if (apart) seeds.push_back(candidate);
  }
  const Components regions = label_components(solid, shape, Connectivity::faces);
  std::vector<std::size_t> deepest_of_region(regions.count + 1, depth.size());
  std::vector<bool> seeded(regions.count + 1, false);
  for (const std::size_t seed : seeds) seeded[regions.labels[seed]] = true;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const std::uint32_t region = regions.labels[i];
    if (region == 0 || seeded[region]) continue;
    std::size_t& best = deepest_of_region[region];
    if (best == depth.size() || depth[i] > depth[best]) best = i;
  }
  for (std::uint32_t region = 1; region <= regions.count; ++region) {
    if (!seeded[region]) seeds.push_back(deepest_of_region[region]);
  }
  return seeds;
}

}  // namespace

BeadSeparation separate_beads(const PhaseVolume& volume, const BeadSeparationOptions& options) {
  const VolumeShape& shape = volume.shape;
  std::vector<std::uint8_t> solid(shape.voxels());
  for (std::size_t i = 0; i < solid.size(); ++i) solid[i] = volume.phases[i] == Phase::bead;
  BeadSeparation out;
  out.labels.assign(shape.voxels(), 0);
  if (std::find(solid.begin(), solid.end(), 1) == solid.end()) return out;

  const std::vector<double> depth = squared_distance_to_outside(solid, shape);
  const std::vector<std::size_t> seeds = find_seeds(depth, solid, shape, options);

  // Flood from the seeds, deepest voxels first: each solid voxel takes the label of the first
  // flood to reach it, so floods meet where the depth is least, at the necks between beads.
  struct Front {
    double depth;
    std::size_t order;
    std::size_t index;
    std::uint32_t label;
    bool operator<(const Front& other) const {
      return depth != other.depth ? depth < other.depth : order > other.order;
    }
  };
  std::priority_queue<Front> front;
  std::size_t order = 0;
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    front.push({depth[seeds[s]], order++, seeds[s], static_cast<std::uint32_t>(s + 1)});
  }
  const auto faces = neighbour_offsets(Connectivity::faces);
  while (!front.empty()) {
    const Front top = front.top();
    front.pop();
    if (out.labels[top.index] != 0) continue;
    out.labels[top.index] = top.label;
    for_each_neighbour(top.index, shape, faces, [&](std::size_t n) {
      if (solid[n] && out.labels[n] == 0) front.push({depth[n], order++, n, top.label});
    });
  }

  out.beads.resize(seeds.size());
  std::vector<Eigen::Vector3d> sums(seeds.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < out.labels.size(); ++i) {
    if (out.labels[i] == 0) continue;
    const std::size_t b = out.labels[i] - 1;
    ++out.beads[b].voxels;
    sums[b] += centre_of(i, shape);
    if (on_face(i, shape)) out.beads[b].cut = true;
  }
  for (std::size_t b = 0; b < seeds.size(); ++b) {
    Bead& bead = out.beads[b];
    if (bead.cut) {
      // A voxel's depth is measured between voxel centres: the surface lies half a voxel further.
      bead.centre_voxels = centre_of(seeds[b], shape);
      bead.radius_voxels = std::sqrt(depth[seeds[b]]) + 0.5;
    } else {
      bead.centre_voxels = sums[b] / static_cast<double>(bead.voxels);
      bead.radius_voxels = std::cbrt(3.0 * static_cast<double>(bead.voxels) / (4.0 * kPi));
    }
  }
  return out;
}

}  // namespace meniscus::morphology
