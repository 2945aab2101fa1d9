#include "meniscus/morphology/volume_files.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"
#include "meniscus/morphology/phase_labels.hpp"
#include "meniscus/morphology/tiff_stack.hpp"

namespace meniscus::morphology {

namespace {

bool is_tiff(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".tif" || extension == ".tiff";
}

std::string dtype_name(VoxelType dtype) {
  return dtype == VoxelType::uint8 ? "uint8" : "uint16";
}

std::string shape_text(const VolumeShape& shape) {
  return "[" + std::to_string(shape.nz) + ", " + std::to_string(shape.ny) + ", " +
         std::to_string(shape.nx) + "]";
}

std::vector<std::uint16_t> read_raw_values(const std::filesystem::path& path,
                                           const Sidecar& sidecar,
                                           const std::string& sidecar_name) {
  const std::string source = printable(path.string());
  const std::optional<std::string> bytes = read_whole_file(path);
  if (!bytes) {
    throw InputError(source,
                     "cannot open the raw volume that " + printable(sidecar_name) + " names");
  }
  const std::size_t bytes_per_voxel = sidecar.dtype == VoxelType::uint8 ? 1 : 2;
  const std::size_t expected = sidecar.shape.voxels() * bytes_per_voxel;
  if (bytes->size() != expected) {
    throw InputError(source, std::to_string(bytes->size()) + " bytes, expected " +
                                 std::to_string(expected) + " for shape " +
                                 shape_text(sidecar.shape) + " of " + dtype_name(sidecar.dtype) +
                                 " (from " + printable(sidecar_name) + ")");
  }
  std::vector<std::uint16_t> values(sidecar.shape.voxels());
  for (std::size_t v = 0; v < values.size(); ++v) {
    if (bytes_per_voxel == 1) {
      values[v] = static_cast<std::uint8_t>((*bytes)[v]);
    } else {
      const std::uint16_t first = static_cast<std::uint8_t>((*bytes)[2 * v]);
      const std::uint16_t second = static_cast<std::uint8_t>((*bytes)[2 * v + 1]);
      values[v] = sidecar.little_endian ? static_cast<std::uint16_t>(first | (second << 8))
                                        : static_cast<std::uint16_t>((first << 8) | second);
    }
  }
  return values;
}

void warn_of_missing_phases(PhaseVolume& volume) {
  bool seen[3] = {false, false, false};
  for (const Phase phase : volume.phases) seen[static_cast<std::size_t>(phase)] = true;
  for (const auto& [phase, label] :
       {std::pair{Phase::bead, "bead"}, std::pair{Phase::liquid, "liquid"},
        std::pair{Phase::air, "air"}}) {
    if (!seen[static_cast<std::size_t>(phase)]) {
      volume.warnings.push_back(std::string("no voxel carries the ") + label + " label");
    }
  }
}

PhaseVolume from_sidecar(const std::filesystem::path& sidecar_path) {
  const Sidecar sidecar = read_sidecar(sidecar_path);
  const std::filesystem::path data = sidecar_path.parent_path() / sidecar.file;
  PhaseVolume volume;
  volume.source = data.string();
  volume.shape = sidecar.shape;
  volume.voxel_size_m = sidecar.voxel_size_m;
  volume.metadata = sidecar.metadata;
  std::vector<std::uint16_t> values;
  if (is_tiff(data)) {
    TiffStack stack = read_tiff_stack(data);
    if (stack.shape != sidecar.shape || stack.dtype != sidecar.dtype) {
      throw InputError(printable(data.string()),
                       "a stack of shape " + shape_text(stack.shape) + " of " +
                           dtype_name(stack.dtype) + ", expected " + shape_text(sidecar.shape) +
                           " of " + dtype_name(sidecar.dtype) + " (from " +
                           printable(sidecar_path.string()) + ")");
    }
    values = std::move(stack.values);
  } else {
    values = read_raw_values(data, sidecar, sidecar_path.string());
  }
  volume.phases = to_phases(values, sidecar.labels, volume.shape, volume.source);
  return volume;
}

PhaseVolume from_tiff(const std::filesystem::path& path) {
  TiffStack stack = read_tiff_stack(path);
  PhaseVolume volume;
  volume.source = path.string();
  volume.shape = stack.shape;
  if (stack.voxel_size_m) {
    volume.voxel_size_m = *stack.voxel_size_m;
  } else {
    volume.voxel_size_m = 1;
    volume.warnings.push_back(
        "the TIFF gives no voxel size (no resolution in cm or inches): volumes are in voxels; a "
        "sidecar naming the stack gives one");
  }
  volume.phases = to_phases(stack.values, PhaseLabels{}, volume.shape, volume.source);
  return volume;
}

}  // namespace

PhaseVolume read_volume(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) {
    throw InputError(printable(path.string()), "is a directory, not a volume");
  }
  PhaseVolume volume = is_tiff(path) ? from_tiff(path) : from_sidecar(path);
  warn_of_missing_phases(volume);
  return volume;
}

void write_volume(const std::filesystem::path& sidecar_path, const Sidecar& sidecar,
                  const PhaseVolume& volume) {
  std::vector<std::uint16_t> values(volume.phases.size());
  std::transform(volume.phases.begin(), volume.phases.end(), values.begin(), [&](Phase phase) {
    return static_cast<std::uint16_t>(label_of(phase, sidecar.labels));
  });
  const std::filesystem::path data = sidecar_path.parent_path() / sidecar.file;
  if (is_tiff(data)) {
    write_tiff_stack(data, volume.shape, sidecar.dtype, values, sidecar.voxel_size_m);
  } else {
    std::string bytes;
    for (const std::uint16_t value : values) {
      if (sidecar.dtype == VoxelType::uint8) {
        bytes.push_back(static_cast<char>(value));
      } else if (sidecar.little_endian) {
        bytes.push_back(static_cast<char>(value & 0xff));
        bytes.push_back(static_cast<char>(value >> 8));
      } else {
        bytes.push_back(static_cast<char>(value >> 8));
        bytes.push_back(static_cast<char>(value & 0xff));
      }
    }
    write_file_atomically(data, bytes);
  }
  write_file_atomically(sidecar_path, sidecar_json(sidecar));
}

}  // namespace meniscus::morphology
