#pragma once
// Student's t distribution, for significance tests whose noise level is itself estimated from a
// handful of block means (few degrees of freedom): a "2 sigma" test must then use a wider
// threshold than 2 to keep the Gaussian false-alarm rate.

namespace meniscus::rheology {

// P(|T| > t) for Student's t with the given (positive, possibly fractional) degrees of freedom.
double student_t_two_sided_tail(double t, double degrees_of_freedom);

// The threshold t whose two-sided tail equals that of `gaussian_sigma` standard normal sigmas,
// e.g. 2 sigma (4.55 %) with 8 degrees of freedom gives t = 2.45.
double student_t_equivalent_of_gaussian_sigma(double gaussian_sigma, double degrees_of_freedom);

}  // namespace meniscus::rheology
