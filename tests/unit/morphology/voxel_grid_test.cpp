// The voxel operations against brute force on small volumes.
#include "meniscus/morphology/voxel_grid.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace meniscus::morphology {
namespace {

TEST(DistanceTransform, IsExactAgainstBruteForce) {
  const VolumeShape shape{7, 9, 11};
  std::mt19937 random(7);
  std::vector<std::uint8_t> inside(shape.voxels());
  for (auto& v : inside) v = random() % 5 != 0;  // one voxel in five outside
  const std::vector<double> fast = squared_distance_to_outside(inside, shape);
  for (std::size_t z = 0; z < shape.nz; ++z)
    for (std::size_t y = 0; y < shape.ny; ++y)
      for (std::size_t x = 0; x < shape.nx; ++x) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < shape.nz; ++c)
          for (std::size_t b = 0; b < shape.ny; ++b)
            for (std::size_t a = 0; a < shape.nx; ++a) {
              if (inside[shape.index(c, b, a)]) continue;
              const double dz = double(c) - double(z), dy = double(b) - double(y),
                           dx = double(a) - double(x);
              best = std::min(best, dz * dz + dy * dy + dx * dx);
            }
        ASSERT_DOUBLE_EQ(fast[shape.index(z, y, x)], best) << z << " " << y << " " << x;
      }
}

TEST(DistanceTransform, BeyondTheFacesIsInside) {
  const VolumeShape shape{1, 1, 5};
  const std::vector<std::uint8_t> inside{1, 1, 1, 1, 0};
  const auto d = squared_distance_to_outside(inside, shape);
  EXPECT_EQ(d, (std::vector<double>{16, 9, 4, 1, 0}));
  const auto none = squared_distance_to_outside({1, 1}, VolumeShape{1, 1, 2});
  EXPECT_EQ(none[0], std::numeric_limits<double>::infinity());
}

TEST(Components, FacesAndNeighboursDifferOnADiagonal) {
  const VolumeShape shape{2, 2, 2};
  std::vector<std::uint8_t> mask(8, 0);
  mask[shape.index(0, 0, 0)] = 1;
  mask[shape.index(1, 1, 1)] = 1;  // a corner away
  mask[shape.index(0, 1, 1)] = 1;  // an edge away from the first, a face from the second
  const Components faces = label_components(mask, shape, Connectivity::faces);
  EXPECT_EQ(faces.count, 2u);
  EXPECT_EQ(faces.labels[shape.index(0, 0, 0)], 1u);
  EXPECT_EQ(faces.labels[shape.index(0, 1, 1)], 2u);
  EXPECT_EQ(faces.labels[shape.index(1, 1, 1)], 2u);
  EXPECT_EQ(label_components(mask, shape, Connectivity::neighbours).count, 1u);
  EXPECT_EQ(neighbour_offsets(Connectivity::faces).size(), 6u);
  EXPECT_EQ(neighbour_offsets(Connectivity::neighbours).size(), 26u);
}

}  // namespace
}  // namespace meniscus::morphology
