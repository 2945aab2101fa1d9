#pragma once
// What `inspect` and `acquire` share: the --format and --mapping options, and the cell and
// sample files.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "meniscus/acquisition/parse.hpp"
#include "meniscus/v1/lab.pb.h"

namespace meniscus::cli {

struct ExportInputOptions {
  std::string format = "auto";
  std::string mapping_path;  // generic CSV column mapping
};

void add_export_input_options(CLI::App& command, ExportInputOptions& options);

// Throws InputError for an unknown format name or a bad mapping file.
acquisition::ParseOptions to_parse_options(const ExportInputOptions& options);

// "fr, decimal ','" (empty parts left out).
std::string describe_locale(const acquisition::Export& document);

}  // namespace meniscus::cli
