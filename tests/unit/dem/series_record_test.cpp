// The series record (meniscus/runner/series.hpp): the CSV header users read, and the round trip
// through the SeriesPoint message the daemon stores and sends.
#include <gtest/gtest.h>

#include <sstream>

#include "meniscus/runner/output.hpp"
#include "meniscus/runner/series.hpp"

namespace meniscus::runner {
namespace {

SeriesRow row_of_distinct_values() {
  SeriesRow row;
  double value = 1.25;
  for (const SeriesColumn& column : kSeriesColumns) row.*column.value = (value *= -3);
  return row;
}

TEST(SeriesRecord, TheCsvHeaderIsThePublishedOne) {
  EXPECT_EQ(series_csv_header(),
            "strain,time_s,mu_eff,solid_fraction,coordination,normal_stress_pa,shear_stress_pa,"
            "cell_height_m,kinetic_energy_j,max_overlap_over_d");
}

TEST(SeriesRecord, EveryColumnGoesToItsSeriesPointFieldAndBack) {
  const SeriesRow row = row_of_distinct_values();
  const v1::SeriesPoint point = to_series_point(row, 7);
  EXPECT_EQ(point.seq(), 7u);
  EXPECT_EQ(point.strain(), row.strain);
  EXPECT_EQ(point.time_s(), row.time_s);
  EXPECT_EQ(point.max_overlap_over_d(), row.max_overlap_over_d);
  EXPECT_EQ(point.kinetic_energy_j(), row.kinetic_energy_j);
  const SeriesRow back = series_row(point);
  for (const SeriesColumn& column : kSeriesColumns)
    EXPECT_EQ(back.*column.value, row.*column.value) << column.name;
}

TEST(SeriesRecord, ACsvRowListsTheColumnsInTheHeaderOrder) {
  SeriesRow row;
  row.strain = 0.5;
  row.max_overlap_over_d = 0.01;
  std::ostringstream csv;
  write_series_csv(csv, {row});
  EXPECT_EQ(csv.str(), series_csv_header() + "\n0.5,0,0,0,0,0,0,0,0,0.01\n");
}

}  // namespace
}  // namespace meniscus::runner
