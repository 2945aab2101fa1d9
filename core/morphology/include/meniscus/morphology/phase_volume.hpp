#pragma once
// A segmented volume as the analysis sees it: one phase per voxel (air, liquid, bead), the voxel
// size, and what the sample's file says about itself (strain, liquid content, region of interest).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace meniscus::morphology {

enum class Phase : std::uint8_t { air, liquid, bead };

// [nz, ny, nx], x varying fastest in memory (C order, as the raw file and the TIFF pages are).
struct VolumeShape {
  std::size_t nz = 0;
  std::size_t ny = 0;
  std::size_t nx = 0;
  std::size_t voxels() const { return nz * ny * nx; }
  std::size_t index(std::size_t z, std::size_t y, std::size_t x) const {
    return (z * ny + y) * nx + x;
  }
  bool operator==(const VolumeShape&) const = default;
};

// The paper's annulus 0.45 Rp <= r <= 0.9 Rp around the cell's axis, which runs along z.
struct AnnulusRegion {
  double rp_m = 0;               // the radius the fractions refer to (the paper's Rp)
  double inner_fraction = 0.45;  // of rp_m
  double outer_fraction = 0.9;
  std::optional<std::array<double, 2>> axis_yx_m;  // the axis; the volume's centre when absent
};

// Voxel index bounds [min, max) per axis, in [z, y, x] order.
struct BoxRegion {
  std::array<std::size_t, 3> min_zyx{};
  std::array<std::size_t, 3> max_zyx{};
};

using RegionOfInterest = std::variant<std::monostate, AnnulusRegion, BoxRegion>;

struct VolumeMetadata {
  std::optional<double> strain;
  std::optional<double> liquid_content;  // the sample's nominal epsilon = V_liquid / V_solid
  RegionOfInterest region;
};

struct PhaseVolume {
  std::string source;  // the file it was read from, for messages
  VolumeShape shape;
  double voxel_size_m = 1;
  std::vector<Phase> phases;  // shape.voxels() of them
  VolumeMetadata metadata;
  std::vector<std::string> warnings;  // what the reader noticed (no voxel size in a TIFF, ...)
};

// Whether the point (voxel coordinates, the centre of voxel (z, y, x) at (z + 0.5, ...)) lies in
// the region of interest; every point does without one.
bool in_region(const RegionOfInterest& region, const VolumeShape& shape, double voxel_size_m,
               double z, double y, double x);

}  // namespace meniscus::morphology
