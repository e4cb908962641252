// The Courant (CFL) limit of the leap-frog step: a wave must not cross more than a fraction C of a kernel's
// smoothing length in one step,
//   dt = C min_i t_i,   t_i = l_i / (sqrt(g d_i) + |u_i|)   (s; l the smoothing length, d the depth, u the velocity),
// t_i being the time a shallow-water wave carried by the flow takes to cross particle i's smoothing length.
#pragma once
#include <Eigen/Core>
#include <cmath>

#include "core/particle_set.hpp"

namespace swesph {

inline double crossing_time_s(double smoothing_length_m, double depth_m, double velocity_m_per_s,
                              double gravity_m_per_s2) {
  return smoothing_length_m / (std::sqrt(gravity_m_per_s2 * depth_m) + std::abs(velocity_m_per_s));
}

// min_i t_i over the particles (infinity for none; a NaN t_i is passed over). Exact, so the same bits for any
// number of threads.
double shortest_crossing_time_s(const ParticleSet& p, double gravity_m_per_s2);

// The first particle whose crossing time is the shortest, as a serial scan finds it (for diagnostics).
Eigen::Index time_step_limiting_particle(const ParticleSet& p, double gravity_m_per_s2);

}  // namespace swesph
