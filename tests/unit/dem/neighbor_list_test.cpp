// The cell-list pair search against brute force across the sliding (Lees-Edwards) boundary, at
// accumulated strains up to 50, for several box shapes and densities (issue 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "dem_test_support.hpp"
#include "meniscus/dem/neighbor_list.hpp"
#include "meniscus/dem/packing.hpp"

namespace meniscus::dem {
namespace {

// Pairs within `range` by testing all 27 images of each pair under Lees-Edwards: the image
// (kx, ky, kz) of r_j is r_j + (kx L_x + ky offset, ky L_y, kz L_z). Independent of
// ShearBox::minimum_image, so it checks that too. Unique when every length exceeds 2 range.
std::vector<std::vector<std::uint32_t>> all_images_reference(const std::vector<Vec3>& r,
                                                             const ShearBox& box, double range) {
  std::vector<std::vector<std::uint32_t>> rows(r.size());
  const Vec3 l = box.length;
  for (std::size_t i = 0; i < r.size(); ++i) {
    for (std::size_t j = i + 1; j < r.size(); ++j) {
      bool near = false;
      for (int ky = -1; ky <= 1 && !near; ++ky) {
        // The shifted image row can lie up to one L_x further: scan kx in [-2, 2].
        for (int kx = -2; kx <= 2 && !near; ++kx) {
          for (int kz = -1; kz <= 1 && !near; ++kz) {
            const Vec3 image =
                r[j] + Vec3(kx * l.x() + ky * box.shear_offset, ky * l.y(), kz * l.z());
            near = (r[i] - image).squaredNorm() < range * range;
          }
        }
      }
      if (near) rows[i].push_back(static_cast<std::uint32_t>(j));
    }
  }
  return rows;
}

// The listed pairs as rows of the lower index (the reference's form), whichever row holds them.
std::vector<std::vector<std::uint32_t>> rows_of(const PairList& list) {
  std::vector<std::vector<std::uint32_t>> rows(list.grains());
  for (std::uint32_t i = 0; i < list.grains(); ++i)
    for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k)
      rows[std::min(i, list.neighbor[k])].push_back(std::max(i, list.neighbor[k]));
  for (auto& row : rows) std::sort(row.begin(), row.end());
  return rows;
}

// Which row holds a pair: the grain above for a pair across the sliding boundary (its y
// separation wraps), else the lower index. Counts the pairs across.
std::size_t expect_rows_own_their_pairs(const PairList& list, const std::vector<Vec3>& r,
                                        const ShearBox& box, const std::string& where) {
  std::size_t across = 0;
  for (std::uint32_t i = 0; i < list.grains(); ++i) {
    for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
      const std::uint32_t j = list.neighbor[k];
      if (std::abs(r[i].y() - r[j].y()) > 0.5 * box.length.y()) {
        ++across;
        EXPECT_GT(r[i].y(), r[j].y()) << "pair " << i << ", " << j << " across: " << where;
      } else {
        EXPECT_LT(i, j) << "pair " << i << ", " << j << ": " << where;
      }
    }
  }
  return across;
}

struct Shape {
  std::string name;
  Vec3 length;  // in units of the range
};

