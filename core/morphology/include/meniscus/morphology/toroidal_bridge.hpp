#pragma once
// The toroidal (circle-profile) approximation of a pendular bridge between two equal spheres
// (Fisher 1926; Lian, Thornton & Adams 1993; Willett et al., Langmuir 16, 9396, 2000): its
// meridian is an arc of a circle meeting each sphere at the contact angle. Gives the bridge's
// volume from its half-filling angle and, inverted, the half-filling angle from the volume, which
// the cluster rule needs. The phantom draws bridges with the same profile.
#include <utility>

namespace meniscus::morphology {

struct ToroidalMeniscus {
  double radius_m = 0;            // R of each sphere
  double gap_m = 0;               // surface separation h >= 0
  double half_filling_angle = 0;  // beta, rad: the wetted cap's half-angle, from the axis
  double contact_angle = 0;       // theta, rad
  double meridian_radius_m = 0;   // r1: the profile's circle
  double neck_radius_m = 0;       // r2: the bridge's radius in the mid-plane
  double half_height_m = 0;       // from the mid-plane to the contact line, along the axis
  double volume_m3 = 0;           // liquid outside both spheres
};

// The meniscus of half-filling angle `beta`; throws InputError when beta + theta >= pi/2 (no
// pendular bridge) or the neck closes (the gap too wide for that angle).
ToroidalMeniscus toroidal_meniscus(double radius_m, double gap_m, double beta,
                                   double contact_angle);

// The profile's radius at height z from the mid-plane (|z| <= half_height_m).
double profile_radius(const ToroidalMeniscus& meniscus, double z_m);

// The half-filling angle of a bridge of `volume_m3` (bisection on toroidal_meniscus's volume, to
// 1e-12 rad); throws InputError for a volume no pendular bridge at that gap holds.
double half_filling_angle(double volume_m3, double radius_m, double gap_m, double contact_angle);

// For grains of unequal radii: the equal-sphere bridge of radius 2 R* (R* = Ri Rj / (Ri + Rj), as
// physics.md section 3 uses for the forces), whose wetted neck radius R sin(beta) is carried to
// each grain: beta_k = asin(2 R* sin(beta) / R_k). Exact for equal grains; for unequal ones good
// for small bridges, where the liquid sits in the gap ~ rho^2 / (2 R*) of both curvatures.
std::pair<double, double> half_filling_angles(double volume_m3, double radius_i_m,
                                              double radius_j_m, double gap_m,
                                              double contact_angle);

}  // namespace meniscus::morphology
