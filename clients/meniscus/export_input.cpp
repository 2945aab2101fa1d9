#include "export_input.hpp"

#include "meniscus/acquisition/column_mapping.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/experiment/lab_files.hpp"

namespace meniscus::cli {

void add_export_input_options(CLI::App& command, ExportInputOptions& options) {
  command
      .add_option("--format", options.format,
                  "auto, rheocompass, rheoplus, rspace, trios or csv (csv needs --mapping)")
      ->capture_default_str();
  command.add_option("--mapping", options.mapping_path,
                     "column mapping file for a generic CSV (see docs/acquisition.md)");
}

acquisition::ParseOptions to_parse_options(const ExportInputOptions& options) {
  acquisition::ParseOptions parse;
  const auto format = acquisition::format_from_name(options.format);
  if (!format) {
    throw InputError("--format", "unknown format '" + options.format +
                                     "' (auto, rheocompass, rheoplus, rspace, trios, csv)");
  }
  parse.format = *format;
  if (!options.mapping_path.empty()) {
    parse.mapping = acquisition::parse_column_mapping(
        experiment::read_file_bytes(options.mapping_path), options.mapping_path);
  }
  return parse;
}

std::string describe_locale(const acquisition::Export& document) {
  std::string out = document.language;
  if (!out.empty()) out += ", ";
  out += std::string("decimal '") + document.number_style.decimal + "'";
  return out;
}

}  // namespace meniscus::cli