TEST(NeighborList, CellListEqualsBruteForceAcrossTheSlidingBoundary) {
  const double range = 1.0;
  const std::vector<Shape> shapes = {
      {"cubic", {8.3, 8.3, 8.3}},       {"flat", {11.7, 3.2, 9.1}},      {"tall", {3.4, 14.6, 3.1}},
      {"elongated", {19.3, 3.6, 4.05}}, {"minimal", {3.05, 3.05, 3.05}}, {"deep", {4.2, 3.3, 12.5}},
  };
  // Densities: points per range^3 (a dense packing of unit-range spheres is ~1.2).
  const std::vector<double> densities = {0.05, 0.6, 1.5};
  std::vector<double> strains = {0.0, 1e-3, 0.1, 0.37, 0.5, 1.0, 2.718, 7.3, 13.0, 24.9, 50.0};
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t checked_pairs = 0, crossing_pairs = 0;
  for (const Shape& shape : shapes) {
    for (double density : densities) {
      ShearBox box;
      box.length = shape.length * range;
      const std::size_t n =
          std::max<std::size_t>(20, static_cast<std::size_t>(density * box.volume()));
      // Random strains too, and offsets landing exactly on cell boundaries.
      std::vector<double> offsets;
      for (double s : strains) offsets.push_back(std::fmod(s * box.length.y(), box.length.x()));
      for (int k = 0; k < 4; ++k)
        offsets.push_back(std::fmod(50 * unit(rng) * box.length.y(), box.length.x()));
      const CellGrid grid0 = make_cell_grid(box, range);
      for (int c = 1; c < grid0.nx; ++c) offsets.push_back(c * grid0.cell_size.x());
      offsets.push_back(std::nextafter(box.length.x(), 0.0));
      for (double offset : offsets) {
        box.shear_offset = offset;
        std::vector<Vec3> r(n);
        for (std::size_t i = 0; i < n; ++i) {
          r[i] = Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.length);
          // A fifth of the points hug the sliding boundary (y within a range of 0 or L_y).
          if (i % 5 == 0)
            r[i].y() = (i % 10 == 0) ? range * unit(rng)
                                     : box.length.y() - range * unit(rng) * (1 - 1e-12);
          box.wrap(r[i]);
        }
        const CellGrid grid = make_cell_grid(box, range);
        const PairList fast = build_pair_list(r, box, grid, range);
        const PairList brute = build_pair_list_brute_force(r, box, range);
        const auto reference = all_images_reference(r, box, range);
        const std::string where = shape.name + ", density " + std::to_string(density) +
                                  ", offset " + std::to_string(offset);
        ASSERT_EQ(rows_of(brute), reference) << "brute force vs all images: " << where;
        ASSERT_EQ(fast.row_start, brute.row_start) << where;
        ASSERT_EQ(fast.neighbor, brute.neighbor) << where;
        ASSERT_EQ(fast.incoming_start, brute.incoming_start) << where;
        ASSERT_EQ(fast.incoming_pair, brute.incoming_pair) << where;
        // Built on two threads: the same list.
        const PairList on_two = build_pair_list(r, box, grid, range, 2);
        ASSERT_EQ(on_two.row_start, fast.row_start) << "two threads: " << where;
        ASSERT_EQ(on_two.neighbor, fast.neighbor) << "two threads: " << where;
        ASSERT_EQ(on_two.incoming_pair, fast.incoming_pair) << "two threads: " << where;
        checked_pairs += fast.pairs();
        crossing_pairs += expect_rows_own_their_pairs(fast, r, box, where);
      }
    }
  }
  // The test must exercise the sliding boundary.
  EXPECT_GT(checked_pairs, 10000u);
  EXPECT_GT(crossing_pairs, 1000u);
}

// Strain accumulated step by step (ShearBox::advance) rather than set: the offset stays in
// [0, L_x) and the lists still agree after a strain of 50.
TEST(NeighborList, AgreesAfterTheBoxAdvancedToStrainFifty) {
  ShearBox box;
  box.length = Vec3(6.2, 4.7, 5.3);
  box.shear_rate = 1.0;
  const double range = 1.2;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> r(150);
  for (auto& p : r) p = Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.length);
  const double dt = 0.01;
  for (int step = 1; step <= 5000; ++step) {  // strain = shear_rate * dt * steps = 50
    box.advance(dt);
    ASSERT_GE(box.shear_offset, 0);
    ASSERT_LT(box.shear_offset, box.length.x());
    if (step % 250 != 0) continue;
    const PairList fast = build_pair_list(r, box, make_cell_grid(box, range), range);
    const PairList brute = build_pair_list_brute_force(r, box, range);
    ASSERT_EQ(fast.neighbor, brute.neighbor) << "strain " << step * dt;
    ASSERT_EQ(fast.row_start, brute.row_start) << "strain " << step * dt;
  }
  EXPECT_NEAR(box.shear_offset, std::fmod(50 * box.length.y(), box.length.x()), 1e-9);
}

