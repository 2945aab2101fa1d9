#include "meniscus/experiment/block_steady_state.hpp"

#include <cmath>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/steady_state.hpp"

namespace meniscus::experiment {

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
  auto stat = [&](const std::vector<double>& values) {
    return rheology::window_statistic(values, *window, options.blocks);
  };
  v1::SteadyState s;
  const auto mu = stat(series.mu_eff);
  const auto phi = stat(series.solid_fraction);
  const auto inertial = stat(series.inertial_number);
  const auto rate = stat(series.shear_rate_per_s);
  const auto sigma = stat(series.normal_stress_pa);
  const auto tau = stat(series.shear_stress_pa);
  const auto gap = stat(series.gap_m);
  const auto torque = stat(series.torque_nm);
  s.set_mu_eff(mu.mean);
  s.set_mu_eff_err(mu.standard_error);
  s.set_mu_eff_std(mu.standard_deviation);
  s.set_solid_fraction(phi.mean);
  s.set_solid_fraction_err(phi.standard_error);
  s.set_solid_fraction_std(phi.standard_deviation);
  s.set_inertial_number(inertial.mean);
  s.set_inertial_number_err(inertial.standard_error);
  s.set_inertial_number_std(inertial.standard_deviation);
  s.set_dry(dry);
  if (!dry) {
    const auto pstar = stat(series.reduced_pressure);
    s.set_reduced_pressure(pstar.mean);
    s.set_reduced_pressure_err(pstar.standard_error);
    s.set_reduced_pressure_std(pstar.standard_deviation);
  }
  s.set_shear_rate_per_s(rate.mean);
  s.set_shear_rate_err_per_s(rate.standard_error);
  s.set_shear_rate_std_per_s(rate.standard_deviation);
  s.set_normal_stress_pa(sigma.mean);
  s.set_normal_stress_err_pa(sigma.standard_error);
  s.set_normal_stress_std_pa(sigma.standard_deviation);
  s.set_shear_stress_pa(tau.mean);
  s.set_shear_stress_err_pa(tau.standard_error);
  s.set_shear_stress_std_pa(tau.standard_deviation);
  s.set_gap_m(gap.mean);
  s.set_gap_err_m(gap.standard_error);
  s.set_gap_std_m(gap.standard_deviation);
  s.set_torque_nm(torque.mean);
  s.set_torque_std_nm(torque.standard_deviation);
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
