#pragma once
// Reading a whole export from memory. Parsers never touch the disk: callers hand over the bytes
// and a source name used in every message.
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "meniscus/acquisition/column_mapping.hpp"
#include "meniscus/acquisition/model.hpp"
#include "meniscus/acquisition/parse_error.hpp"

namespace meniscus::acquisition {

struct ParseOptions {
  Format format = Format::auto_detect;
  // Required for Format::generic_csv; with auto_detect it is used when no instrument format fits.
  std::optional<ColumnMapping> mapping;
  // A file that ends early (cut inside a line, fewer points than announced) is an error unless
  // this is set; then it is reported as an issue and Export::truncated is set.
  bool accept_truncated = false;
};

// Parses a complete export. Fatal problems (binary data, unknown format, a unit that cannot be
// converted, a truncated file) throw ParseError; bad rows are skipped and listed in
// Export::issues.
Export parse_export(std::string_view bytes, const std::string& source,
                    const ParseOptions& options = {});
Export parse_export(std::istream& in, const std::string& source, const ParseOptions& options = {});

// The instrument format of the bytes; Format::auto_detect when none is recognised.
Format detect_format(std::string_view bytes);

}  // namespace meniscus::acquisition
