// Bad inputs give clear messages naming line and column; bad rows are counted, reported and
// skipped while the rest is read; nothing crashes.
#include <gtest/gtest.h>

#include <random>

#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "test_support.hpp"

namespace acquisition = meniscus::acquisition;
using acquisition::Channel;
using acquisition::ParseError;
using acquisition::ParseIssue;
using namespace acquisition_test;

namespace {

std::string annular_text() {
  return utf16le_to_utf8(read_data("annular-ps500-eps0.03.csv"));
}

// Replaces line `number` (1-based) of the CRLF text.
std::string with_line(const std::string& text, std::size_t number, const std::string& line) {
  std::vector<std::string> lines = lines_of(text);
  lines.at(number - 1) = line;
  std::string out;
  for (const auto& l : lines) out += l + "\r\n";
  return out;
}

std::string line_of(const std::string& text, std::size_t number) {
  return lines_of(text).at(number - 1);
}

std::string set_cell(const std::string& line, std::size_t column, const std::string& value) {
  std::vector<std::string> cells = split(line, '\t');
  cells.at(column - 1) = value;
  return join(cells, '\t');
}

std::string remove_cell(const std::string& line, std::size_t column) {
  std::vector<std::string> cells = split(line, '\t');
  cells.erase(cells.begin() + static_cast<long>(column - 1));
  return join(cells, '\t');
}

template <typename F>
ParseError expect_parse_error(F&& parse) {
  try {
    parse();
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError";
  return ParseError("", 0, 0, "");
}

const ParseIssue* find_issue(const acquisition::Export& parsed, std::size_t line) {
  for (const auto& issue : parsed.issues) {
    if (issue.line == line) return &issue;
  }
  return nullptr;
}

}  // namespace

TEST(BadInputs, TruncatedFileIsAClearError) {
  const std::string bytes = read_data("annular-ps500-eps0.03.csv");
  for (std::size_t cut : {bytes.size() / 2, bytes.size() / 2 + 1, bytes.size() / 3 + 7,
                          std::size_t{40}, std::size_t{3}}) {
    SCOPED_TRACE("cut at byte " + std::to_string(cut));
    const ParseError e =
        expect_parse_error([&] { acquisition::parse_export(bytes.substr(0, cut), "cut.csv"); });
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    EXPECT_EQ(e.source(), "cut.csv");
  }
  // Cut right after a complete row in the middle of an interval.
  const std::string text = annular_text();
  const std::size_t row_end = text.find("\r\n", text.find("\t100\t")) + 2;
  const ParseError e = expect_parse_error(
      [&] { acquisition::parse_export(utf8_to_utf16le(text.substr(0, row_end)), "cut.csv"); });
  EXPECT_NE(std::string(e.what()).find("announces 283 points"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 7u);
}

TEST(BadInputs, TruncatedFileCanBeSalvaged) {
  const std::string bytes = read_data("annular-ps500-eps0.03.csv");
  acquisition::ParseOptions options;
  options.accept_truncated = true;
  const auto parsed =
      acquisition::parse_export(bytes.substr(0, bytes.size() / 2 + 1), "cut.csv", options);
  EXPECT_TRUE(parsed.truncated);
  EXPECT_TRUE(parsed.has_errors());
  EXPECT_GT(parsed.point_count(), 400u);
  EXPECT_LT(parsed.point_count(), 1003u);
}

// Found by the long fuzz run (rheoplus): a header's point count is a hint, and a huge one must
// not make the reader reserve memory for it (1e6 points, ~120 MB, per block, before).
TEST(BadInputs, AHugeDeclaredPointCountReservesNoMemoryForIt) {
  const std::string text = annular_text();
  ASSERT_EQ(line_of(text, 7), "Interval and data points:\t1\t283");
  acquisition::ParseOptions options;
  options.accept_truncated = true;
  const auto parsed = acquisition::parse_export(
      utf8_to_utf16le(with_line(text, 7, "Interval and data points:\t1\t999999999")), "huge.csv",
      options);
  ASSERT_FALSE(parsed.blocks.empty());
  EXPECT_EQ(parsed.blocks[0].declared_points, std::size_t{999999999});
  EXPECT_LE(parsed.blocks[0].points.capacity(), std::size_t{4096});
  EXPECT_GT(parsed.blocks[0].points.size(), 0u);
}

TEST(BadInputs, BinaryGarbageNeverCrashes) {
  std::mt19937 random(20260312);
  std::uniform_int_distribution<int> byte(0, 255);
  const acquisition::Format formats[] = {
      acquisition::Format::auto_detect, acquisition::Format::rheocompass,
      acquisition::Format::rheoplus, acquisition::Format::rspace, acquisition::Format::trios};
  for (int trial = 0; trial < 20; ++trial) {
    std::string garbage(64 + static_cast<std::size_t>(trial) * 397, '\0');
    for (char& c : garbage) c = static_cast<char>(byte(random));
    if (trial % 4 == 1) garbage.replace(0, 2, "\xFF\xFE");  // looks like UTF-16
    if (trial % 4 == 2) garbage = "Project:\tx\r\n" + garbage;
    for (auto format : formats) {
      acquisition::ParseOptions options;
      options.format = format;
      const ParseError e =
          expect_parse_error([&] { acquisition::parse_export(garbage, "garbage.bin", options); });
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
  const ParseError e = expect_parse_error(
      [&] { acquisition::parse_export(std::string("PK\x03\x04\x14\0\0\0", 8), "x.zip"); });
  EXPECT_NE(std::string(e.what()).find("binary"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 1u);
}

TEST(BadInputs, EmptyAndUnrecognisedFiles) {
  EXPECT_THROW(acquisition::parse_export("", "empty.csv"), ParseError);
  const ParseError e =
      expect_parse_error([&] { acquisition::parse_export("a,b,c\n1,2,3\n", "plain.csv"); });
  EXPECT_NE(std::string(e.what()).find("not a recognised rheometer export"), std::string::npos);
}

TEST(BadInputs, MissingGapColumnIsReportedNotDerivable) {
  std::vector<std::string> lines = lines_of(annular_text());
  std::string text;
  for (auto& line : lines) {
    const auto cells = split(line, '\t');
    if (cells.size() == 9) line = remove_cell(line, 6);  // the Gap column
    text += line + "\r\n";
  }
  const auto parsed = acquisition::parse_export(utf8_to_utf16le(text), "nogap.csv");
  ASSERT_EQ(parsed.blocks.size(), 7u);
  EXPECT_FALSE(parsed.blocks[0].has(Channel::gap));
  const auto report = acquisition::required_annular_channels(parsed);
  EXPECT_FALSE(report.usable());
  const auto* gap = report.blocks[0].find(Channel::gap);
  EXPECT_EQ(gap->availability, acquisition::Availability::missing);
  EXPECT_NE(gap->how.find("cannot be derived"), std::string::npos);
  EXPECT_EQ(report.blocks[0].missing(), std::vector<Channel>{Channel::gap});
  try {
    acquisition::require_annular_channels(parsed);
    ADD_FAILURE() << "no error";
  } catch (const meniscus::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("nogap.csv:7"), std::string::npos) << message;
    EXPECT_NE(message.find("missing gap"), std::string::npos) << message;
  }
}

TEST(BadInputs, MissingRotationSpeedIsDerivableFromTheAngle) {
  std::string text;
  for (auto line : lines_of(annular_text())) {
    if (split(line, '\t').size() == 9) line = remove_cell(line, 7);  // Rotational Speed
    text += line + "\r\n";
  }
  const auto parsed = acquisition::parse_export(utf8_to_utf16le(text), "nospeed.csv");
  const auto report = acquisition::required_annular_channels(parsed);
  EXPECT_TRUE(report.usable());
  const auto* speed = report.blocks[0].find(Channel::rotation_speed);
  EXPECT_EQ(speed->availability, acquisition::Availability::derivable);
  EXPECT_NE(speed->how.find("time derivative"), std::string::npos);
  EXPECT_NE(report.summary("nospeed.csv").find("nospeed.csv:7"), std::string::npos);
}

TEST(BadInputs, UnknownUnitNamesLineAndColumn) {
  const std::string text = annular_text();
  const std::string bad = with_line(text, 10, set_cell(line_of(text, 10), 4, "[furlong]"));
  const ParseError e =
      expect_parse_error([&] { acquisition::parse_export(utf8_to_utf16le(bad), "unit.csv"); });
  EXPECT_EQ(e.line(), 10u);
  EXPECT_EQ(e.column(), 4u);
  const std::string message = e.what();
  EXPECT_NE(message.find("unit.csv:10:4"), std::string::npos) << message;
  EXPECT_NE(message.find("furlong"), std::string::npos) << message;
  EXPECT_NE(message.find("Torque"), std::string::npos) << message;

  // A known unit of the wrong kind is refused too.
  const std::string misfit = with_line(text, 10, set_cell(line_of(text, 10), 6, "[N]"));
  const ParseError m =
      expect_parse_error([&] { acquisition::parse_export(utf8_to_utf16le(misfit), "u.csv"); });
  EXPECT_EQ(m.column(), 6u);
  EXPECT_NE(std::string(m.what()).find("does not fit 'Gap'"), std::string::npos) << m.what();
}

TEST(BadInputs, NaNAndEmptyCellsAreKeptAsNaNWithAWarning) {
  const std::string text = annular_text();
  std::string bad = with_line(text, 15, set_cell(line_of(text, 15), 4, "NaN"));
  bad = with_line(bad, 16, set_cell(line_of(bad, 16), 6, ""));
  const auto parsed = acquisition::parse_export(utf8_to_utf16le(bad), "nan.csv");
  const auto& block = parsed.blocks[0];
  EXPECT_EQ(block.points.size(), 283u);
  EXPECT_EQ(block.skipped_rows, 0u);
  EXPECT_TRUE(std::isnan(block.points[4].values[*block.find(Channel::torque)]));
  EXPECT_TRUE(std::isnan(block.points[5].values[*block.find(Channel::gap)]));
  EXPECT_FALSE(std::isnan(block.points[5].values[*block.find(Channel::torque)]));
  const auto* torque_issue = find_issue(parsed, 15);
  ASSERT_NE(torque_issue, nullptr);
  EXPECT_EQ(torque_issue->severity, ParseIssue::Severity::warning);
  EXPECT_EQ(torque_issue->column, 4u);
  EXPECT_NE(torque_issue->message.find("'Torque' (column 4)"), std::string::npos);
  const auto* gap_issue = find_issue(parsed, 16);
  ASSERT_NE(gap_issue, nullptr);
  EXPECT_EQ(gap_issue->column, 6u);
  EXPECT_EQ(gap_issue->to_string("nan.csv").rfind("nan.csv:16:6: warning:", 0), 0u);
}

TEST(BadInputs, NonNumericCellSkipsTheRowAndTheRestGoesOn) {
  const std::string text = annular_text();
  const std::string bad = with_line(text, 20, set_cell(line_of(text, 20), 5, "2.9x5"));
  const auto parsed = acquisition::parse_export(utf8_to_utf16le(bad), "bad.csv");
  EXPECT_EQ(parsed.blocks[0].points.size(), 282u);
  EXPECT_EQ(parsed.blocks[0].rows, 283u);
  EXPECT_EQ(parsed.skipped_rows(), 1u);
  EXPECT_EQ(parsed.point_count(), 1002u);
  const auto* issue = find_issue(parsed, 20);
  ASSERT_NE(issue, nullptr);
  EXPECT_EQ(issue->severity, ParseIssue::Severity::error);
  EXPECT_EQ(issue->column, 5u);
  EXPECT_NE(issue->message.find("'2.9x5'"), std::string::npos) << issue->message;
  EXPECT_NE(issue->message.find("Normal Force"), std::string::npos) << issue->message;
}

TEST(BadInputs, RowWithTooManyOrTooFewCellsIsSkipped) {
  const std::string text = annular_text();
  std::string bad = with_line(text, 25, line_of(text, 25) + "\t42");
  bad = with_line(bad, 26, remove_cell(line_of(bad, 26), 4));
  bad = with_line(bad, 27, remove_cell(remove_cell(line_of(bad, 27), 4), 4));
  const auto parsed = acquisition::parse_export(utf8_to_utf16le(bad), "cells.csv");
  // Line 26 lost its torque cell: the status text lands in the angle column, so it is bad too.
  EXPECT_EQ(parsed.blocks[0].skipped_rows, 3u);
  EXPECT_EQ(find_issue(parsed, 25)->column, 10u);
  EXPECT_NE(find_issue(parsed, 26)->message.find("'Dy_auto'"), std::string::npos);
  EXPECT_NE(find_issue(parsed, 27)->message.find("the header at line 8 needs at least 8"),
            std::string::npos);
}

TEST(BadInputs, ColumnsChangingMidBlockStartANewBlock) {
  const std::string text = annular_text();
  std::vector<std::string> lines = lines_of(text);
  // Inside interval 3 (header at 421, data from 424): a new header without the Gap column.
  const std::size_t at = 480;
  std::vector<std::string> inserted = {remove_cell(lines[420], 6), remove_cell(lines[421], 6),
                                       remove_cell(lines[422], 6)};
  std::vector<std::string> changed(lines.begin(), lines.begin() + at);
  changed.insert(changed.end(), inserted.begin(), inserted.end());
  for (std::size_t i = at; i < lines.size(); ++i) {
    const bool in_interval_3 = i < 543;
    changed.push_back(in_interval_3 ? remove_cell(lines[i], 6) : lines[i]);
  }
  std::string bad;
  for (const auto& l : changed) bad += l + "\r\n";
  const auto parsed = acquisition::parse_export(utf8_to_utf16le(bad), "changed.csv");
  ASSERT_EQ(parsed.blocks.size(), 8u);
  const auto* issue = find_issue(parsed, at + 1);
  ASSERT_NE(issue, nullptr);
  EXPECT_EQ(issue->severity, ParseIssue::Severity::error);
  EXPECT_NE(issue->message.find("columns change"), std::string::npos) << issue->message;
  EXPECT_EQ(parsed.blocks[2].points.size(), at - 423);
  EXPECT_FALSE(parsed.blocks[3].has(Channel::gap));
  EXPECT_EQ(parsed.blocks[3].points.size(), 120u - (at - 423));
  EXPECT_EQ(parsed.point_count(), 1003u);
}

TEST(BadInputs, RSpaceWithoutGapSaysWhichChannelIsMissing) {
  const std::string text =
      "Action Name;Time (action)(s);Torque(N m);Normal force(N);Angular displacement(rad)\n"
      "Step 1;0,5;0,0042;2,95;0,026\nStep 1;1,0;0,0080;2,96;0,052\n";
  const auto parsed = acquisition::parse_export(text, "rspace.csv");
  const auto report = acquisition::required_annular_channels(parsed);
  EXPECT_EQ(report.blocks[0].missing(), std::vector<Channel>{Channel::gap});
  EXPECT_EQ(report.blocks[0].find(Channel::rotation_speed)->availability,
            acquisition::Availability::derivable);
}

TEST(BadInputs, RSpaceHeaderChangingMidFile) {
  const std::string text =
      "Action Name;Time (action)(s);Torque(N m);Gap(mm)\n"
      "Step 1;0,5;0,0042;9,7\nStep 1;1,0;0,0043;9,7\n"
      "Action Name;Time (action)(s);Torque(N m)\n"
      "Step 1;1,5;0,0044\n"
      "Action Name;Time (action)(s);Torque(N m)\n"
      "Step 1;2,0;0,0045\n";
  const auto parsed = acquisition::parse_export(text, "changing.csv");
  ASSERT_EQ(parsed.blocks.size(), 2u);
  EXPECT_TRUE(parsed.blocks[0].has(Channel::gap));
  EXPECT_FALSE(parsed.blocks[1].has(Channel::gap));
  EXPECT_EQ(parsed.blocks[1].points.size(), 2u);
  const auto* changed = find_issue(parsed, 4);
  ASSERT_NE(changed, nullptr);
  EXPECT_EQ(changed->severity, ParseIssue::Severity::error);
  EXPECT_NE(changed->message.find("the columns change here"), std::string::npos);
  const auto* repeated = find_issue(parsed, 6);
  ASSERT_NE(repeated, nullptr);
  EXPECT_EQ(repeated->severity, ParseIssue::Severity::warning);
}
