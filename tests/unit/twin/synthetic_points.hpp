#pragma once
// Steady states drawn from known laws (physics.md section 7), for the twin's tests.
#include <cstdint>
#include <optional>

#include "meniscus/rheology/fits.hpp"
#include "meniscus/twin/steady_point.hpp"

namespace meniscus::twin::testing {

// Polystyrene 0.5 mm in silicone oil at eps = 0.03 (examples/samples).
inline MaterialKey wet_polystyrene() {
  return {0.09, 0.0005, 1050, 0.03, 0.0206};
}

struct KnownLaws {
  double mu_0 = 0.28, mu_2 = 0.75, inertial_number_0 = 0.3;
  double phi_0 = 0.612, phi_c = 0.25, phi_beta = 0.9;
  double mu(double i) const { return rheology::jop_friction(i, mu_0, mu_2, inertial_number_0); }
  double phi(double i) const { return rheology::solid_fraction_law(i, phi_0, phi_c, phi_beta); }
};

inline SteadyPoint point_on(const KnownLaws& laws, Source source, std::uint64_t id, double i,
                            std::optional<double> p_star, double mu_err = 0.005,
                            double phi_err = 0.002) {
  SteadyPoint p;
  p.source = source;
  p.owner_id = id;
  p.material = wet_polystyrene();
  if (!p_star) p.material.liquid_content = p.material.surface_tension_n_m = 0;
  p.inertial_number = i;
  p.reduced_pressure = p_star;
  p.mu_eff = {laws.mu(i), mu_err};
  p.solid_fraction = {laws.phi(i), phi_err};
  return p;
}

}  // namespace meniscus::twin::testing
