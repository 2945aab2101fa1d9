#pragma once
// The columns of a block whose labels and units stand in two rows of their own (RheoCompass,
// Rheoplus, TRIOS): one column per non-empty label, its unit the cell below it.
#include <cstddef>
#include <string>
#include <vector>

#include "assembler.hpp"

namespace meniscus::acquisition {

enum class UnitCells {
  as_written,   // TRIOS: "Pa", "1/s"
  in_brackets,  // Anton Paar: "[Pa]", "[1/s]"; the brackets are dropped when present
};

// Labels from cell `first` on; a label without a units cell has no unit. file_column is 1-based.
std::vector<ColumnSpec> labelled_columns(const std::vector<std::string>& labels,
                                         const std::vector<std::string>& units, std::size_t first,
                                         UnitCells unit_cells);

}  // namespace meniscus::acquisition
