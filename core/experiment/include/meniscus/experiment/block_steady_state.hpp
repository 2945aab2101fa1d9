#pragma once
// The derived series of one block (Eq. 4-8 on every reading) and its steady state, found exactly
// as for simulations: rheology::find_steady_window on (mu_eff, solid_fraction) against strain,
// then block statistics of every quantity over that window.
#include <optional>
#include <string>
#include <vector>

#include "meniscus/acquisition/model.hpp"
#include "meniscus/experiment/annular_points.hpp"
#include "meniscus/rheology/rheometer_reading.hpp"
#include "meniscus/v1/lab.pb.h"

namespace meniscus::experiment {

struct DerivedSeries {
  std::vector<double> time_s, strain, mu_eff, solid_fraction, inertial_number, reduced_pressure,
      shear_rate_per_s, normal_stress_pa, shear_stress_pa, gap_m, torque_nm;

  // Instrument-flagged points belong in storage but not in a steady state: the caller skips them.
  void push(double time, double gap, double torque, const rheology::DerivedReading& derived);
  std::size_t size() const { return strain.size(); }
};

struct BlockSteadyState {
  std::optional<v1::SteadyState> steady;
  std::string note;  // why there is none
};

BlockSteadyState analyse_block(const DerivedSeries& series, bool dry);

struct AnalysedBlock {
  std::size_t points = 0;
  std::size_t skipped = 0;  // points without a complete reading
  std::vector<std::string> problems;
  BlockSteadyState steady;
};

// Every point of `block` through AnnularPointBuilder and derive_reading, then analyse_block.
// Throws InputError when the block lacks a channel it cannot derive.
AnalysedBlock analyse_export_block(const acquisition::Block& block, std::size_t block_index,
                                   const std::string& source, const rheology::AnnularCell& cell,
                                   const rheology::GranularSample& sample);

}  // namespace meniscus::experiment
