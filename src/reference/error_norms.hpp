// Error norms of a computed 1D field against a reference solution, and front/shock position finders.
//
// Over the N wet points (exact depth > dry_depth_m), with e = computed - exact:
//   paper L2 (the source paper's norm):  L2 = sqrt( (1/N) sum_i (e_i / phi_N_i)^2 ),
//        phi_N = exact depth for depth, sqrt(g * exact depth) for velocity (dimensionless; velocity as a Froude
//        number error)
//   RMS  = sqrt( (1/N) sum_i e_i^2 )   [m, m/s]
//   Linf = max_i |e_i|                 [m, m/s]
// Wetness is judged on the EXACT depth so that the normalisation never divides by zero and a spurious computed
// film ahead of a front does not enter the norm (the front position measures that error instead).
// With no wet point at all the norms are NaN, so that "nothing compared" can never read as "no error".
#pragma once

#include <cstddef>
#include <span>

#include "reference/reference_solution.hpp"

namespace swesph {

struct ErrorNorms {
  double paper_l2_depth;     // dimensionless, normalised by the exact depth
  double paper_l2_velocity;  // dimensionless, normalised by sqrt(g * exact depth)
  double rms_depth_m;
  double rms_velocity_m_per_s;
  double linf_depth_m;
  double linf_velocity_m_per_s;
  std::size_t wet_points;   // N, the points counted
  double l1_depth_m = 0.0;  // mean |depth error| over the same points (m); shocks converge at order ~1 in it
};

// Norms of (depth_m, velocity_m_per_s) sampled at x_m against ref at time t_s. The three spans must have equal size.
ErrorNorms compute_error_norms(std::span<const double> x_m, std::span<const double> depth_m,
                               std::span<const double> velocity_m_per_s, const ReferenceSolution& ref, double t_s,
                               double dry_depth_m, double gravity_m_per_s2 = 9.81);

// Wet/dry front: the largest x whose depth exceeds dry_depth_m; if the next point is dry, the linear interpolation
// to where depth crosses dry_depth_m between them. x_m must be ascending. NaN if no point is wet.
double front_position_m(std::span<const double> x_m, std::span<const double> depth_m, double dry_depth_m);

// Shock position: the rightmost i with depth_i > threshold_depth_m >= depth_{i+1}, linearly interpolated to the
// threshold crossing (for Stoker, threshold = mean of intermediate and downstream depth). x_m must be ascending.
// NaN if depth never falls through the threshold going left to right.
double shock_position_m(std::span<const double> x_m, std::span<const double> depth_m, double threshold_depth_m);
// A standing shock or hydraulic jump, the depth rising downstream: the rightmost upward crossing of the threshold.
double rising_shock_position_m(std::span<const double> x_m, std::span<const double> depth_m, double threshold_depth_m);

}  // namespace swesph
