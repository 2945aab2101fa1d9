#pragma once
// A campaign's grid expanded into cells, each a full scene.
//
// Axes (keys of the campaign's `grid`, each a non-empty list):
// - inertial_number: replaces shear.inertial_number (and drops a base shear_rate_per_s);
// - reduced_pressure: a number replaces shear.reduced_pressure (and drops a base
//   normal_stress_pa); the base scene must be wet (effects.capillary);
// - liquid_content: replaces effects.capillary.liquid_content (and drops a base
//   bridge_volume_m3), so the bridge volume follows physics.md section 3;
// - any other scalar scene field by its path ("material.friction", "grains.count").
// Order: reduced_pressure (as listed), then liquid_content, inertial_number, then the other axes
// in the order of their names; the last axis varies fastest. An absent axis keeps the base's.
//
// "dry" on the P* axis: the same grains with no liquid (effects.capillary and
// effects.viscous_bridge removed) at the normal stress sigma_n of
//   1. the base scene's shear.normal_stress_pa when it gives one, else
//   2. the largest numeric P* of the axis (else the base's shear.reduced_pressure): the wet state
//      closest to dry, whose curve the dry one should meet as P* grows.
// A dry state has no P* (P* = sigma_n d^2 / F0 needs a liquid), so "the same sigma_n" must come
// from one of the wet states; at a fixed stiffness level the dry rheology does not depend on
// sigma_n at all, so one dry column per I suffices. Dry cells do not vary with liquid content:
// they are expanded once (per I and other axes), not once per liquid content, and carry no
// liquid_content value.
#include <google/protobuf/struct.pb.h>

#include <cstdint>
#include <string>
#include <vector>

#include "meniscus/v1/campaign.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::campaign {

// The named axes' keys in a campaign's (and a cell's) grid.
inline constexpr const char* kInertialNumber = "inertial_number";
inline constexpr const char* kReducedPressure = "reduced_pressure";
inline constexpr const char* kLiquidContent = "liquid_content";
inline constexpr const char* kDryValue = "dry";

struct Cell {
  std::uint32_t index = 0;        // grid order
  google::protobuf::Struct grid;  // this cell's value of each axis the file gives
  v1::Scene scene;                // named "<campaign>: I = ..., P* = ..."; accuracy block kept
};

// Throws InputError naming the axis ("grid.reduced_pressure[2]", "grid.material.friction_coef")
// and what is wrong with it.
std::vector<Cell> expand_grid(const v1::Campaign& campaign, const v1::Scene& base);

// The axes these grids have, in the order the grid varies them (reduced_pressure,
// liquid_content, inertial_number, then the others by name), for tables and JSON.
std::vector<std::string> grid_axes(const std::vector<const google::protobuf::Struct*>& grids);

// "I = 0.01, P* = dry, liquid content = 0.03": the cell's grid values, for names and tables.
std::string cell_label(const google::protobuf::Struct& grid);

}  // namespace meniscus::campaign
