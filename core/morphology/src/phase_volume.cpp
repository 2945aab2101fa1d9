#include "meniscus/morphology/phase_volume.hpp"

#include <cmath>

namespace meniscus::morphology {

namespace {

struct RegionTest {
  const VolumeShape& shape;
  double voxel_size_m;
  double z, y, x;
  bool operator()(std::monostate) const { return true; }
  bool operator()(const AnnulusRegion& annulus) const {
    const auto axis = annulus.axis_yx_m.value_or(
        std::array<double, 2>{static_cast<double>(shape.ny) * voxel_size_m / 2,
                              static_cast<double>(shape.nx) * voxel_size_m / 2});
    const double r = std::hypot(y * voxel_size_m - axis[0], x * voxel_size_m - axis[1]);
    return r >= annulus.inner_fraction * annulus.rp_m && r <= annulus.outer_fraction * annulus.rp_m;
  }
  bool operator()(const BoxRegion& box) const {
    const std::array<double, 3> point{z, y, x};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (point[axis] < static_cast<double>(box.min_zyx[axis]) ||
          point[axis] >= static_cast<double>(box.max_zyx[axis])) {
        return false;
      }
    }
    return true;
  }
};

}  // namespace

bool in_region(const RegionOfInterest& region, const VolumeShape& shape, double voxel_size_m,
               double z, double y, double x) {
  return std::visit(RegionTest{shape, voxel_size_m, z, y, x}, region);
}

}  // namespace meniscus::morphology
