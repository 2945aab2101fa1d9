// A tomography volume's morphology stored through the bus (`meniscus morphology --store`), listed,
// and drawn by `meniscus report` as Fig. 4 (frequency against strain per liquid content).
#include <gtest/gtest.h>

#include <filesystem>

#include "daemon_harness.hpp"
#include "meniscus/morphology/phantom.hpp"
#include "meniscus/morphology/volume_files.hpp"

namespace meniscus::testing {
namespace {

namespace m = morphology;

// A bridge and a trimer at 10 voxels per diameter, sheared to `strain`, as a raw volume.
std::string write_phantom(const std::filesystem::path& dir, const std::string& stem,
                          double strain) {
  const m::PhantomPacking packing =
      m::motif_packing(0.5e-3, {m::PhantomMotif::bridge, m::PhantomMotif::trimer}, 0.6);
  m::PhantomImaging imaging;
  imaging.voxel_size_m = 0.5e-3 / 10;
  const m::Phantom phantom = m::make_phantom(packing, imaging);
  m::Sidecar sidecar;
  sidecar.file = stem + ".raw";
  sidecar.shape = phantom.volume.shape;
  sidecar.dtype = m::VoxelType::uint8;
  sidecar.voxel_size_m = imaging.voxel_size_m;
  sidecar.metadata.strain = strain;
  sidecar.metadata.liquid_content = 0.03;
  const std::filesystem::path path = dir / (stem + ".json");
  m::write_volume(path, sidecar, phantom.volume);
  return path.string();
}

TEST(MorphologyStore, StoredVolumesAreListedAndDrawnByTheReport) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  for (const double strain : {0.0, 10.0}) {
    const std::string volume =
        write_phantom(dir.path(), "ps-" + std::to_string(int(strain)), strain);
    const CommandResult stored = run_cli({"morphology", volume, "--json", "--store", "--name",
                                          "PS 500", "--material", "PS", "--api", daemon.api()});
    ASSERT_EQ(stored.exit_code, 0) << stored.err;
    EXPECT_NE(stored.err.find("stored as tomography"), std::string::npos) << stored.err;
    EXPECT_EQ(stored.out.front(), '{');  // --json keeps stdout one document
  }

  v1::Request list;
  list.mutable_list_tomographies()->set_liquid_content(0.03);
  const v1::Reply listed = client.call(list);
  ASSERT_TRUE(listed.has_list_tomographies()) << listed.DebugString();
  ASSERT_EQ(listed.list_tomographies().tomographies_size(), 2);
  const v1::StoredTomography& newest = listed.list_tomographies().tomographies(0);
  EXPECT_EQ(newest.morphology().name(), "PS 500");
  EXPECT_EQ(newest.morphology().strain(), 10.0);
  EXPECT_GT(newest.morphology().measured_liquid_content(), 0);
  EXPECT_EQ(newest.morphology().beads(), 5u);

  const std::filesystem::path out = dir.path() / "report";
  const CommandResult report =
      run_cli({"report", "--db", daemon.db_path().string(), "--out", out.string()});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string csv = read_text(out / "morphology_eps0.03.csv");
  EXPECT_NE(csv.find("bridge (tomography)"), std::string::npos) << csv;
  EXPECT_NE(csv.find("trimer (tomography)"), std::string::npos) << csv;
  EXPECT_TRUE(std::filesystem::exists(out / "morphology_eps0.03.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "morphology_eps0.03.svg"));
}

TEST(MorphologyStore, MeaninglessValuesAreRefusedByField) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  v1::Request put;
  v1::TomographyMorphology& m = *put.mutable_put_tomography()->mutable_morphology();
  m.set_file("x.json");
  m.set_voxel_size_m(1e-5);
  m.set_measured_liquid_content(2);  // meaningless: refused by field
  const v1::Reply reply = client.call(put);
  ASSERT_TRUE(reply.has_error());
  EXPECT_EQ(reply.error().code(), v1::Error::INVALID_ARGUMENT);
  EXPECT_EQ(reply.error().field(), "measured_liquid_content");
}

}  // namespace
}  // namespace meniscus::testing
