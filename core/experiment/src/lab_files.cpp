#include "meniscus/experiment/lab_files.hpp"

#include <cmath>

#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/constants.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/proto/json.hpp"

namespace meniscus::experiment {
namespace {

void parse_json(std::string_view json, google::protobuf::Message& message,
                const std::string& source, const char* what) {
  const auto status = proto::from_json(json, message, proto::UnknownFields::kRejected);
  if (!status.ok()) {
    // protobuf names the field it could not map ("Cannot find field: xyz"): pass it on.
    throw InputError(
        source, std::string("not a valid ") + what + " file: " + std::string(status.message()));
  }
}

void require_positive(double value, const std::string& source, const char* field) {
  if (!(std::isfinite(value) && value > 0)) {
    throw InputError(source + ": " + field,
                     "must be a positive number (got " + std::to_string(value) + ")");
  }
}

}  // namespace

v1::Cell parse_cell_json(std::string_view json, const std::string& source) {
  v1::Cell cell;
  parse_json(json, cell, source, "cell");
  validate_cell(cell, source);
  return cell;
}

v1::Sample parse_sample_json(std::string_view json, const std::string& source) {
  v1::Sample sample;
  parse_json(json, sample, source, "sample");
  validate_sample(sample, source);
  return sample;
}

std::string read_file_bytes(const std::string& path) {
  std::optional<std::string> bytes;
  try {
    bytes = read_whole_file(path);
  } catch (const std::runtime_error&) {
    throw InputError(path, "cannot read the file");
  }
  if (!bytes) throw InputError(path, "cannot open the file");
  return std::move(*bytes);
}

v1::Cell load_cell_file(const std::string& path) {
  return parse_cell_json(read_file_bytes(path), path);
}

v1::Sample load_sample_file(const std::string& path) {
  return parse_sample_json(read_file_bytes(path), path);
}

void validate_cell(const v1::Cell& cell, const std::string& source) {
  require_positive(cell.inner_radius_m(), source, "inner_radius_m");
  require_positive(cell.outer_radius_m(), source, "outer_radius_m");
  if (!(cell.outer_radius_m() > cell.inner_radius_m())) {
    throw InputError(source + ": outer_radius_m", "must be larger than inner_radius_m");
  }
}

void validate_sample(const v1::Sample& sample, const std::string& source) {
  require_positive(sample.grain_mass_kg(), source, "grain_mass_kg");
  require_positive(sample.grain_density_kg_m3(), source, "grain_density_kg_m3");
  require_positive(sample.grain_diameter_m(), source, "grain_diameter_m");
  if (sample.has_liquid()) {
    require_positive(sample.liquid().surface_tension_n_m(), source, "liquid.surface_tension_n_m");
    const double angle = sample.liquid().contact_angle_deg();
    if (!(std::isfinite(angle) && angle >= 0 && angle < 90)) {
      throw InputError(source + ": liquid.contact_angle_deg", "must be in [0, 90)");
    }
  }
}

rheology::AnnularCell to_annular_cell(const v1::Cell& cell) {
  return {.inner_radius_m = cell.inner_radius_m(), .outer_radius_m = cell.outer_radius_m()};
}

bool is_dry(const v1::Sample& sample) {
  return !sample.has_liquid() || sample.liquid().surface_tension_n_m() <= 0;
}

rheology::GranularSample to_granular_sample(const v1::Sample& sample) {
  rheology::GranularSample out;
  out.grain_mass_kg = sample.grain_mass_kg();
  out.grain_density_kg_m3 = sample.grain_density_kg_m3();
  out.grain_diameter_m = sample.grain_diameter_m();
  if (!is_dry(sample)) {
    out.surface_tension_n_m = sample.liquid().surface_tension_n_m();
    out.contact_angle_rad = sample.liquid().contact_angle_deg() * kPi / 180.0;
  }
  return out;
}

std::string to_json(const google::protobuf::Message& message, bool pretty) {
  return proto::to_json(message, {.indented = pretty});
}

}  // namespace meniscus::experiment
