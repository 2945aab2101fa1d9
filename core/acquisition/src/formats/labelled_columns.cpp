#include "formats/labelled_columns.hpp"

#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

std::string unit_of(std::string_view cell, UnitCells unit_cells) {
  std::string_view unit = text::trim(cell);
  if (unit_cells == UnitCells::in_brackets && unit.size() >= 2 && unit.front() == '[' &&
      unit.back() == ']') {
    unit = text::trim(unit.substr(1, unit.size() - 2));
  }
  return std::string(unit);
}

}  // namespace

std::vector<ColumnSpec> labelled_columns(const std::vector<std::string>& labels,
                                         const std::vector<std::string>& units, std::size_t first,
                                         UnitCells unit_cells) {
  std::vector<ColumnSpec> columns;
  for (std::size_t i = first; i < labels.size(); ++i) {
    const std::string_view label = text::trim(labels[i]);
    if (label.empty()) continue;
    ColumnSpec column;
    column.label = std::string(label);
    if (i < units.size()) column.unit = unit_of(units[i], unit_cells);
    column.file_column = i + 1;
    columns.push_back(std::move(column));
  }
  return columns;
}

}  // namespace meniscus::acquisition
