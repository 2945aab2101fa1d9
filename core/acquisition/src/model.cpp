#include "meniscus/acquisition/model.hpp"

#include <algorithm>

#include "enum_table.hpp"
#include "meniscus/acquisition/parse_error.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

constexpr std::pair<Format, std::string_view> format_names[] = {
    {Format::auto_detect, "auto"},  {Format::rheocompass, "rheocompass"},
    {Format::rheoplus, "rheoplus"}, {Format::rspace, "rspace"},
    {Format::trios, "trios"},       {Format::generic_csv, "csv"}};

constexpr std::pair<Encoding, std::string_view> encoding_names[] = {
    {Encoding::unknown, "unknown"},      {Encoding::utf8, "utf-8"},
    {Encoding::utf8_bom, "utf-8 (bom)"}, {Encoding::utf16le, "utf-16le"},
    {Encoding::utf16be, "utf-16be"},     {Encoding::windows1252, "windows-1252"}};

}  // namespace

std::string_view to_string(Format format) {
  return lookup(format_names, format).value_or("auto");
}

std::optional<Format> format_from_name(std::string_view name) {
  const std::string folded = text::fold(name);
  for (const auto& [format, format_name] : format_names) {
    if (format_name == folded) return format;
  }
  if (folded == "generic" || folded == "generic_csv") return Format::generic_csv;
  return std::nullopt;
}

std::string_view to_string(Encoding encoding) {
  return lookup(encoding_names, encoding).value_or("unknown");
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
