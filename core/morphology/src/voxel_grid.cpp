#include "meniscus/morphology/voxel_grid.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>

#include "meniscus/morphology/disjoint_sets.hpp"

namespace meniscus::morphology {

namespace {

constexpr double kFar = std::numeric_limits<double>::infinity();

// One line of the separable transform: d[q] = min over p of (q - p)^2 + f[p], by the lower
// envelope of the parabolas rooted at the finite samples.
void transform_line(const std::vector<double>& f, std::vector<double>& d,
                    std::vector<std::size_t>& v, std::vector<double>& z) {
  const std::size_t n = f.size();
  std::ptrdiff_t k = -1;  // the last parabola of the envelope
  for (std::size_t q = 0; q < n; ++q) {
    if (f[q] == kFar) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kFar;
      z[1] = kFar;
      continue;
    }
    const double root_q = f[q] + static_cast<double>(q) * static_cast<double>(q);
    double s = 0;
    while (true) {  // z[0] = -inf ends the loop at k = 0
      const auto p = static_cast<double>(v[static_cast<std::size_t>(k)]);
      s = (root_q - (f[v[static_cast<std::size_t>(k)]] + p * p)) /
          (2 * (static_cast<double>(q) - p));
      if (s > z[static_cast<std::size_t>(k)]) break;
      --k;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
    z[static_cast<std::size_t>(k) + 1] = kFar;
  }
  if (k < 0) {
    std::fill(d.begin(), d.end(), kFar);
    return;
  }
  std::size_t j = 0;
  for (std::size_t q = 0; q < n; ++q) {
    while (z[j + 1] < static_cast<double>(q)) ++j;
    const double offset = static_cast<double>(q) - static_cast<double>(v[j]);
    d[q] = offset * offset + f[v[j]];
  }
}

}  // namespace

std::vector<double> squared_distance_to_outside(const std::vector<std::uint8_t>& inside,
                                                const VolumeShape& shape) {
  std::vector<double> distance(shape.voxels());
  for (std::size_t i = 0; i < distance.size(); ++i) distance[i] = inside[i] ? kFar : 0.0;
  const std::array<std::size_t, 3> extent{shape.nz, shape.ny, shape.nx};
  const std::array<std::size_t, 3> stride{shape.ny * shape.nx, shape.nx, 1};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const std::size_t n = extent[axis];
    std::vector<double> f(n), d(n), z(n + 1);
    std::vector<std::size_t> v(n);
    // Every line along `axis`: its first voxel runs over the other two axes.
    for (std::size_t start = 0; start < distance.size(); ++start) {
      if ((start / stride[axis]) % n != 0) continue;
      for (std::size_t q = 0; q < n; ++q) f[q] = distance[start + q * stride[axis]];
      transform_line(f, d, v, z);
      for (std::size_t q = 0; q < n; ++q) distance[start + q * stride[axis]] = d[q];
    }
  }
  return distance;
}

std::vector<std::array<int, 3>> neighbour_offsets(Connectivity connectivity) {
  std::vector<std::array<int, 3>> offsets;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int steps = std::abs(dz) + std::abs(dy) + std::abs(dx);
        if (steps == 0 || (connectivity == Connectivity::faces && steps > 1)) continue;
        offsets.push_back({dz, dy, dx});
      }
    }
  }
  return offsets;
}

Components label_components(const std::vector<std::uint8_t>& mask, const VolumeShape& shape,
                            Connectivity connectivity) {
  // Each voxel joins its already-scanned neighbours (those before it in memory order).
  std::vector<std::array<int, 3>> backward;
  for (const auto& o : neighbour_offsets(connectivity)) {
    if (o[0] < 0 || (o[0] == 0 && (o[1] < 0 || (o[1] == 0 && o[2] < 0)))) backward.push_back(o);
  }
  DisjointSets sets(mask.size());
  for (std::size_t z = 0; z < shape.nz; ++z) {
    for (std::size_t y = 0; y < shape.ny; ++y) {
      for (std::size_t x = 0; x < shape.nx; ++x) {
        const std::size_t here = shape.index(z, y, x);
        if (!mask[here]) continue;
        for_each_neighbour(shape, z, y, x, backward, [&](std::size_t there) {
          if (mask[there]) sets.unite(here, there);
        });
      }
    }
  }
  Components components;
  components.labels.assign(mask.size(), 0);
  std::vector<std::uint32_t> label_of_root(mask.size(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    std::uint32_t& label = label_of_root[sets.find(i)];
    if (label == 0) label = ++components.count;
    components.labels[i] = label;
  }
  return components;
}

}  // namespace meniscus::morphology