// The engine lists each pair at its own range, r_i + r_j + gap: polydisperse grains (radii
// 0.3-0.5 of the cell size's unit) against the all-images reference, across the boundary.
TEST(NeighborList, PerPairRangeEqualsAllImagesReference) {
  const double gap = 0.1, r_max = 0.5;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t checked = 0, dropped_by_radius = 0;
  for (const double offset : {0.0, 0.37, 2.9, 5.05}) {
    ShearBox box;
    box.length = Vec3(7.3, 5.2, 4.1);
    box.shear_offset = offset;
    std::vector<Vec3> r(160);
    std::vector<double> radius(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      r[i] = Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.length);
      if (i % 4 == 0) r[i].y() = 0.6 * unit(rng);  // near the sliding boundary
      box.wrap(r[i]);
      radius[i] = 0.3 + 0.2 * unit(rng);
    }
    const PairList fast =
        build_pair_list(r, radius, box, make_cell_grid(box, 2 * r_max + gap), gap);
    const PairList brute = build_pair_list_brute_force(r, radius, box, gap);
    ASSERT_EQ(fast.row_start, brute.row_start) << "offset " << offset;
    ASSERT_EQ(fast.neighbor, brute.neighbor) << "offset " << offset;
    ASSERT_EQ(fast.incoming_pair, brute.incoming_pair) << "offset " << offset;
    const PairList on_two =
        build_pair_list(r, radius, box, make_cell_grid(box, 2 * r_max + gap), gap, 2);
    ASSERT_EQ(on_two.neighbor, fast.neighbor) << "two threads, offset " << offset;
    ASSERT_EQ(on_two.row_start, fast.row_start) << "two threads, offset " << offset;
    // Independent check: a pair is listed iff one of its images is within r_i + r_j + gap.
    const auto wide = all_images_reference(r, box, 2 * r_max + gap);
    const auto rows = rows_of(fast);
    for (std::size_t i = 0; i < r.size(); ++i) {
      for (std::uint32_t j : wide[i]) {
        const Vec3 d = box.minimum_image(r[i] - r[j]);
        const bool within = d.norm() < radius[i] + radius[j] + gap;
        const bool listed = std::find(rows[i].begin(), rows[i].end(), j) != rows[i].end();
        EXPECT_EQ(listed, within) << "pair " << i << ", " << j << ", offset " << offset;
        dropped_by_radius += within ? 0 : 1;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500u);
  EXPECT_GT(dropped_by_radius, 50u);  // the per-pair range must make a difference
}

TEST(NeighborList, MinimumImageAndWrapFollowLeesEdwards) {
  ShearBox box;
  box.length = Vec3(10, 8, 6);
  box.shear_offset = 3.5;
  // A point just above the top re-enters at the bottom shifted back by the offset in x.
  Vec3 r(2.0, 8.5, 1.0);
  box.wrap(r);
  EXPECT_NEAR(r.x(), 10 + 2.0 - 3.5, 1e-12);
  EXPECT_NEAR(r.y(), 0.5, 1e-12);
  EXPECT_NEAR(r.z(), 1.0, 1e-12);
  // Separation across the top: the image of j below (y - L_y) sits at x - offset... so
  // r_i - r_j with r_i near the top and r_j near the bottom.
  const Vec3 top(5.0, 7.9, 3.0), bottom(1.6, 0.1, 3.0);
  // bottom's image above the top: (1.6 + 3.5, 8.1, 3.0), 0.1 away in x and 0.2 in y.
  const Vec3 d = box.minimum_image(top - bottom);
  EXPECT_NEAR(d.x(), 5.0 - 5.1, 1e-12);
  EXPECT_NEAR(d.y(), -0.2, 1e-12);
  EXPECT_NEAR(d.z(), 0.0, 1e-12);
  EXPECT_THROW(make_cell_grid(box, 2.5), std::exception);  // L_z = 6 < 3 ranges
}

// In the engine: a sheared granular gas (constant volume, inelastic, frictional) to strain 50,
// checked every strain 2.5: the contacts the engine sees through its Verlet list (measure()
// walks the list) are all the contacts a brute-force search finds across the sliding boundary,
// and the grains stay wrapped in the cell.
TEST(NeighborList, EngineSeesEveryContactWhileShearedToStrainFifty) {
  const GrainParams spec = testing::millimetre_grains(120);
  Packing packing = random_packing(spec, 0.35, 3);
  testing::FixedBoxMaterial mat;
  mat.young_modulus_pa = 1e7;
  mat.friction = 0.5;
  mat.damping_ratio = 0.2;
  // Impacts at ~gamma_dot d = 0.1 m/s last ~1e-4 s; 40 steps per contact.
  const double rate = 100, dt = 2.5e-6;
  auto params = testing::fixed_box_params(spec.count, mat, dt, 0.1 * spec.diameter_m);
  params.grains.polydispersity = spec.polydispersity;
  auto engine = make_engine(params, packing.grains, packing.box);
  engine->set_phase(Phase::kShear);
  engine->set_shear_rate(rate);
  const std::uint64_t per_check = static_cast<std::uint64_t>(2.5 / (rate * dt));
  int contacts_seen = 0;
  for (int check = 1; check <= 20; ++check) {
    engine->advance(per_check);
    const Particles& p = engine->particles();
    const ShearBox& box = engine->box();
    int contacts = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_TRUE(p.position[i].x() >= 0 && p.position[i].x() < box.length.x());
      ASSERT_TRUE(p.position[i].y() >= 0 && p.position[i].y() < box.length.y());
      ASSERT_TRUE(p.position[i].z() >= 0 && p.position[i].z() < box.length.z());
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const double reach = p.radius[i] + p.radius[j];
        if (box.minimum_image(p.position[i] - p.position[j]).squaredNorm() < reach * reach)
          ++contacts;
      }
    }
    contacts_seen += contacts;
    const double strain = engine->clock().strain;
    ASSERT_NEAR(engine->measure().coordination, 2.0 * contacts / p.size(), 1e-12)
        << "strain " << strain;
    // The offset is the accumulated strain times L_y, modulo L_x (compared on the circle).
    const double drift =
        std::abs(box.shear_offset - std::fmod(strain * box.length.y(), box.length.x()));
    ASSERT_LT(std::min(drift, box.length.x() - drift), 1e-9 * box.length.x())
        << "strain " << strain;
    ASSERT_LT(engine->measure().max_overlap_over_d, 0.05) << "strain " << strain;
  }
  EXPECT_NEAR(engine->clock().strain, 50.0, 1e-6);
  EXPECT_GT(contacts_seen, 20);  // collisions did happen at the checks
}

