#pragma once
// Segmented volumes on disk: a JSON sidecar with its raw voxels (or a TIFF stack it names), or a
// TIFF stack alone. Every refusal is an InputError that names the file and what was expected.
#include <filesystem>

#include "meniscus/morphology/phase_volume.hpp"
#include "meniscus/morphology/sidecar.hpp"

namespace meniscus::morphology {

// A sidecar (.json) and the file it names, or a TIFF stack (.tif, .tiff) whose labels are the
// defaults (bead 2, liquid 1, air 0) and whose voxel size comes from its resolution tags.
PhaseVolume read_volume(const std::filesystem::path& path);

// The volume's phases as the sidecar's labels and dtype; writes sidecar.file (relative to the
// sidecar's folder) as raw voxels, or as a TIFF stack when it ends in .tif or .tiff, then the
// sidecar (tests and the phantom tool).
void write_volume(const std::filesystem::path& sidecar_path, const Sidecar& sidecar,
                  const PhaseVolume& volume);

}  // namespace meniscus::morphology
