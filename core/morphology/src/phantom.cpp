#include "meniscus/morphology/phantom.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "meniscus/common/error.hpp"
#include "meniscus/morphology/toroidal_bridge.hpp"

namespace meniscus::morphology {

namespace {

constexpr double kBandThicknessPerDiameter = 0.3;
constexpr double kBandWidthPerCap = 0.5;
constexpr std::size_t kBlock = 8;  // voxels per edge of the blocks that index the shapes

struct Box {
  Eigen::Vector3d low;
  Eigen::Vector3d high;
};

struct BridgeShape {
  Eigen::Vector3d middle;  // on the axis, half way across the gap
  Eigen::Vector3d axis;
  ToroidalMeniscus meniscus;
};

// Liquid joining two merged caps on one grain: a layer over the grain along the great-circle arc
// between the two bridges' directions.
struct BandShape {
  Eigen::Vector3d centre;
  double radius = 0;
  double thickness = 0;
  double half_width = 0;  // rad, round the arc
  Eigen::Vector3d from, across,
      normal;      // from: first direction; across: in-plane, towards the second
  double arc = 0;  // rad, between the two directions
};

bool in_bridge(const BridgeShape& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d v = p - b.middle;
  const double z = v.dot(b.axis);
  if (std::abs(z) > b.meniscus.half_height_m) return false;
  return (v - z * b.axis).norm() <= profile_radius(b.meniscus, z);
}

bool in_band(const BandShape& band, const Eigen::Vector3d& p) {
  const Eigen::Vector3d v = p - band.centre;
  const double r = v.norm();
  if (r <= band.radius || r > band.radius + band.thickness) return false;
  const Eigen::Vector3d u = v / r;
  const double along = std::atan2(u.dot(band.across), u.dot(band.from));
  double distance = 0;
  if (along >= 0 && along <= band.arc) {
    distance = std::abs(std::asin(std::clamp(u.dot(band.normal), -1.0, 1.0)));
  } else {
    const Eigen::Vector3d to = std::cos(band.arc) * band.from + std::sin(band.arc) * band.across;
    distance = std::min(std::acos(std::clamp(u.dot(band.from), -1.0, 1.0)),
                        std::acos(std::clamp(u.dot(to), -1.0, 1.0)));
  }
  return distance <= band.half_width;
}

struct Scene {
  std::vector<PhantomSphere> spheres;
  std::vector<BridgeShape> bridges;
  std::vector<BandShape> bands;
};

struct Candidates {
  std::vector<std::size_t> spheres, bridges, bands;
  bool empty() const { return spheres.empty() && bridges.empty() && bands.empty(); }
};

Phase phase_at(const Scene& scene, const Candidates& near, const Eigen::Vector3d& p) {
  for (const std::size_t s : near.spheres) {
    if ((p - scene.spheres[s].centre_m).squaredNorm() <=
        scene.spheres[s].radius_m * scene.spheres[s].radius_m) {
      return Phase::bead;
    }
  }
  for (const std::size_t b : near.bridges) {
    if (in_bridge(scene.bridges[b], p)) return Phase::liquid;
  }
  for (const std::size_t b : near.bands) {
    if (in_band(scene.bands[b], p)) return Phase::liquid;
  }
  return Phase::air;
}

Scene scene_of(const PhantomPacking& packing, const std::vector<BridgeRecord>& records) {
  Scene scene;
  scene.spheres = packing.spheres;
  for (std::size_t b = 0; b < records.size(); ++b) {
    const BridgeRecord& r = records[b];
    const PhantomSphere& i = packing.spheres[r.grain_i];
    const PhantomSphere& j = packing.spheres[r.grain_j];
    const double distance = (j.centre_m - i.centre_m).norm();
    const double gap = std::max(0.0, distance - i.radius_m - j.radius_m);
    const double radius = 2 * i.radius_m * j.radius_m / (i.radius_m + j.radius_m);
    const double beta = half_filling_angle(r.volume_m3, radius, gap, packing.contact_angle);
    BridgeShape shape;
    shape.axis = r.direction_ij;
    shape.middle = i.centre_m + r.direction_ij * (i.radius_m + gap / 2);
    shape.meniscus = toroidal_meniscus(radius, gap, beta, packing.contact_angle);
    scene.bridges.push_back(shape);
  }
  // Bands where the cluster rule merges two bridges on a grain.
  for (std::size_t a = 0; a < records.size(); ++a) {
    for (std::size_t b = a + 1; b < records.size(); ++b) {
      for (const std::size_t grain : {records[a].grain_i, records[a].grain_j}) {
        if (grain != records[b].grain_i && grain != records[b].grain_j) continue;
        if (!caps_overlap(records[a], records[b], grain)) continue;
        const auto seen_from = [&](const BridgeRecord& r) {
          return std::pair{grain == r.grain_i ? Eigen::Vector3d(r.direction_ij)
                                              : Eigen::Vector3d(-r.direction_ij),
                           grain == r.grain_i ? r.half_filling_angle_i : r.half_filling_angle_j};
        };
        const auto [first, first_cap] = seen_from(records[a]);
        const auto [second, second_cap] = seen_from(records[b]);
        const Eigen::Vector3d normal = first.cross(second);
        if (normal.norm() < 1e-9) continue;  // the same direction: already one body
        BandShape band;
        band.centre = packing.spheres[grain].centre_m;
        band.radius = packing.spheres[grain].radius_m;
        band.thickness = kBandThicknessPerDiameter * 2 * band.radius;
        band.half_width = kBandWidthPerCap * std::min(first_cap, second_cap);
        band.from = first;
        band.normal = normal.normalized();
        band.across = band.normal.cross(first).normalized();
        band.arc = std::acos(std::clamp(first.dot(second), -1.0, 1.0));
        scene.bands.push_back(band);
      }
    }
  }
  return scene;
}

// Gaussian blur along one axis, the edge value repeated beyond the faces.
void blur_axis(std::vector<float>& field, const VolumeShape& shape, std::size_t axis,
               const std::vector<double>& kernel) {
  const std::array<std::size_t, 3> extent{shape.nz, shape.ny, shape.nx};
  const std::array<std::size_t, 3> stride{shape.ny * shape.nx, shape.nx, 1};
  const std::size_t n = extent[axis];
  const auto reach = static_cast<std::ptrdiff_t>(kernel.size() / 2);
  std::vector<float> line(n);
  for (std::size_t start = 0; start < field.size(); ++start) {
    if ((start / stride[axis]) % n != 0) continue;
    for (std::size_t q = 0; q < n; ++q) line[q] = field[start + q * stride[axis]];
    for (std::size_t q = 0; q < n; ++q) {
      double sum = 0;
      for (std::ptrdiff_t k = -reach; k <= reach; ++k) {
        const auto at = std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(q) + k, 0,
                                                   static_cast<std::ptrdiff_t>(n) - 1);
        sum += kernel[static_cast<std::size_t>(k + reach)] * line[static_cast<std::size_t>(at)];
      }
      field[start + q * stride[axis]] = static_cast<float>(sum);
    }
  }
}

void blur(std::vector<float>& field, const VolumeShape& shape, double sigma) {
  if (!(sigma > 0)) return;
  const auto reach = static_cast<std::ptrdiff_t>(std::ceil(3 * sigma));
  std::vector<double> kernel;
  double total = 0;
  for (std::ptrdiff_t k = -reach; k <= reach; ++k) {
    kernel.push_back(std::exp(-0.5 * static_cast<double>(k * k) / (sigma * sigma)));
    total += kernel.back();
  }
  for (double& weight : kernel) weight /= total;
  for (std::size_t axis = 0; axis < 3; ++axis) blur_axis(field, shape, axis, kernel);
}

}  // namespace

