#pragma once
// Helpers for the acquisition tests: reading the sample files, re-encoding text, and an
// independent (deliberately naive) scan of the files' structure to check the parsers against.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace acquisition_test {

std::string data_path(const std::string& name);  // tests/data/rheometer/<name>
std::string read_bytes(const std::string& path);
std::string read_data(const std::string& name);

std::string utf16le_to_utf8(std::string_view bytes);  // drops a BOM
std::string utf8_to_utf16le(std::string_view text);   // adds a BOM

// Lines split on '\n' with a trailing '\r' removed; a final empty piece is dropped.
std::vector<std::string> lines_of(std::string_view text);
std::vector<std::string> split(std::string_view line, char separator);
std::string join(const std::vector<std::string>& cells, char separator);
std::string replace_all(std::string text, std::string_view from, std::string_view to);

// What a naive scan finds in one block of a file.
struct ScannedBlock {
  std::size_t start_line = 0;  // "Interval and data points:" / "Interval:" line
  std::vector<std::string> labels;
  std::vector<std::string> units;  // brackets removed, one per label
  std::size_t data_rows = 0;
};

// RheoCompass (decoded text) and Rheoplus scans, written without the parser's code.
std::vector<ScannedBlock> scan_rheocompass(const std::string& utf8);
std::vector<ScannedBlock> scan_rheoplus(const std::string& utf8);

// The annular log as rows of cells per interval, read naively from the RheoCompass text.
struct AnnularInterval {
  std::vector<std::vector<std::string>> rows;  // the data rows' cells (first cell empty)
};
struct AnnularLog {
  std::vector<std::string> header;  // "Interval data:", "Point No.", "Time", ...
  std::vector<std::string> units;
  std::vector<AnnularInterval> intervals;
  std::string project;
  std::string test;
  std::string result;
};
AnnularLog read_annular_log();

// Writes an AnnularLog back as RheoCompass text with the given section and column labels.
struct RheoCompassLanguage {
  std::string project = "Project:";
  std::string test = "Test:";
  std::string result = "Result:";
  std::string interval_points = "Interval and data points:";
  std::string interval_data = "Interval data:";
  std::vector<std::string> columns;  // replaces header[1..]
  std::string invalid = "(invalid)";
  char decimal = '.';
};
std::string write_rheocompass(const AnnularLog& log, const RheoCompassLanguage& language);

// The French, German and Portuguese RheoCompass labels (sections, columns, the invalid-point
// flag where it is translated) with a decimal comma.
RheoCompassLanguage french_rheocompass();
RheoCompassLanguage german_rheocompass();
RheoCompassLanguage portuguese_rheocompass();

// Column positions in the annular log's rows: "", Point No., Time, Torque, Normal Force, Gap,
// Rotational Speed, Deflection Angle, Status.
namespace cell {
constexpr std::size_t time = 2, torque = 3, force = 4, gap = 5, speed = 6, angle = 7;
}  // namespace cell

// A cell's value times `factor`, written with 17 significant digits.
std::string scaled(const std::string& cell, double factor, char decimal = '.');

// The log with its torque written in µN·m instead of mN·m.
AnnularLog with_torque_in_micro_newton_metres(AnnularLog log);

// The log as an rSpace table (one header row, units in parentheses, torque in N m), steps told
// apart by their Action Name or, with `same_action_names`, only by the action clock restarting.
std::string write_rspace(const AnnularLog& log, char separator, char decimal,
                         bool same_action_names);

}  // namespace acquisition_test
