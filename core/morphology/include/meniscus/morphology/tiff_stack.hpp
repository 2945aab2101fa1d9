#pragma once
// Multi-page TIFF stacks through libtiff: one page per z slice, one 8- or 16-bit unsigned sample
// per pixel, in strips. libtiff's own messages go into the InputError, not to stderr.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "meniscus/morphology/phase_volume.hpp"
#include "meniscus/morphology/sidecar.hpp"

namespace meniscus::morphology {

struct TiffStack {
  VolumeShape shape;
  VoxelType dtype = VoxelType::uint8;
  std::vector<std::uint16_t> values;   // shape.voxels(), C order
  std::optional<double> voxel_size_m;  // from the resolution tags, when in cm or inches
};

// Throws InputError naming the file and the page for a file that is no TIFF, a truncated one,
// pages of different sizes, or samples that are not one 8- or 16-bit unsigned value.
TiffStack read_tiff_stack(const std::filesystem::path& path);

// Writes `values` (shape.voxels(), C order) as a stack, the voxel size as a resolution in cm.
void write_tiff_stack(const std::filesystem::path& path, const VolumeShape& shape, VoxelType dtype,
                      std::span<const std::uint16_t> values, double voxel_size_m);

}  // namespace meniscus::morphology