std::vector<BridgeRecord> bridge_records(const PhantomPacking& packing) {
  std::vector<BridgeRecord> records;
  for (const PhantomBridge& bridge : packing.bridges) {
    if (bridge.grain_i >= packing.spheres.size() || bridge.grain_j >= packing.spheres.size() ||
        bridge.grain_i == bridge.grain_j) {
      throw InputError("bridges", "a bridge needs two different grains of the packing");
    }
    const PhantomSphere& i = packing.spheres[bridge.grain_i];
    const PhantomSphere& j = packing.spheres[bridge.grain_j];
    const Eigen::Vector3d between = j.centre_m - i.centre_m;
    const double gap = std::max(0.0, between.norm() - i.radius_m - j.radius_m);
    BridgeRecord record;
    record.grain_i = bridge.grain_i;
    record.grain_j = bridge.grain_j;
    record.direction_ij = between.normalized();
    std::tie(record.half_filling_angle_i, record.half_filling_angle_j) =
        half_filling_angles(bridge.volume_m3, i.radius_m, j.radius_m, gap, packing.contact_angle);
    record.volume_m3 = bridge.volume_m3;
    records.push_back(record);
  }
  return records;
}

Phantom make_phantom(const PhantomPacking& packing, const PhantomImaging& imaging) {
  if (!(imaging.voxel_size_m > 0) || imaging.supersampling < 1) {
    throw InputError("imaging", "needs a voxel size > 0 and a supersampling >= 1");
  }
  Phantom phantom;
  phantom.bridges = bridge_records(packing);
  phantom.truth = classify_bridges(phantom.bridges, packing.spheres.size());
  const Scene scene = scene_of(packing, phantom.bridges);

  const double h = imaging.voxel_size_m;
  VolumeShape shape{static_cast<std::size_t>(std::ceil(packing.box_m.z() / h)),
                    static_cast<std::size_t>(std::ceil(packing.box_m.y() / h)),
                    static_cast<std::size_t>(std::ceil(packing.box_m.x() / h))};
  if (shape.voxels() == 0) throw InputError("box_m", "the box holds no voxel");

  // Which shapes may reach into each block of voxels.
  const std::array<std::size_t, 3> blocks{(shape.nx + kBlock - 1) / kBlock,
                                          (shape.ny + kBlock - 1) / kBlock,
                                          (shape.nz + kBlock - 1) / kBlock};
  std::vector<Candidates> in_block(blocks[0] * blocks[1] * blocks[2]);
  const auto add = [&](const Box& box, auto member, std::size_t id) {
    std::array<std::size_t, 3> low{}, high{};
    for (int a = 0; a < 3; ++a) {
      const double lo = std::floor(box.low[a] / h / kBlock);
      const double hi = std::floor(box.high[a] / h / kBlock);
      low[a] = static_cast<std::size_t>(std::clamp(lo, 0.0, static_cast<double>(blocks[a] - 1)));
      high[a] = static_cast<std::size_t>(std::clamp(hi, 0.0, static_cast<double>(blocks[a] - 1)));
    }
    for (std::size_t bz = low[2]; bz <= high[2]; ++bz)
      for (std::size_t by = low[1]; by <= high[1]; ++by)
        for (std::size_t bx = low[0]; bx <= high[0]; ++bx)
          (in_block[(bz * blocks[1] + by) * blocks[0] + bx].*member).push_back(id);
  };
  for (std::size_t s = 0; s < scene.spheres.size(); ++s) {
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(scene.spheres[s].radius_m);
    add({scene.spheres[s].centre_m - reach, scene.spheres[s].centre_m + reach},
        &Candidates::spheres, s);
  }
  for (std::size_t b = 0; b < scene.bridges.size(); ++b) {
    const ToroidalMeniscus& m = scene.bridges[b].meniscus;
    const Eigen::Vector3d reach =
        Eigen::Vector3d::Constant(m.half_height_m + m.radius_m * std::sin(m.half_filling_angle));
    add({scene.bridges[b].middle - reach, scene.bridges[b].middle + reach}, &Candidates::bridges,
        b);
  }
  for (std::size_t b = 0; b < scene.bands.size(); ++b) {
    const Eigen::Vector3d reach =
        Eigen::Vector3d::Constant(scene.bands[b].radius + scene.bands[b].thickness);
    add({scene.bands[b].centre - reach, scene.bands[b].centre + reach}, &Candidates::bands, b);
  }

  // Partial volumes: a voxel whose centre and corners agree is taken as uniform, any other is
  // sampled on a grid of supersampling^3 points.
  std::vector<float> bead(shape.voxels(), 0), liquid(shape.voxels(), 0);
  const int k = imaging.supersampling;
  double bead_sum = 0, liquid_sum = 0;
  for (std::size_t z = 0; z < shape.nz; ++z) {
    for (std::size_t y = 0; y < shape.ny; ++y) {
      for (std::size_t x = 0; x < shape.nx; ++x) {
        const Candidates& near =
            in_block[((z / kBlock) * blocks[1] + y / kBlock) * blocks[0] + x / kBlock];
        if (near.empty()) continue;
        const Eigen::Vector3d corner(static_cast<double>(x) * h, static_cast<double>(y) * h,
                                     static_cast<double>(z) * h);
        const Phase middle = phase_at(scene, near, corner + Eigen::Vector3d::Constant(h / 2));
        bool uniform = true;
        for (int c = 0; c < 8 && uniform; ++c) {
          const Eigen::Vector3d at =
              corner + h * Eigen::Vector3d(c & 1, (c >> 1) & 1, (c >> 2) & 1);
          uniform = phase_at(scene, near, at) == middle;
        }
        double bead_fraction = middle == Phase::bead ? 1 : 0;
        double liquid_fraction = middle == Phase::liquid ? 1 : 0;
        if (!uniform) {
          int beads = 0, liquids = 0;
          for (int i = 0; i < k; ++i)
            for (int j = 0; j < k; ++j)
              for (int l = 0; l < k; ++l) {
                const Eigen::Vector3d at =
                    corner + (h / k) * Eigen::Vector3d(l + 0.5, j + 0.5, i + 0.5);
                const Phase phase = phase_at(scene, near, at);
                beads += phase == Phase::bead;
                liquids += phase == Phase::liquid;
              }
          bead_fraction = static_cast<double>(beads) / (k * k * k);
          liquid_fraction = static_cast<double>(liquids) / (k * k * k);
        }
        const std::size_t i = shape.index(z, y, x);
        bead[i] = static_cast<float>(bead_fraction);
        liquid[i] = static_cast<float>(liquid_fraction);
        bead_sum += bead_fraction;
        liquid_sum += liquid_fraction;
      }
    }
  }
  phantom.liquid_content = bead_sum > 0 ? liquid_sum / bead_sum : 0;

  // The scanner: blur, and noise on each phase's signal. The segmentation, as a tomography
  // pipeline does it: the solid where its signal passes half, then the pore space split into
  // liquid and air by the stronger of the two (the strongest phase alone would give every voxel
  // where a thin film of liquid lies on a bead to the bead).
  blur(bead, shape, imaging.blur_voxels);
  blur(liquid, shape, imaging.blur_voxels);
  std::mt19937_64 random(imaging.seed);
  std::normal_distribution<double> noise(0.0, imaging.noise > 0 ? imaging.noise : 1.0);
  const auto jitter = [&] { return imaging.noise > 0 ? noise(random) : 0.0; };
  PhaseVolume& volume = phantom.volume;
  volume.source = "phantom";
  volume.shape = shape;
  volume.voxel_size_m = h;
  volume.phases.resize(shape.voxels());
  for (std::size_t i = 0; i < shape.voxels(); ++i) {
    const double b = bead[i] + jitter();
    const double l = liquid[i] + jitter();
    const double a = 1.0 - bead[i] - liquid[i] + jitter();
    volume.phases[i] = b >= 0.5 ? Phase::bead : (l >= a ? Phase::liquid : Phase::air);
  }
  return phantom;
}

}  // namespace meniscus::morphology
