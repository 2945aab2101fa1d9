#pragma once
// The JSON sidecar of a raw volume:
//   {"file": "x.raw", "shape": [nz, ny, nx], "dtype": "uint8"|"uint16", "voxel_size_m": ...,
//    "labels": {"bead": 2, "liquid": 1, "air": 0}, "byte_order": "little"}
// and, optional, "strain", "liquid_content" and "roi" ({"annulus": {"rp_m", "inner_fraction",
// "outer_fraction", "axis_yx_m"}} or {"box": {"min": [z, y, x], "max": [z, y, x]}}). "file" may
// name a TIFF stack instead of raw voxels.
#include <filesystem>
#include <string>

#include "meniscus/morphology/phase_labels.hpp"
#include "meniscus/morphology/phase_volume.hpp"

namespace meniscus::morphology {

enum class VoxelType { uint8, uint16 };

struct Sidecar {
  std::filesystem::path file;  // as written; relative to the sidecar's folder
  VolumeShape shape;
  VoxelType dtype = VoxelType::uint8;
  double voxel_size_m = 0;
  PhaseLabels labels;
  bool little_endian = true;
  VolumeMetadata metadata;
};

// Throws InputError naming the sidecar and the field for bad JSON, a missing or unknown key, or a
// value out of range.
Sidecar parse_sidecar(const std::string& text, const std::string& source);
Sidecar read_sidecar(const std::filesystem::path& path);

// The sidecar's JSON, keys in the order above (writers of phantoms and tests).
std::string sidecar_json(const Sidecar& sidecar);

}  // namespace meniscus::morphology
