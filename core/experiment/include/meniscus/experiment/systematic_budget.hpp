#pragma once
// The systematic uncertainty of an experiment's steady state: the calibration budget of the cell
// and sample files propagated to first order through Eq. 4, 5 (mu_eff = tau / sigma_n) and Eq. 8
// (phi = m / (pi rho h (R_o^2 - R_i^2))), each source independent, summed in quadrature. The
// statistical standard error of thousands of readings hides none of these: they shift every
// reading of the run alike.
#include "meniscus/rheology/annular_cell.hpp"
#include "meniscus/v1/lab.pb.h"

namespace meniscus::experiment {

// One standard deviation of each source. The defaults hold for a stress-controlled lab rheometer
// with an annular cell when the files state nothing:
// - torque 1 %: manufacturers quote the torque transducer within 0.5 % of the reading; a yearly
//   calibration and temperature drift double it;
// - normal force 2 %: normal-force transducers are less accurate than the torque's, and at the
//   few newtons of a granular sample a full-scale spec of 0.5 % is a few % of the reading;
// - gap zero 10 um: the zero is set by touching the empty cell, reproducible to a few um, and
//   the grains' rough bed shifts it by a fraction of their size;
// - radii 20 um each: a machining tolerance of +-0.02 mm on a turned cup and plate;
// - mass 0.1 %: a 0.01 g balance on a sample of tens of grams, plus what sticks to the funnel.
struct CalibrationBudget {
  double torque_rel = 0.01;
  double normal_force_rel = 0.02;
  double gap_zero_m = 10e-6;
  double radius_m = 20e-6;
  double mass_rel = 0.001;
};

// The file's values where given, the defaults elsewhere.
CalibrationBudget calibration_budget(const v1::Cell& cell, const v1::Sample& sample);

struct SystematicUncertainty {
  double mu_eff = 0;
  double solid_fraction = 0;
};

// For a steady state of mean mu_eff, phi, sigma_n and gap h in `cell`, with grains of mass m.
SystematicUncertainty propagate(const CalibrationBudget& budget, const rheology::AnnularCell& cell,
                                double grain_mass_kg, const v1::SteadyState& steady);

// propagate() with the files' budget, written into steady's *_systematic fields.
void add_systematic_uncertainty(const v1::Cell& cell, const v1::Sample& sample,
                                v1::SteadyState& steady);

}  // namespace meniscus::experiment
