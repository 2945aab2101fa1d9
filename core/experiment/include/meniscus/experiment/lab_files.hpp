#pragma once
// The cell and sample files of an acquisition: protobuf JSON (snake_case names as in lab.proto,
// unknown fields rejected with their name), checked, and turned into core/rheology's structs.
#include <string>
#include <string_view>

#include "meniscus/rheology/annular_cell.hpp"
#include "meniscus/rheology/rheometer_reading.hpp"
#include "meniscus/v1/lab.pb.h"

namespace meniscus::experiment {

// Throw InputError naming the source and the field ("cell.json: outer_radius_m: ...").
v1::Cell parse_cell_json(std::string_view json, const std::string& source);
v1::Sample parse_sample_json(std::string_view json, const std::string& source);
v1::Cell load_cell_file(const std::string& path);
v1::Sample load_sample_file(const std::string& path);

// Checks what the conversions need (radii, mass, density, diameter; the liquid's surface
// tension when a liquid is given); throws InputError naming the field.
void validate_cell(const v1::Cell& cell, const std::string& source);
void validate_sample(const v1::Sample& sample, const std::string& source);

rheology::AnnularCell to_annular_cell(const v1::Cell& cell);
rheology::GranularSample to_granular_sample(const v1::Sample& sample);
bool is_dry(const v1::Sample& sample);

// The whole file's bytes; throws InputError when it cannot be read.
std::string read_file_bytes(const std::string& path);

// Protobuf JSON with snake_case names.
std::string to_json(const google::protobuf::Message& message, bool pretty = true);

}  // namespace meniscus::experiment
