#include "meniscus/experiment/block_steady_state.hpp"

#include <cmath>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/steady_state.hpp"

namespace meniscus::experiment {
namespace {

using Steady = v1::SteadyState;
using Setter = void (Steady::*)(double);

// A series averaged over the steady window and the SteadyState fields of its mean, standard
// error (none for the torque) and standard deviation.
struct WindowField {
  const std::vector<double> DerivedSeries::*values;
  Setter mean, error, deviation;
};

constexpr WindowField kWindowFields[] = {
    {&DerivedSeries::mu_eff, &Steady::set_mu_eff, &Steady::set_mu_eff_err, &Steady::set_mu_eff_std},
    {&DerivedSeries::solid_fraction, &Steady::set_solid_fraction, &Steady::set_solid_fraction_err,
     &Steady::set_solid_fraction_std},
    {&DerivedSeries::inertial_number, &Steady::set_inertial_number,
     &Steady::set_inertial_number_err, &Steady::set_inertial_number_std},
    {&DerivedSeries::reduced_pressure, &Steady::set_reduced_pressure,
     &Steady::set_reduced_pressure_err, &Steady::set_reduced_pressure_std},
    {&DerivedSeries::shear_rate_per_s, &Steady::set_shear_rate_per_s,
     &Steady::set_shear_rate_err_per_s, &Steady::set_shear_rate_std_per_s},
    {&DerivedSeries::normal_stress_pa, &Steady::set_normal_stress_pa,
     &Steady::set_normal_stress_err_pa, &Steady::set_normal_stress_std_pa},
    {&DerivedSeries::shear_stress_pa, &Steady::set_shear_stress_pa,
     &Steady::set_shear_stress_err_pa, &Steady::set_shear_stress_std_pa},
    {&DerivedSeries::gap_m, &Steady::set_gap_m, &Steady::set_gap_err_m, &Steady::set_gap_std_m},
    {&DerivedSeries::torque_nm, &Steady::set_torque_nm, nullptr, &Steady::set_torque_std_nm},
};

}  // namespace

void DerivedSeries::push(double time, double gap, double torque,
                         const rheology::DerivedReading& derived) {
  time_s.push_back(time);
  strain.push_back(derived.shear_strain);
  mu_eff.push_back(derived.mu_eff);
  solid_fraction.push_back(derived.solid_fraction);
  inertial_number.push_back(derived.inertial_number);
  reduced_pressure.push_back(derived.reduced_pressure.value_or(0.0));
  shear_rate_per_s.push_back(derived.shear_rate_per_s);
  normal_stress_pa.push_back(derived.normal_stress_pa);
  shear_stress_pa.push_back(derived.shear_stress_pa);
  gap_m.push_back(gap);
  torque_nm.push_back(torque);
}

BlockSteadyState analyse_block(const DerivedSeries& series, bool dry) {
  BlockSteadyState out;
  const rheology::SteadyStateOptions options;  // the simulations' defaults
  if (series.size() < options.min_samples) {
    out.note = std::to_string(series.size()) + " usable points, fewer than the " +
               std::to_string(options.min_samples) + " a steady state needs";
    return out;
  }
  for (std::size_t i = 1; i < series.size(); ++i) {
    if (series.strain[i] < series.strain[i - 1]) {
      out.note = "the strain goes back (the rotation changed direction): no steady shear";
      return out;
    }
  }
  std::optional<rheology::SteadyWindow> window;
  try {
    window = rheology::find_steady_window(series.strain, {series.mu_eff, series.solid_fraction},
                                          options);
  } catch (const InputError& e) {
    out.note = e.what();
    return out;
  }
  if (!window) {
    out.note = "no steady window: mu_eff or the solid fraction drifts until the end of the block";
    return out;
  }
  v1::SteadyState s;
  for (const WindowField& field : kWindowFields) {
    if (dry && field.values == &DerivedSeries::reduced_pressure) continue;  // null when dry
    const rheology::Statistic stat =
        rheology::window_statistic(series.*field.values, *window, options.blocks);
    (s.*field.mean)(stat.mean);
    if (field.error) (s.*field.error)(stat.standard_error);
    (s.*field.deviation)(stat.standard_deviation);
  }
  s.set_dry(dry);
  s.mutable_strain_window()->set_from_strain(window->from_strain);
  s.mutable_strain_window()->set_to_strain(window->to_strain);
  s.set_from_time_s(series.time_s[window->first]);
  s.set_to_time_s(series.time_s[window->last - 1]);
  s.set_samples(static_cast<std::uint32_t>(window->last - window->first));
  out.steady = std::move(s);
  return out;
}

AnalysedBlock analyse_export_block(const acquisition::Block& block, std::size_t block_index,
                                   const std::string& source, const rheology::AnnularCell& cell,
                                   const rheology::GranularSample& sample) {
  AnalysedBlock out;
  AnnularPointBuilder builder(block, block_index, source);
  DerivedSeries series;
  for (const auto& point : block.points) {
    ++out.points;
    std::string why;
    const auto reading = builder.next(point, why);
    if (!reading) {
      ++out.skipped;
      out.problems.push_back(source + ":" + std::to_string(point.line) + ": " + why);
      continue;
    }
    if (reading->marked_invalid) continue;
    try {
      series.push(reading->time_s, reading->gap_m, reading->torque_nm,
                  rheology::derive_reading(cell, sample, to_reading(*reading)));
    } catch (const InputError& e) {
      ++out.skipped;
      out.problems.push_back(source + ":" + std::to_string(point.line) + ": " + e.what());
    }
  }
  out.steady = analyse_block(series, sample.surface_tension_n_m <= 0);
  return out;
}

}  // namespace meniscus::experiment
