#pragma once
// What a parsed rheometer export holds: blocks (tests, intervals, steps) of points in SI units,
// with the original labels, unit strings and line numbers kept for provenance.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "meniscus/acquisition/channel.hpp"

namespace meniscus::acquisition {

enum class Format { auto_detect, rheocompass, rheoplus, rspace, trios, generic_csv };
enum class Encoding { unknown, utf8, utf8_bom, utf16le, utf16be, windows1252 };

std::string_view to_string(Format format);
std::string_view to_string(Encoding encoding);
// "auto", "rheocompass", "rheoplus", "rspace", "trios", "csv"; nullopt when unknown.
std::optional<Format> format_from_name(std::string_view name);

// How numbers are written in the file, detected per file from its values.
struct NumberStyle {
  char decimal = '.';     // '.' or ','
  char thousands = '\0';  // the grouping separator seen in the file, '\0' when none was seen
};

using Metadata = std::vector<std::pair<std::string, std::string>>;

struct Column {
  std::string label;     // as written: "Torque", "Couple", "Time (action)"
  std::string sublabel;  // RheoCompass second header row ("Constant component"), often empty
  std::string unit;      // as written, without brackets: "mN·m", "1/min"; empty when none
  Channel channel = Channel::other;
  std::string si_unit;  // unit of the values in Point::values; empty for text or unknown units
  double scale = 1.0;   // value_si = value_in_file * scale + offset
  double offset = 0.0;
  std::size_t file_column = 0;  // 1-based position of the cell in the file's rows
};

struct Point {
  std::size_t line = 0;         // 1-based line in the file
  std::optional<long> number;   // the point number, when the file gives one
  std::vector<double> values;   // one per Block::columns, SI; NaN where missing or text
  std::string status;           // instrument status text (Dy_auto), empty when none
  bool marked_invalid = false;  // the instrument flagged it: "12  (invalid)"
  std::string quality;          // the flag as written ("invalid", "invalide"), else empty
};

struct Block {
  std::string name;      // "Interval 1", an rSpace action name, a TRIOS step name
  std::string test;      // RheoCompass test, Rheoplus data series; empty when none
  std::string result;    // RheoCompass result; empty when none
  int interval = 0;      // interval number as written in the file, 0 when none
  std::size_t line = 0;  // 1-based line where the block starts
  std::optional<std::size_t> declared_points;  // point count the file announces, if any
  std::optional<double> header_gap_m;          // a constant gap stated in the header, if any
  Metadata metadata;
  std::vector<Column> columns;
  std::vector<Point> points;
  std::size_t rows = 0;          // data rows read, including skipped ones
  std::size_t skipped_rows = 0;  // bad rows, reported in Export::issues
  std::size_t invalid_points = 0;

  // Index in `columns` of the first column holding `channel`.
  std::optional<std::size_t> find(Channel channel) const;
  bool has(Channel channel) const { return find(channel).has_value(); }
  // The SI values of `channel` for every point (empty when the block has no such column).
  std::vector<double> values(Channel channel) const;
};

struct ParseIssue {
  enum class Severity { warning, error };
  Severity severity = Severity::warning;  // error: a row or structure was skipped
  std::size_t line = 0;                   // 0 when not tied to a line
  std::size_t column = 0;                 // 1-based, 0 when not tied to a column
  std::string message;

  // "source:line:column: message"
  std::string to_string(std::string_view source) const;
};

struct Export {
  std::string source;  // file name or other name used in messages
  Format format = Format::auto_detect;
  Encoding encoding = Encoding::unknown;
  std::string language;  // "en", "fr", "de", "pt" when the labels tell, else empty
  NumberStyle number_style;
  char field_separator = '\t';
  Metadata metadata;  // file-level: project line, instrument, operator, ...
  std::vector<Block> blocks;
  std::vector<ParseIssue> issues;
  bool truncated = false;  // only with ParseOptions::accept_truncated

  std::size_t point_count() const;
  std::size_t skipped_rows() const;
  std::size_t invalid_points() const;
  bool has_errors() const;  // an issue of severity error
  // Value of a file-level metadata key, empty when absent.
  std::string metadata_value(std::string_view key) const;
};

}  // namespace meniscus::acquisition
