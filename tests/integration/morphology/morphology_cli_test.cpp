// `meniscus morphology` as a user runs it: a phantom's morphology as JSON (the public fields) and
// as text, from raw voxels and from a TIFF stack; bad volumes exit 2 with the file named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "meniscus/common/atomic_file.hpp"
#include "meniscus/morphology/phantom.hpp"
#include "meniscus/morphology/volume_files.hpp"

namespace meniscus::cli_test {
namespace {

namespace m = morphology;

using MorphologyCli = CliTest;

// A bridge, an open trimer and a trimer at 10 voxels per diameter: small and quick.
m::Phantom write_phantom(const std::filesystem::path& dir, const std::string& data_file,
                         m::VoxelType dtype = m::VoxelType::uint8) {
  const m::PhantomPacking packing = m::motif_packing(
      0.5e-3, {m::PhantomMotif::bridge, m::PhantomMotif::open_trimer, m::PhantomMotif::trimer},
      0.6);
  m::PhantomImaging imaging;
  imaging.voxel_size_m = 0.5e-3 / 10;
  m::Phantom phantom = m::make_phantom(packing, imaging);
  m::Sidecar sidecar;
  sidecar.file = data_file;
  sidecar.shape = phantom.volume.shape;
  sidecar.dtype = dtype;
  sidecar.voxel_size_m = imaging.voxel_size_m;
  sidecar.metadata.strain = 5;
  sidecar.metadata.liquid_content = 0.03;
  m::write_volume(dir / "phantom.json", sidecar, phantom.volume);
  return phantom;
}

void expect_refused(const Outcome& o, const std::string& words) {
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find("meniscus morphology: "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(words), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
}

TEST_F(MorphologyCli, JsonHasThePublicFieldsAndThePhantomsClasses) {
  const m::Phantom phantom = write_phantom(dir(), "phantom.raw", m::VoxelType::uint16);
  const Outcome o = run_meniscus_command("morphology phantom.json --json", dir());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto json = nlohmann::json::parse(o.out);
  EXPECT_EQ(json["beads"], 8);
  EXPECT_GT(json["liquid_content"].get<double>(), 0.03);
  EXPECT_EQ(json["strain"], 5.0);
  EXPECT_EQ(json["nominal_liquid_content"], 0.03);
  ASSERT_TRUE(json["classes"].is_array());
  ASSERT_EQ(json["classes"].size(), m::kMorphologyClasses.size());
  for (std::size_t k = 0; k < m::kMorphologyClasses.size(); ++k) {
    const auto& row = json["classes"][k];
    EXPECT_EQ(row["name"], std::string(m::name(m::kMorphologyClasses[k])));
    for (const char* field : {"beads", "contacts", "count", "frequency", "volume_m3"}) {
      EXPECT_TRUE(row.contains(field)) << field;
    }
    EXPECT_EQ(row["count"], phantom.truth.rows[k].count) << row["name"];
  }
  EXPECT_EQ(json["classes"][0]["beads"], 2.0);
  EXPECT_EQ(json["classes"][0]["contacts"], 1.0);
  EXPECT_NEAR(json["classes"][0]["frequency"].get<double>(), 1.0 / 3, 1e-12);
  EXPECT_GT(json["classes"][0]["volume_m3"].get<double>(), 0);
}

TEST_F(MorphologyCli, TextNamesTheClassesAndTheLiquidContent) {
  write_phantom(dir(), "phantom.tif");
  const Outcome o = run_meniscus_command("morphology phantom.json", dir());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("phantom.tif: 8 beads"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("liquid content 0."), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("(nominal 0.03), strain 5"), std::string::npos) << o.out;
  for (const char* name : {"bridge", "open_trimer", "trimer", "pentamer", "larger"}) {
    EXPECT_NE(o.out.find(std::string("\n") + name + " "), std::string::npos) << name;
  }
  EXPECT_NE(o.out.find("merged liquid fraction"), std::string::npos) << o.out;
}

TEST_F(MorphologyCli, ATiffStackAloneIsRead) {
  write_phantom(dir(), "phantom.tif");
  const Outcome o = run_meniscus_command("morphology phantom.tif --json", dir());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(nlohmann::json::parse(o.out)["beads"], 8);
}

TEST_F(MorphologyCli, ARawFileOfTheWrongSizeExitsTwo) {
  write_phantom(dir(), "phantom.raw");
  std::filesystem::resize_file(dir() / "phantom.raw", 1000);
  expect_refused(run_meniscus_command("morphology phantom.json", dir()),
                 "phantom.raw: 1000 bytes, expected ");
}

TEST_F(MorphologyCli, AnUnknownLabelExitsTwo) {
  write_phantom(dir(), "phantom.raw");
  std::string sidecar = *read_whole_file(dir() / "phantom.json");
  sidecar.replace(sidecar.find("\"bead\": 2"), 9, "\"bead\": 7");
  std::ofstream(dir() / "phantom.json") << sidecar;
  expect_refused(run_meniscus_command("morphology phantom.json --json", dir()),
                 "phantom.raw: unknown label 2 at voxel");
}

TEST_F(MorphologyCli, ATruncatedTiffExitsTwo) {
  write_phantom(dir(), "phantom.tif");
  std::filesystem::resize_file(dir() / "phantom.tif",
                               std::filesystem::file_size(dir() / "phantom.tif") / 2);
  expect_refused(run_meniscus_command("morphology phantom.tif", dir()), "phantom.tif: ");
}

TEST_F(MorphologyCli, BadJsonAndMissingFilesExitTwo) {
  std::ofstream(dir() / "bad.json") << "{\"file\": \"x.raw\",}";
  expect_refused(run_meniscus_command("morphology bad.json", dir()), "bad.json: not valid JSON");
  expect_refused(run_meniscus_command("morphology none.json", dir()),
                 "none.json: cannot open the sidecar");
}

}  // namespace
}  // namespace meniscus::cli_test
