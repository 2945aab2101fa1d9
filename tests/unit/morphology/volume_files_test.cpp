// Segmented volumes on disk: raw voxels with their sidecar and TIFF stacks, read back as written;
// bad volumes refused with the file and what was expected.
#include "meniscus/morphology/volume_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "meniscus/common/error.hpp"
#include "meniscus/morphology/tiff_stack.hpp"

namespace meniscus::morphology {
namespace {

class VolumeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "meniscus-volume-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  const std::filesystem::path& dir() const { return dir_; }

  // 3 x 4 x 5 voxels, every phase present in a pattern that shows a transposition.
  static PhaseVolume pattern() {
    PhaseVolume v;
    v.shape = {3, 4, 5};
    v.voxel_size_m = 2e-5;
    for (std::size_t i = 0; i < v.shape.voxels(); ++i)
      v.phases.push_back(static_cast<Phase>((i * 7 / 3) % 3));
    return v;
  }
  static Sidecar sidecar_for(const std::string& file, VoxelType dtype) {
    Sidecar s;
    s.file = file;
    s.shape = {3, 4, 5};
    s.dtype = dtype;
    s.voxel_size_m = 2e-5;
    s.labels = dtype == VoxelType::uint8 ? PhaseLabels{} : PhaseLabels{1000, 500, 7};
    return s;
  }
  // What read_volume throws for `path`, or "" when it reads.
  static std::string refusal(const std::filesystem::path& path) {
    try {
      read_volume(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  void write_text(const std::string& name, const std::string& text) const {
    std::ofstream(dir() / name, std::ios::binary) << text;
  }

 private:
  std::filesystem::path dir_;
};

TEST_F(VolumeFiles, RawVolumesReadBackInEveryTypeAndByteOrder) {
  for (const VoxelType dtype : {VoxelType::uint8, VoxelType::uint16}) {
    for (const bool little : {true, false}) {
      Sidecar s = sidecar_for("x.raw", dtype);
      s.little_endian = little;
      s.metadata.strain = 12.5;
      s.metadata.liquid_content = 0.03;
      AnnulusRegion annulus;
      annulus.rp_m = 1e-3;
      s.metadata.region = annulus;
      write_volume(dir() / "x.json", s, pattern());
      const PhaseVolume back = read_volume(dir() / "x.json");
      EXPECT_EQ(back.shape, pattern().shape);
      EXPECT_EQ(back.phases, pattern().phases);
      EXPECT_DOUBLE_EQ(back.voxel_size_m, 2e-5);
      EXPECT_EQ(back.metadata.strain, 12.5);
      EXPECT_EQ(back.metadata.liquid_content, 0.03);
      ASSERT_TRUE(std::holds_alternative<AnnulusRegion>(back.metadata.region));
      EXPECT_DOUBLE_EQ(std::get<AnnulusRegion>(back.metadata.region).inner_fraction, 0.45);
      EXPECT_TRUE(back.warnings.empty());
    }
  }
}

TEST_F(VolumeFiles, TheSidecarIsThePublicFormat) {
  EXPECT_EQ(sidecar_json(sidecar_for("x.raw", VoxelType::uint8)),
            "{\n  \"file\": \"x.raw\",\n  \"shape\": [\n    3,\n    4,\n    5\n  ],\n"
            "  \"dtype\": \"uint8\",\n  \"voxel_size_m\": 2e-05,\n  \"labels\": {\n"
            "    \"bead\": 2,\n    \"liquid\": 1,\n    \"air\": 0\n  },\n"
            "  \"byte_order\": \"little\"\n}\n");
}

TEST_F(VolumeFiles, TiffStacksReadBackWithTheirVoxelSize) {
  for (const VoxelType dtype : {VoxelType::uint8, VoxelType::uint16}) {
    write_volume(dir() / "s.json", sidecar_for("s.tif", dtype), pattern());
    const PhaseVolume through_sidecar = read_volume(dir() / "s.json");
    EXPECT_EQ(through_sidecar.phases, pattern().phases);
  }
  // A stack alone: the default labels, the voxel size from its resolution.
  write_volume(dir() / "t.json", sidecar_for("t.tif", VoxelType::uint8), pattern());
  const PhaseVolume alone = read_volume(dir() / "t.tif");
  EXPECT_EQ(alone.shape, pattern().shape);
  EXPECT_EQ(alone.phases, pattern().phases);
  EXPECT_NEAR(alone.voxel_size_m, 2e-5, 1e-11);
  EXPECT_TRUE(alone.warnings.empty());
}

TEST_F(VolumeFiles, MissingPhasesAreWarnings) {
  PhaseVolume dry = pattern();
  for (Phase& phase : dry.phases) {
    if (phase == Phase::liquid) phase = Phase::air;
  }
  write_volume(dir() / "dry.json", sidecar_for("dry.raw", VoxelType::uint8), dry);
  const PhaseVolume back = read_volume(dir() / "dry.json");
  ASSERT_EQ(back.warnings.size(), 1u);
  EXPECT_EQ(back.warnings[0], "no voxel carries the liquid label");
}

TEST_F(VolumeFiles, ARawFileOfTheWrongSizeNamesBothSizes) {
  write_volume(dir() / "x.json", sidecar_for("x.raw", VoxelType::uint16), pattern());
  std::filesystem::resize_file(dir() / "x.raw", 100);
  const std::string message = refusal(dir() / "x.json");
  EXPECT_NE(message.find("x.raw: 100 bytes, expected 120 for shape [3, 4, 5] of uint16 (from "),
            std::string::npos)
      << message;
}

TEST_F(VolumeFiles, AnUnknownLabelNamesTheVoxelAndTheLabels) {
  write_volume(dir() / "x.json", sidecar_for("x.raw", VoxelType::uint8), pattern());
  {
    std::fstream raw(dir() / "x.raw", std::ios::in | std::ios::out | std::ios::binary);
    raw.seekp(5 * 4 + 5 + 2);  // z 1, y 1, x 2
    raw.put(static_cast<char>(9));
  }
  const std::string message = refusal(dir() / "x.json");
  EXPECT_NE(message.find("x.raw: unknown label 9 at voxel [z, y, x] = [1, 1, 2]; expected bead 2, "
                         "liquid 1 or air 0"),
            std::string::npos)
      << message;
}

TEST_F(VolumeFiles, ATruncatedTiffIsRefusedWithItsPage) {
  write_volume(dir() / "s.json", sidecar_for("s.tif", VoxelType::uint8), pattern());
  const auto size = std::filesystem::file_size(dir() / "s.tif");
  std::filesystem::resize_file(dir() / "s.tif", size * 2 / 3);
  const std::string message = refusal(dir() / "s.tif");
  EXPECT_NE(message.find("s.tif: "), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST_F(VolumeFiles, ATiffOfAnotherShapeThanItsSidecarIsRefused) {
  write_volume(dir() / "s.json", sidecar_for("s.tif", VoxelType::uint8), pattern());
  Sidecar wrong = sidecar_for("s.tif", VoxelType::uint8);
  wrong.shape = {3, 5, 4};
  std::ofstream(dir() / "s.json") << sidecar_json(wrong);
  EXPECT_NE(refusal(dir() / "s.json")
                .find("s.tif: a stack of shape [3, 4, 5] of uint8, expected [3, 5, 4] of uint8"),
            std::string::npos);
}

TEST_F(VolumeFiles, NotATiffIsRefused) {
  write_text("junk.tif", "this is no image");
  EXPECT_NE(refusal(dir() / "junk.tif").find("junk.tif: cannot open as a TIFF stack"),
            std::string::npos);
}

TEST_F(VolumeFiles, BadSidecarsNameTheFileAndTheField) {
  const std::string good =
      R"({"file": "x.raw", "shape": [3, 4, 5], "dtype": "uint8", "voxel_size_m": 2e-5, )"
      R"("labels": {"bead": 2, "liquid": 1, "air": 0}, "byte_order": "little"})";
  write_text("good.json", good);
  write_volume(dir() / "unused.json", sidecar_for("x.raw", VoxelType::uint8), pattern());
  EXPECT_EQ(refusal(dir() / "good.json"), "");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    write_text("bad.json", text);
    return refusal(dir() / "bad.json");
  };
  const std::string bad = (dir() / "bad.json").string();
  EXPECT_EQ(with("}", ",}").substr(0, bad.size() + 16), bad + ": not valid JSON");
  EXPECT_EQ(with("\"uint8\"", "\"float32\""),
            bad + ": dtype: expected \"uint8\" or \"uint16\", got \"float32\"");
  EXPECT_EQ(with("[3, 4, 5]", "[3, 4]"), bad + ": shape: expected [nz, ny, nx]");
  EXPECT_EQ(with("\"bead\": 2", "\"bead\": 300"),
            bad + ": labels.bead: label 300 does not fit in uint8");
  EXPECT_EQ(with("\"bead\": 2", "\"bead\": 1"),
            bad + ": labels: bead, liquid and air need three different values");
  EXPECT_EQ(with("\"bead\": 2, ", ""), bad + ": labels.bead: missing (expected a value)");
  EXPECT_EQ(with("\"little\"", "\"middle\""),
            bad + ": byte_order: expected \"little\" or \"big\", got \"middle\"");
  EXPECT_EQ(with("\"voxel_size_m\": 2e-5", "\"voxel_size_m\": 0"),
            bad + ": voxel_size_m: expected a number > 0, got 0");
  EXPECT_EQ(with("\"dtype\"", "\"type\""),
            bad +
                ": type: unknown key (expected one of byte_order, dtype, file, labels, "
                "liquid_content, roi, shape, strain, voxel_size_m)");
  EXPECT_EQ(with("\"x.raw\"", "\"none.raw\""),
            (dir() / "none.raw").string() + ": cannot open the raw volume that " + bad + " names");
  EXPECT_EQ(with("\"little\"",
                 "\"little\", \"roi\": {\"box\": {\"min\": [0, 0, 0], \"max\": [9, 4, 5]}}"),
            bad + ": roi.box.max: beyond the volume's shape");
  EXPECT_EQ(refusal(dir() / "none.json"),
            (dir() / "none.json").string() + ": cannot open the sidecar");
}

}  // namespace
}  // namespace meniscus::morphology

namespace meniscus::morphology {
namespace {

TEST(RegionOfInterest, TheAnnulusRunsRoundTheAxisAlongZ) {
  const VolumeShape shape{4, 100, 100};
  AnnulusRegion annulus;
  annulus.rp_m = 0.5;  // voxels of 0.01 m: the axis at (0.5, 0.5) m, the annulus 0.225..0.45 m
  const RegionOfInterest region = annulus;
  EXPECT_FALSE(in_region(region, shape, 0.01, 2, 50, 50));       // on the axis
  EXPECT_FALSE(in_region(region, shape, 0.01, 2, 50, 50 + 22));  // r = 0.22 m
  EXPECT_TRUE(in_region(region, shape, 0.01, 2, 50, 50 + 23));
  EXPECT_TRUE(in_region(region, shape, 0.01, 0, 50 - 45, 50));  // r = 0.45 m, any z
  EXPECT_FALSE(in_region(region, shape, 0.01, 2, 50 - 46, 50));
  annulus.axis_yx_m = std::array<double, 2>{0.0, 0.0};
  EXPECT_TRUE(in_region(RegionOfInterest{annulus}, shape, 0.01, 2, 30, 0));
  EXPECT_TRUE(in_region(RegionOfInterest{}, shape, 0.01, 2, 50, 50));
}

}  // namespace
}  // namespace meniscus::morphology
