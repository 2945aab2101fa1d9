#include "meniscus/acquisition/model.hpp"

#include <algorithm>

#include "meniscus/acquisition/parse_error.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {

std::string_view to_string(Format format) {
  switch (format) {
    case Format::auto_detect:
      return "auto";
    case Format::rheocompass:
      return "rheocompass";
    case Format::rheoplus:
      return "rheoplus";
    case Format::rspace:
      return "rspace";
    case Format::trios:
      return "trios";
    case Format::generic_csv:
      return "csv";
  }
  return "auto";
}

std::optional<Format> format_from_name(std::string_view name) {
  const std::string folded = text::fold(name);
  for (Format format : {Format::auto_detect, Format::rheocompass, Format::rheoplus, Format::rspace,
                        Format::trios, Format::generic_csv}) {
    if (to_string(format) == folded) return format;
  }
  if (folded == "generic" || folded == "generic_csv") return Format::generic_csv;
  return std::nullopt;
}

std::string_view to_string(Encoding encoding) {
  switch (encoding) {
    case Encoding::unknown:
      return "unknown";
    case Encoding::utf8:
      return "utf-8";
    case Encoding::utf8_bom:
      return "utf-8 (bom)";
    case Encoding::utf16le:
      return "utf-16le";
    case Encoding::utf16be:
      return "utf-16be";
    case Encoding::windows1252:
      return "windows-1252";
  }
  return "unknown";
}

std::optional<std::size_t> Block::find(Channel channel) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].channel == channel) return i;
  }
  return std::nullopt;
}

std::vector<double> Block::values(Channel channel) const {
  std::vector<double> out;
  const auto column = find(channel);
  if (!column) return out;
  out.reserve(points.size());
  for (const Point& point : points) out.push_back(point.values[*column]);
  return out;
}

std::string ParseIssue::to_string(std::string_view source) const {
  return location(std::string(source), line, column) + ": " +
         (severity == Severity::error ? "error: " : "warning: ") + message;
}

std::size_t Export::point_count() const {
  std::size_t n = 0;
  for (const Block& block : blocks) n += block.points.size();
  return n;
}

std::size_t Export::skipped_rows() const {
  std::size_t n = 0;
  for (const Block& block : blocks) n += block.skipped_rows;
  return n;
}

std::size_t Export::invalid_points() const {
  std::size_t n = 0;
  for (const Block& block : blocks) n += block.invalid_points;
  return n;
}

bool Export::has_errors() const {
  return std::any_of(issues.begin(), issues.end(), [](const ParseIssue& issue) {
    return issue.severity == ParseIssue::Severity::error;
  });
}

std::string Export::metadata_value(std::string_view key) const {
  for (const auto& [k, v] : metadata) {
    if (k == key) return v;
  }
  return {};
}

}  // namespace meniscus::acquisition
