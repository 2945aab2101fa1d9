// The tomography analysis on phantoms with a known answer: every motif's class at 20 voxels per
// diameter, the class frequencies at 10, and the liquid content against the phantom's partial
// volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "meniscus/morphology/phantom.hpp"
#include "meniscus/morphology/tomography_analysis.hpp"

namespace meniscus::morphology {
namespace {

constexpr double kDiameter = 0.5e-3;

const std::vector<PhantomMotif> kEveryMotif = {
    PhantomMotif::bridge,   PhantomMotif::split_pair,    PhantomMotif::open_trimer,
    PhantomMotif::trimer,   PhantomMotif::open_tetramer, PhantomMotif::tetramer,
    PhantomMotif::pentamer, PhantomMotif::heptamer};

struct Imaged {
  PhantomPacking packing;
  Phantom phantom;
  TomographyMorphology measured;
};

Imaged image(double voxels_per_diameter, std::uint64_t seed = 1) {
  Imaged out;
  out.packing = motif_packing(kDiameter, kEveryMotif, 0.6);
  PhantomImaging imaging;
  imaging.voxel_size_m = kDiameter / voxels_per_diameter;
  imaging.seed = seed;
  out.phantom = make_phantom(out.packing, imaging);
  out.measured = analyse_volume(out.phantom.volume);
  return out;
}

// The phantom's sphere under each measured bead (nearest centre).
std::vector<std::size_t> sphere_of_bead(const Imaged& imaged) {
  std::vector<std::size_t> spheres;
  const double h = imaged.phantom.volume.voxel_size_m;
  for (const Bead& bead : imaged.measured.separation.beads) {
    const Eigen::Vector3d at = bead.centre_voxels * h;
    std::size_t best = 0;
    for (std::size_t s = 1; s < imaged.packing.spheres.size(); ++s) {
      if ((imaged.packing.spheres[s].centre_m - at).norm() <
          (imaged.packing.spheres[best].centre_m - at).norm()) {
        best = s;
      }
    }
    spheres.push_back(best);
  }
  return spheres;
}

TEST(PhantomAnalysis, EveryBeadAndEveryClusterAtTwentyVoxelsPerDiameter) {
  const Imaged imaged = image(20);
  const TomographyMorphology& m = imaged.measured;
  ASSERT_EQ(m.beads, imaged.packing.spheres.size());
  EXPECT_NEAR(m.voxels_per_diameter, 20, 0.5);
  // Each sphere found once, its centre within a voxel.
  const std::vector<std::size_t> spheres = sphere_of_bead(imaged);
  EXPECT_EQ(std::set<std::size_t>(spheres.begin(), spheres.end()).size(), spheres.size());
  for (std::size_t b = 0; b < spheres.size(); ++b) {
    const Eigen::Vector3d at =
        m.separation.beads[b].centre_voxels * imaged.phantom.volume.voxel_size_m;
    EXPECT_LT((imaged.packing.spheres[spheres[b]].centre_m - at).norm(), kDiameter / 20) << b;
  }
  // Each cluster of the rule is one liquid body on the same grains, of the same class.
  std::multiset<std::pair<std::vector<std::size_t>, std::size_t>> truth, found;
  for (const Cluster& cluster : find_clusters(imaged.phantom.bridges)) {
    truth.insert({cluster.grains, cluster.bridges.size()});
  }
  for (const MeasuredBody& body : m.bodies) {
    std::vector<std::size_t> grains;
    for (const std::size_t bead : body.beads) grains.push_back(spheres[bead]);
    std::sort(grains.begin(), grains.end());
    found.insert({grains, body.contacts});
  }
  EXPECT_EQ(found, truth);
  for (std::size_t k = 0; k < kMorphologyClasses.size(); ++k) {
    EXPECT_EQ(m.table.rows[k].count, imaged.phantom.truth.rows[k].count)
        << name(kMorphologyClasses[k]);
  }
  EXPECT_EQ(m.specks, 0u);
  EXPECT_EQ(m.table.unattached, 0u);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  EXPECT_NEAR(m.table.merged_liquid_fraction, imaged.phantom.truth.merged_liquid_fraction, 0.05);
}

TEST(PhantomAnalysis, ClassFrequenciesWithinFivePercentAtTenVoxelsPerDiameter) {
  for (const std::uint64_t seed : {1u, 2u}) {
    const Imaged imaged = image(10, seed);
    const TomographyMorphology& m = imaged.measured;
    EXPECT_EQ(m.beads, imaged.packing.spheres.size());
    for (std::size_t k = 0; k < kMorphologyClasses.size(); ++k) {
      EXPECT_NEAR(m.table.rows[k].frequency, imaged.phantom.truth.rows[k].frequency, 0.05)
          << name(kMorphologyClasses[k]) << ", seed " << seed;
    }
  }
}

// The truth is the phantom's partial volumes before blur and noise. The segmentation loses the
// liquid in gaps under a voxel at the contacts and in films under half a voxel: ~4 % at 20 voxels
// per diameter, ~10 % at 10 (docs/morphology.md).
TEST(PhantomAnalysis, LiquidContentWithinFivePercentOfTheTruth) {
  const Imaged imaged = image(20);
  EXPECT_GT(imaged.phantom.liquid_content, 0.01);
  EXPECT_NEAR(imaged.measured.liquid_content / imaged.phantom.liquid_content, 1.0, 0.05);
}

TEST(PhantomAnalysis, LiquidContentAtTenVoxelsPerDiameterIsLowByTheThinFilms) {
  const Imaged imaged = image(10);
  const double ratio = imaged.measured.liquid_content / imaged.phantom.liquid_content;
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 0.85);
}

TEST(PhantomAnalysis, TooCoarseAVolumeIsAWarning) {
  const Imaged imaged = image(6);
  ASSERT_FALSE(imaged.measured.warnings.empty());
  EXPECT_NE(imaged.measured.warnings.front().find("voxels per bead diameter"), std::string::npos);
}

TEST(PhantomAnalysis, ARegionOfInterestCountsOnlyWhatIsInIt) {
  Imaged imaged = image(10);
  PhaseVolume volume = imaged.phantom.volume;
  // The first row of motifs only (y below one cell).
  BoxRegion box;
  box.min_zyx = {0, 0, 0};
  box.max_zyx = {volume.shape.nz, static_cast<std::size_t>(std::lround(4.1 * 10)), volume.shape.nx};
  volume.metadata.region = box;
  const TomographyMorphology m = analyse_volume(volume);
  EXPECT_EQ(m.beads, 2u + 3u + 3u);  // bridge, split pair, open trimer
  EXPECT_EQ(m.table.morphologies, 1u + 2u + 1u);
}

}  // namespace
}  // namespace meniscus::morphology

namespace meniscus::morphology {
namespace {

TEST(TomographyAnalysis, LiquidWithoutBeadsHasNoClass) {
  PhaseVolume volume;
  volume.shape = {6, 6, 6};
  volume.voxel_size_m = 1e-5;
  volume.phases.assign(volume.shape.voxels(), Phase::air);
  for (std::size_t z = 2; z < 4; ++z)
    for (std::size_t y = 2; y < 4; ++y)
      for (std::size_t x = 2; x < 4; ++x)
        volume.phases[volume.shape.index(z, y, x)] = Phase::liquid;
  const TomographyMorphology m = analyse_volume(volume);
  EXPECT_EQ(m.beads, 0u);
  EXPECT_EQ(m.table.morphologies, 0u);
  EXPECT_EQ(m.table.unattached, 1u);
  EXPECT_DOUBLE_EQ(m.table.unattached_volume_m3, 8e-15);
  EXPECT_DOUBLE_EQ(m.liquid_content, 0);
}

}  // namespace
}  // namespace meniscus::morphology
