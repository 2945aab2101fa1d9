#include "meniscus/campaign/cohesion_fit.hpp"

#include <map>

namespace meniscus::campaign {

std::vector<CohesionFit> fit_cohesion(std::span<const CampaignPoint> points,
                                      double min_reduced_pressure) {
  // liquid content -> P* -> the point of lowest I.
  std::map<double, std::map<double, QuasistaticPoint>> lowest;
  for (const CampaignPoint& p : points) {
    if (!p.liquid_content || !p.reduced_pressure) continue;
    if (*p.reduced_pressure < min_reduced_pressure) continue;
    auto& by_pressure = lowest[*p.liquid_content];
    QuasistaticPoint candidate{*p.reduced_pressure, p.inertial_number, p.mu_eff, p.mu_eff_err};
    candidate.solid_fraction = p.solid_fraction;
    candidate.solid_fraction_err = p.solid_fraction_err;
    const auto [it, inserted] = by_pressure.emplace(*p.reduced_pressure, candidate);
    if (!inserted && p.inertial_number < it->second.inertial_number) it->second = candidate;
  }
  std::vector<CohesionFit> fits;
  for (const auto& [liquid_content, by_pressure] : lowest) {
    CohesionFit out;
    out.liquid_content = liquid_content;
    std::vector<rheology::DataPoint> data;
    for (const auto& [reduced_pressure, point] : by_pressure) {
      out.points.push_back(point);
      data.push_back({reduced_pressure, point.mu_eff, point.mu_eff_err});
    }
    if (data.size() < 2)
      out.note = "needs at least 2 values of P* (has " + std::to_string(data.size()) + ")";
    else
      out.fit = rheology::fit_mohr_coulomb(data);
    fits.push_back(std::move(out));
  }
  return fits;
}

}  // namespace meniscus::campaign
