#pragma once
// The sampled series of a run, defined once: SeriesRow (runner.hpp) is the record, and this list
// names and orders its members. The columns of timeseries.csv and the fields of
// meniscus.v1.SeriesPoint (which storage keeps as the columns of simulation_samples) follow it;
// the message is checked against it on first use. The C++ record is the definition because the
// runner fills it from the engine and checkpoints copy it as plain bytes.
#include <array>
#include <cstdint>
#include <string_view>

#include "meniscus/runner/runner.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::runner {

struct SeriesColumn {
  std::string_view name;  // CSV header and SeriesPoint field
  double SeriesRow::*value;
};

// In the order of the CSV columns and of the SeriesPoint fields after seq.
inline constexpr std::array<SeriesColumn, 10> kSeriesColumns{{
    {"strain", &SeriesRow::strain},
    {"time_s", &SeriesRow::time_s},
    {"mu_eff", &SeriesRow::mu_eff},
    {"solid_fraction", &SeriesRow::solid_fraction},
    {"coordination", &SeriesRow::coordination},
    {"normal_stress_pa", &SeriesRow::normal_stress_pa},
    {"shear_stress_pa", &SeriesRow::shear_stress_pa},
    {"cell_height_m", &SeriesRow::cell_height_m},
    {"kinetic_energy_j", &SeriesRow::kinetic_energy_j},
    {"max_overlap_over_d", &SeriesRow::max_overlap_over_d},
}};

// Row `seq` of the series as the bus and storage carry it; throws std::logic_error when
// SeriesPoint and kSeriesColumns disagree (a field added to one of them only).
v1::SeriesPoint to_series_point(const SeriesRow& row, std::uint32_t seq);
SeriesRow series_row(const v1::SeriesPoint& point);

}  // namespace meniscus::runner
