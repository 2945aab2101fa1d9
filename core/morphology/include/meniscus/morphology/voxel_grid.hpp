#pragma once
// The voxel operations the analysis is built from: an exact Euclidean distance transform and
// connected-component labelling. Hand-written (a few dozen lines each) because Debian 12's image
// libraries do not fit: VIGRA 1.11.1 does not compile as C++20 (std::allocator::rebind and
// construct are gone), ITK is ~50 packages and minutes of template compilation per file on two
// cores, OpenCV's distance transform is 2D only.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "meniscus/morphology/phase_volume.hpp"

namespace meniscus::morphology {

// Squared distance, in voxels, from each voxel of `inside` (non-zero) to the nearest voxel
// outside it; 0 outside. Exact (Felzenszwalb & Huttenlocher, Theory of Computing 8, 2012).
// Beyond the volume's faces counts as inside, so that a bead cut by a face keeps its centre.
std::vector<double> squared_distance_to_outside(const std::vector<std::uint8_t>& inside,
                                                const VolumeShape& shape);

enum class Connectivity {
  faces = 6,       // voxels that share a face
  neighbours = 26  // voxels that share a face, an edge or a corner
};

// The neighbour offsets of a connectivity, as {dz, dy, dx}.
std::vector<std::array<int, 3>> neighbour_offsets(Connectivity connectivity);

// Calls visit(index) for each voxel at one of `offsets` from (z, y, x) that lies in the volume.
template <typename Visit>
void for_each_neighbour(const VolumeShape& shape, std::size_t z, std::size_t y, std::size_t x,
                        const std::vector<std::array<int, 3>>& offsets, Visit&& visit) {
  for (const auto& o : offsets) {
    const auto nz = static_cast<std::ptrdiff_t>(z) + o[0];
    const auto ny = static_cast<std::ptrdiff_t>(y) + o[1];
    const auto nx = static_cast<std::ptrdiff_t>(x) + o[2];
    if (nz < 0 || ny < 0 || nx < 0 || nz >= static_cast<std::ptrdiff_t>(shape.nz) ||
        ny >= static_cast<std::ptrdiff_t>(shape.ny) ||
        nx >= static_cast<std::ptrdiff_t>(shape.nx)) {
      continue;
    }
    visit(shape.index(static_cast<std::size_t>(nz), static_cast<std::size_t>(ny),
                      static_cast<std::size_t>(nx)));
  }
}

// Whether (z, y, x) lies on a face of the volume.
inline bool on_face(const VolumeShape& shape, std::size_t z, std::size_t y, std::size_t x) {
  return z == 0 || y == 0 || x == 0 || z + 1 == shape.nz || y + 1 == shape.ny || x + 1 == shape.nx;
}

struct Components {
  std::vector<std::uint32_t> labels;  // 0 outside the mask, else 1..count
  std::uint32_t count = 0;
};

// Connected components of the non-zero voxels of `mask`, numbered in the order of their first
// voxel.
Components label_components(const std::vector<std::uint8_t>& mask, const VolumeShape& shape,
                            Connectivity connectivity);

}  // namespace meniscus::morphology
