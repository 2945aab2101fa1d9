#pragma once
// A format reader consumes the lines of one export, in order, and reports blocks and rows to the
// assembler. Readers are line-at-a-time state machines, so that reading a whole file and
// following a growing one run the very same code.
#include <memory>
#include <optional>
#include <string_view>

#include "assembler.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "text/line_splitter.hpp"

namespace meniscus::acquisition {

class FormatReader {
 public:
  virtual ~FormatReader() = default;
  virtual void consume(const text::Line& line) = 0;
  virtual void finish() = 0;
};

std::unique_ptr<FormatReader> make_rheocompass_reader(ExportAssembler& out);
std::unique_ptr<FormatReader> make_rheoplus_reader(ExportAssembler& out);
std::unique_ptr<FormatReader> make_rspace_reader(ExportAssembler& out);
std::unique_ptr<FormatReader> make_trios_reader(ExportAssembler& out);
std::unique_ptr<FormatReader> make_generic_csv_reader(ExportAssembler& out,
                                                      const ColumnMapping& mapping);

// Picks the reader for an explicit format (not auto_detect), and marks the document with the
// format and with what the format fixes for all its files (field separator, language).
std::unique_ptr<FormatReader> make_reader(Format format, ExportAssembler& out,
                                          const ParseOptions& options);

// The format a single line gives away (a RheoCompass section label, "Data Series Information",
// an "Action Name" column, a TRIOS "[step]"), if any.
std::optional<Format> format_signature(std::string_view line);

// Lines looked at for a signature before giving up on detection.
inline constexpr std::size_t detection_lines = 200;

}  // namespace meniscus::acquisition
