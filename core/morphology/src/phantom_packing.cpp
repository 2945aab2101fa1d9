#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/constants.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"
#include "meniscus/morphology/phantom.hpp"
#include "meniscus/morphology/toroidal_bridge.hpp"

namespace meniscus::morphology {

namespace {

// Half-filling angles with a margin from the cluster rule's threshold, so that the image agrees
// with the rule at 10 voxels per diameter: caps 100 degrees apart on the middle grain of a straight
// chain, or overlapping by 10 (right angles) and 16 degrees (triangles). Separate bridges are as
// large as merged ones: a bridge of 25 degrees between touching grains of 20 voxels is ~20 voxels
// of liquid, one voxel thick, which no segmentation keeps.
constexpr double kSeparateCap = 50 * kPi / 180;
constexpr double kMergedAtRightAngles = 50 * kPi / 180;
constexpr double kMergedInTriangles = 50 * kPi / 180;

struct Motif {
  std::vector<Eigen::Vector3d> centres;  // in grain radii
  std::vector<std::pair<std::size_t, std::size_t>> bridges;
  double cap = 0;
};

Motif motif_of(PhantomMotif kind) {
  const double s3 = std::sqrt(3.0);
  switch (kind) {
    case PhantomMotif::bridge:
      return {{{0, 0, 0}, {2, 0, 0}}, {{0, 1}}, kSeparateCap};
    case PhantomMotif::split_pair:
      return {{{0, 0, 0}, {2, 0, 0}, {4, 0, 0}}, {{0, 1}, {1, 2}}, kSeparateCap};
    case PhantomMotif::open_trimer:
      return {{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}}, {{0, 1}, {1, 2}}, kMergedAtRightAngles};
    case PhantomMotif::trimer:
      return {{{0, 0, 0}, {2, 0, 0}, {1, s3, 0}}, {{0, 1}, {1, 2}, {0, 2}}, kMergedInTriangles};
    case PhantomMotif::open_tetramer:
      return {{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {2, 2, 2}},
              {{0, 1}, {1, 2}, {2, 3}},
              kMergedAtRightAngles};
    case PhantomMotif::tetramer:
      return {{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}},
              {{0, 1}, {1, 2}, {2, 3}, {0, 3}},
              kMergedAtRightAngles};
    case PhantomMotif::pentamer:
      return {{{0, 0, 0}, {2, 0, 0}, {1, s3, 0}, {3, s3, 0}},
              {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}},
              kMergedInTriangles};
    case PhantomMotif::heptamer:
      return {{{0, 0, 0}, {2, 0, 0}, {1, s3, 0}, {3, s3, 0}, {2, 2 * s3, 0}},
              {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}, {2, 4}, {3, 4}},
              kMergedInTriangles};
  }
  return {};
}

}  // namespace

PhantomPacking motif_packing(double diameter_m, const std::vector<PhantomMotif>& motifs,
                             double spacing) {
  const double radius = diameter_m / 2;
  const auto columns =
      static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(motifs.size()))));
  // Every motif fits in a cell of 3 x 3.5 x 2 diameters (the heptamer is the tallest in y).
  const Eigen::Vector3d cell =
      diameter_m * Eigen::Vector3d(3 + spacing, 3.5 + spacing, 2 + spacing);
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(diameter_m * spacing / 2 + radius);
  PhantomPacking packing;
  const std::size_t rows = motifs.empty() ? 0 : (motifs.size() + columns - 1) / columns;
  packing.box_m = Eigen::Vector3d(cell.x() * static_cast<double>(columns),
                                  cell.y() * static_cast<double>(rows), cell.z()) +
                  Eigen::Vector3d::Constant(diameter_m * spacing / 2);
  for (std::size_t m = 0; m < motifs.size(); ++m) {
    const Motif motif = motif_of(motifs[m]);
    const Eigen::Vector3d origin =
        margin + Eigen::Vector3d(cell.x() * static_cast<double>(m % columns),
                                 cell.y() * static_cast<double>(m / columns), 0);
    const std::size_t first = packing.spheres.size();
    for (const Eigen::Vector3d& c : motif.centres) {
      packing.spheres.push_back({origin + radius * c, radius});
    }
    const double volume = toroidal_meniscus(radius, 0, motif.cap, 0).volume_m3;
    for (const auto& [i, j] : motif.bridges)
      packing.bridges.push_back({first + i, first + j, volume});
  }
  return packing;
}

PhantomPacking read_packing(const std::filesystem::path& path) {
  const std::string source = printable(path.string());
  const std::optional<std::string> text = read_whole_file(path);
  if (!text) throw InputError(source, "cannot open the packing");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, std::string("not valid JSON: ") + printable(e.what()));
  }
  const auto refuse = [&](const std::string& field, const std::string& message) {
    throw InputError(source, field + ": " + message);
  };
  const auto number = [&](const nlohmann::json& value, const std::string& field) {
    if (!value.is_number()) refuse(field, "expected a number");
    return value.get<double>();
  };
  if (!root.is_object()) refuse("packing", "expected a JSON object");
  PhantomPacking packing;
  const auto box = root.find("box_m");
  if (box == root.end() || !box->is_array() || box->size() != 3)
    refuse("box_m", "expected [x, y, z]");
  packing.box_m = {number((*box)[0], "box_m"), number((*box)[1], "box_m"),
                   number((*box)[2], "box_m")};
  if (root.contains("contact_angle_rad")) {
    packing.contact_angle = number(root["contact_angle_rad"], "contact_angle_rad");
  }
  const auto spheres = root.find("spheres");
  if (spheres == root.end() || !spheres->is_array())
    refuse("spheres", "expected [[x, y, z, r], ...]");
  for (std::size_t s = 0; s < spheres->size(); ++s) {
    const auto& row = (*spheres)[s];
    const std::string field = "spheres[" + std::to_string(s) + "]";
    if (!row.is_array() || row.size() != 4) refuse(field, "expected [x, y, z, r]");
    packing.spheres.push_back(
        {{number(row[0], field), number(row[1], field), number(row[2], field)},
         number(row[3], field)});
    if (!(packing.spheres.back().radius_m > 0)) refuse(field, "the radius must be > 0");
  }
  if (root.contains("bridges")) {
    const auto& bridges = root["bridges"];
    if (!bridges.is_array()) refuse("bridges", "expected [[i, j, volume_m3], ...]");
    for (std::size_t b = 0; b < bridges.size(); ++b) {
      const auto& row = bridges[b];
      const std::string field = "bridges[" + std::to_string(b) + "]";
      if (!row.is_array() || row.size() != 3 || !row[0].is_number_unsigned() ||
          !row[1].is_number_unsigned()) {
        refuse(field, "expected [i, j, volume_m3] with grain indices i, j");
      }
      packing.bridges.push_back(
          {row[0].get<std::size_t>(), row[1].get<std::size_t>(), number(row[2], field)});
    }
  }
  return packing;
}

}  // namespace meniscus::morphology