// The slowest axis of the cell index (the threads' slabs are cut across it): y, unless another
// axis has at least 3/2 as many cells; a cell slightly compressed in y keeps y.
TEST(NeighborList, CellIndexRunsSlowestAlongAMuchLongerAxis) {
  const auto order_of = [](const Vec3& length) {
    ShearBox box;
    box.length = length;
    return make_cell_grid(box, 1.0).order;
  };
  using Order = std::array<int, 3>;
  EXPECT_EQ(order_of({9.5, 9.5, 9.5}), (Order{1, 2, 0}));     // cubic: y, z, x
  EXPECT_EQ(order_of({10.5, 8.5, 10.5}), (Order{1, 2, 0}));   // y compressed by a fifth
  EXPECT_EQ(order_of({38.2, 19.1, 19.1}), (Order{0, 1, 2}));  // the 4 x 2 x 2 bench box: x
  EXPECT_EQ(order_of({9.5, 6.5, 19.1}), (Order{2, 1, 0}));    // long in z
  // The index covers the cells once, consecutive along the fastest axis.
  ShearBox box;
  box.length = Vec3(12.5, 4.5, 5.5);
  const CellGrid grid = make_cell_grid(box, 1.0);
  std::vector<int> seen(static_cast<std::size_t>(grid.nx * grid.ny * grid.nz), 0);
  for (int cx = 0; cx < grid.nx; ++cx)
    for (int cy = 0; cy < grid.ny; ++cy)
      for (int cz = 0; cz < grid.nz; ++cz)
        ++seen.at(static_cast<std::size_t>(grid.index(cx, cy, cz)));
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }));
  EXPECT_EQ(grid.index(0, 0, 1), grid.index(0, 0, 0) + 1);  // x slowest, then y, z fastest
  EXPECT_EQ(grid.index(1, 0, 0), grid.ny * grid.nz);
}

// The grains' order for the pair loop: a permutation, sorted by cell, by index within a cell.
TEST(NeighborList, CellOrderIsAStableSortByCell) {
  ShearBox box;
  box.length = Vec3(6.2, 4.7, 5.3);
  const CellGrid grid = make_cell_grid(box, 1.2);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> r(500);
  for (auto& p : r) p = Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.length);
  const std::vector<std::uint32_t> order = cell_order(r, grid);
  ASSERT_EQ(order.size(), r.size());
  std::vector<bool> seen(r.size(), false);
  for (std::size_t k = 0; k < order.size(); ++k) {
    ASSERT_LT(order[k], r.size());
    ASSERT_FALSE(seen[order[k]]) << "grain " << order[k] << " twice";
    seen[order[k]] = true;
    if (k == 0) continue;
    const int before = grid.index_of(r[order[k - 1]]), here = grid.index_of(r[order[k]]);
    ASSERT_LE(before, here) << "position " << k;
    if (before == here) {
      EXPECT_LT(order[k - 1], order[k]) << "position " << k;
    }
  }
}

}  // namespace
}  // namespace meniscus::dem
