#pragma once
// What every format reader hands its findings to: it opens blocks (checking every column's unit
// against its channel), queues data rows until the file's decimal separator is known, converts
// them to SI points, and records bad rows as issues instead of stopping.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/acquisition/follower.hpp"
#include "meniscus/acquisition/model.hpp"
#include "number_style.hpp"

namespace meniscus::acquisition {

struct ColumnSpec {
  std::string label;
  std::string sublabel;
  std::string unit;                // as written, brackets removed
  std::size_t file_column = 0;     // 1-based
  std::optional<Channel> channel;  // imposed (column mapping); otherwise from the label
};

struct BlockSpec {
  std::string name;
  std::string test;
  std::string result;
  int interval = 0;
  std::size_t line = 0;         // where the block starts
  std::size_t header_line = 0;  // the column labels
  std::size_t units_line = 0;   // the units, 0 when they come with the labels
  std::optional<std::size_t> declared_points;
  std::optional<double> header_gap_m;
  Metadata metadata;
  std::vector<ColumnSpec> columns;
};

class ExportAssembler {
 public:
  ExportAssembler(std::string source, bool retain_points, bool accept_truncated);

  Export& document() { return document_; }
  const std::string& source() const { return document_.source; }
  DecimalDetector& decimal_detector() { return detector_; }

  // Closes the current block and opens a new one; returns its index. Throws ParseError for a
  // unit that is unknown or does not fit its channel, and for a measured channel without unit.
  std::size_t open_block(const BlockSpec& spec);
  bool has_block() const { return !document_.blocks.empty(); }
  std::size_t current_block() const { return document_.blocks.size() - 1; }
  const Block& block(std::size_t index) const { return document_.blocks[index]; }

  // A data row of the current block, its cells as split from the line.
  void add_row(std::size_t line, std::vector<std::string> cells, bool terminated);

  void warn(std::size_t line, std::size_t column, std::string message);
  void error(std::size_t line, std::size_t column, std::string message);
  // The input ends early: an error, or with accept_truncated an issue and Export::truncated.
  void truncated(std::size_t line, std::size_t column, const std::string& message);

  void finish();
  std::vector<FollowedPoint> take_new_points();

 private:
  struct PendingRow {
    std::size_t block;
    std::size_t line;
    std::vector<std::string> cells;
    bool terminated;
  };
  struct BlockLayout {
    std::size_t header_line = 0;
    std::size_t needed_cells = 0;   // cells a row must have for its numeric columns
    std::size_t known_cells = 0;    // cells the header describes
    std::vector<bool> text_warned;  // per column: "holds text" reported once
  };

  Column make_column(const ColumnSpec& spec, const BlockSpec& block);
  void infer_channels_from_units(Block& block, const BlockSpec& spec);
  void close_block(bool at_end);
  void flush(bool end_of_input);
  bool reads_the_same_either_way(const PendingRow& row) const;
  void convert(const PendingRow& row);
  void store(std::size_t block, Point point);

  Export document_;
  bool retain_points_;
  bool accept_truncated_;
  DecimalDetector detector_;
  std::optional<char> decimal_;
  std::vector<BlockLayout> layouts_;
  std::vector<PendingRow> pending_;
  std::vector<FollowedPoint> new_points_;
};

}  // namespace meniscus::acquisition
