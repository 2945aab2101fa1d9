#pragma once
// CSV records for every file the project writes (timeseries.csv, study.csv, report figures):
// cells quoted as RFC 4180 says (a cell holding a comma, a double quote, CR or LF is enclosed in
// double quotes, its quotes doubled). Records end with "\n", not RFC 4180's CRLF, as the
// project's files always have.
#include <initializer_list>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace meniscus {

// TEXT as one CSV cell: unchanged unless it needs quoting.
std::string csv_cell(std::string_view text);

class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out) : out_(out) {}

  CsvWriter& cell(std::string_view text);
  CsvWriter& cell(const char* text) { return cell(std::string_view(text)); }
  CsvWriter& cell(const std::string& text) { return cell(std::string_view(text)); }
  // A number exactly as the stream prints it, with the stream's precision and flags.
  CsvWriter& cell(double value);
  void end_record();

  // One whole record.
  void record(std::span<const std::string> cells);
  void record(std::initializer_list<std::string_view> cells);

 private:
  void separate();

  std::ostream& out_;
  bool record_started_ = false;
};

}  // namespace meniscus
