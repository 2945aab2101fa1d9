#include "formats/reader.hpp"

#include "formats/rheocompass_labels.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

// What a format fixes for all of its files, so that no reader has to set it.
struct FixedByFormat {
  Format format;
  char field_separator;       // '\0': the reader finds it in the file
  std::string_view language;  // empty: the file's labels tell, or nothing does
};

constexpr FixedByFormat fixed_by_format[] = {
    {Format::rheocompass, '\t', ""},
    {Format::rheoplus, '\t', "en"},
    {Format::rspace, '\0', "en"},
    {Format::trios, '\0', "en"},
};

void mark_document(Export& document, Format format) {
  document.format = format;
  for (const FixedByFormat& fixed : fixed_by_format) {
    if (fixed.format != format) continue;
    if (fixed.field_separator != '\0') document.field_separator = fixed.field_separator;
    if (!fixed.language.empty()) document.language = std::string(fixed.language);
  }
}

std::unique_ptr<FormatReader> new_reader(Format format, ExportAssembler& out,
                                         const ParseOptions& options) {
  switch (format) {
    case Format::rheocompass:
      return make_rheocompass_reader(out);
    case Format::rheoplus:
      return make_rheoplus_reader(out);
    case Format::rspace:
      return make_rspace_reader(out);
    case Format::trios:
      return make_trios_reader(out);
    case Format::generic_csv:
      if (!options.mapping) {
        throw ParseError(out.source(), 0, 0,
                         "the generic CSV format needs a column mapping (which column holds "
                         "which channel, in which unit)");
      }
      return make_generic_csv_reader(out, *options.mapping);
    case Format::auto_detect:
      break;
  }
  throw ParseError(out.source(), 0, 0, "no reader for format 'auto': detect the format first");
}

}  // namespace

std::unique_ptr<FormatReader> make_reader(Format format, ExportAssembler& out,
                                          const ParseOptions& options) {
  std::unique_ptr<FormatReader> reader = new_reader(format, out, options);
  mark_document(out.document(), format);
  return reader;
}

std::optional<Format> format_signature(std::string_view line) {
  const std::string whole = text::fold(line);
  if (whole == "data series information") return Format::rheoplus;
  if (whole == "[step]") return Format::trios;
  const std::vector<std::string> tab_cells = text::split_cells(line, '\t');
  const std::string first = text::fold(tab_cells.front());
  if (const auto* label = rheocompass::find_section(first);
      label != nullptr && label->section != rheocompass::Section::test && tab_cells.size() > 1) {
    return Format::rheocompass;
  }
  if (first == "meas. pts." && tab_cells.size() > 2) return Format::rheoplus;
  if (tab_cells.size() > 1 && (first == "filename" || first == "instrument name" ||
                               first == "instrument serial number" || first == "rundate")) {
    return Format::trios;
  }
  for (const std::string& cell : text::split_cells(line, text::guess_separator(line))) {
    if (text::fold(cell) == "action name") return Format::rspace;
  }
  return std::nullopt;
}

}  // namespace meniscus::acquisition
