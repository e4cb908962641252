// Monaghan artificial viscosity (Monaghan 1992, in its shallow-water form), for approaching pairs only
// (u_ij x_ij < 0, u_ij = u_i - u_j, x_ij = x_i - x_j):
//   Pi_ij = (-alpha cbar mu_ij + beta mu_ij^2) / Abar,   mu_ij = lbar u_ij x_ij / (x_ij^2 + 0.01 lbar^2),
//   a_i^v = -sum_j V_j Pi_ij Wbar'_ij,
// with c = sqrt(g d) the wave speed, bars the pair means and Wbar' the mean of the two kernel gradients. The
// pair term is antisymmetric, so it conserves momentum; it only acts in compression, where shocks form.
// alpha and beta come from the case's [viscosity] table (the paper used 2 and 0).
#pragma once
#include "scene/scene.hpp"

namespace swesph {

class MonaghanViscosity {
 public:
  explicit MonaghanViscosity(const ViscositySpec& spec) : alpha_(spec.alpha), beta_(spec.beta) {}

  // Pi_ij (m/s^2 per unit of V_j Wbar') for one pair; 0 for a receding pair.
  double pair_term(double separation_m, double velocity_difference_m_per_s, double mean_smoothing_length_m,
                   double mean_wave_speed_m_per_s, double mean_area) const {
    // Evaluated for every pair and then selected, without a branch: the momentum loop runs pairs in vector lanes.
    const double mu = mean_smoothing_length_m * velocity_difference_m_per_s * separation_m /
                      (separation_m * separation_m + 0.01 * mean_smoothing_length_m * mean_smoothing_length_m);
    const double pi = (-alpha_ * mean_wave_speed_m_per_s * mu + beta_ * mu * mu) / mean_area;
    return velocity_difference_m_per_s * separation_m < 0.0 ? pi : 0.0;
  }

 private:
  double alpha_, beta_;
};

}  // namespace swesph
