#include "meniscus/common/csv_writer.hpp"

#include <gtest/gtest.h>

#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace meniscus {
namespace {

TEST(CsvCell, PlainTextIsLeftAlone) {
  EXPECT_EQ(csv_cell("particles-250"), "particles-250");
  EXPECT_EQ(csv_cell(""), "");
  EXPECT_EQ(csv_cell("P* = 4.8; eps = 0.02"), "P* = 4.8; eps = 0.02");
  EXPECT_EQ(csv_cell("it's"), "it's");
}

TEST(CsvCell, CommasQuotesAndLineBreaksAreQuoted) {
  EXPECT_EQ(csv_cell("experiment P* = 4.8, eps = 0.02"), "\"experiment P* = 4.8, eps = 0.02\"");
  EXPECT_EQ(csv_cell("a \"b\" c"), "\"a \"\"b\"\" c\"");
  EXPECT_EQ(csv_cell("\""), "\"\"\"\"");
  EXPECT_EQ(csv_cell("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_cell("carriage\rreturn"), "\"carriage\rreturn\"");
  EXPECT_EQ(csv_cell("numerical failure: step 12, overlap 0.3"),
            "\"numerical failure: step 12, overlap 0.3\"");
}

TEST(CsvWriter, RecordsEndWithNewlineAndSeparateCellsWithCommas) {
  std::ostringstream out;
  CsvWriter csv(out);
  csv.record({"series", "kind", "x"});
  csv.record({"a,b", "", "1.5"});
  const std::vector<std::string> cells{"x", "say \"hi\""};
  csv.record(cells);
  csv.record({});
  EXPECT_EQ(out.str(), "series,kind,x\n\"a,b\",,1.5\nx,\"say \"\"hi\"\"\"\n\n");
}

// Numbers keep the digits the stream gives them, so that timeseries.csv stays as it was.
TEST(CsvWriter, NumbersAsTheStreamPrintsThem) {
  const std::vector<double> values{
      0.0,           -0.0,   1.0 / 3.0, 1e-300,
      12345678901.5, 2.5e-7, -42.25,    std::numeric_limits<double>::infinity()};
  std::ostringstream expected, written;
  expected << std::setprecision(10);
  written << std::setprecision(10);
  for (std::size_t k = 0; k < values.size(); ++k) expected << (k ? "," : "") << values[k];
  expected << "\n";
  CsvWriter csv(written);
  for (double v : values) csv.cell(v);
  csv.end_record();
  EXPECT_EQ(written.str(), expected.str());
  EXPECT_EQ(written.str(), "0,-0,0.3333333333,1e-300,1.23456789e+10,2.5e-07,-42.25,inf\n");
}

TEST(CsvWriter, MixedCellsInOneRecord) {
  std::ostringstream out;
  CsvWriter csv(out);
  csv.cell("label, with comma").cell(2.0).cell(std::string("end")).end_record();
  csv.cell(1.25).end_record();
  EXPECT_EQ(out.str(), "\"label, with comma\",2,end\n1.25\n");
}

}  // namespace
}  // namespace meniscus
