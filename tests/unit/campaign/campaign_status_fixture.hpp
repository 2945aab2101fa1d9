#pragma once
// Campaign statuses and stored experiment steady states built by hand for the report's tests.
//
// example_status(): liquid content 0.03 at P* = 1, 2, 4 and dry, I = 0.001, 0.01 done (0.1 not):
//   mu_eff at the lowest I on mu_MC + C* / P* with mu_MC = 0.25, C* = 0.3 for P* = 2 and 4
//   (0.40, 0.325); P* = 1 lies 0.1 above the line (0.65), as the paper finds below P* = 2;
//   phi at the lowest I: 0.58, 0.60, 0.62; dry mu_d = 0.28 +- 0.005 at I = 0.001.
//   Errors: mu_eff 0.01 (the dry lowest 0.005), phi 0.002. The P* = 2, I = 0.001 cell measured
//   I = 0.0012. Left out: one running, one failed, one queued, one cancelled.
// example_experiments(): two at (0.031, P* 2.1 and 1.95) that match P* = 2, one dry, and two that
// match nothing (P* 2.5 is 25 % off, liquid content 0.04 is 33 % off).
#include <google/protobuf/struct.pb.h>

#include <optional>
#include <string>
#include <vector>

#include "meniscus/v1/campaign.pb.h"
#include "meniscus/v1/twin.pb.h"

namespace meniscus::campaign::testing {

struct CellValues {
  double mu_eff = 0;
  double mu_eff_err = 0.01;
  double solid_fraction = 0;
  double solid_fraction_err = 0.002;
};

// P* absent: dry (no liquid content either, as the grid expands dry cells).
inline v1::CampaignCell campaign_cell(std::optional<double> p_star, double inertial_number,
                                      const std::string& state,
                                      std::optional<CellValues> values = std::nullopt) {
  v1::CampaignCell cell;
  auto& grid = *cell.mutable_grid()->mutable_fields();
  if (p_star) {
    grid["reduced_pressure"].set_number_value(*p_star);
    grid["liquid_content"].set_number_value(0.03);
  } else {
    grid["reduced_pressure"].set_string_value("dry");
  }
  grid["inertial_number"].set_number_value(inertial_number);
  cell.set_state(state);
  if (values) {
    cell.set_mu_eff(values->mu_eff);
    cell.set_mu_eff_err(values->mu_eff_err);
    cell.set_solid_fraction(values->solid_fraction);
    cell.set_solid_fraction_err(values->solid_fraction_err);
  }
  return cell;
}

inline v1::CampaignStatus example_status() {
  v1::CampaignStatus status;
  status.set_id(7);
  status.set_name("fig8");
  const auto add = [&](v1::CampaignCell cell) {
    cell.set_index(static_cast<std::uint32_t>(status.cells_size()));
    *status.add_cells() = std::move(cell);
  };
  add(campaign_cell(1.0, 0.001, "done", CellValues{0.65, 0.01, 0.58}));
  add(campaign_cell(1.0, 0.01, "done", CellValues{0.70, 0.01, 0.57}));
  add(campaign_cell(1.0, 0.1, "running"));
  v1::CampaignCell measured = campaign_cell(2.0, 0.001, "done", CellValues{0.40, 0.01, 0.60});
  measured.set_measured_inertial_number(0.0012);
  add(measured);
  add(campaign_cell(2.0, 0.01, "done", CellValues{0.50, 0.01, 0.59}));
  add(campaign_cell(2.0, 0.1, "failed"));
  add(campaign_cell(4.0, 0.001, "done", CellValues{0.325, 0.01, 0.62}));
  add(campaign_cell(4.0, 0.01, "done", CellValues{0.45, 0.01, 0.61}));
  add(campaign_cell(4.0, 0.1, "queued"));
  add(campaign_cell(std::nullopt, 0.001, "done", CellValues{0.28, 0.005, 0.63}));
  add(campaign_cell(std::nullopt, 0.01, "done", CellValues{0.33, 0.01, 0.62}));
  add(campaign_cell(std::nullopt, 0.1, "cancelled"));
  return status;
}

// P* absent: dry.
inline v1::SteadyStateRecord experiment(double liquid_content, std::optional<double> p_star,
                                        double inertial_number, double mu_eff) {
  v1::SteadyStateRecord record;
  record.set_source("experiment");
  record.set_liquid_content(liquid_content);
  auto& values = *record.mutable_values();
  values.set_inertial_number(inertial_number);
  if (p_star) values.set_reduced_pressure(*p_star);
  values.set_mu_eff(mu_eff);
  values.set_mu_eff_err(0.01);
  values.set_solid_fraction(0.6);
  values.set_solid_fraction_err(0.003);
  return record;
}

inline std::vector<v1::SteadyStateRecord> example_experiments() {
  return {experiment(0.031, 2.1, 0.002, 0.42), experiment(0.031, 1.95, 0.02, 0.52),
          experiment(0.03, 2.5, 0.002, 0.37), experiment(0.04, 2.0, 0.002, 0.44),
          experiment(0.0, std::nullopt, 0.001, 0.27)};
}

}  // namespace meniscus::campaign::testing
