#include "physics/courant_limit.hpp"

#include <cmath>

#include "physics/parallel_loops.hpp"

namespace swesph {

double shortest_crossing_time_s(const ParticleSet& p, double gravity_m_per_s2) {
  // The columns' own pointers, so that the loop does not reload them from the set after each lane.
  const double *length = p.smoothing_length_m.data(), *depth = p.depth_m.data(), *velocity = p.velocity_m_per_s.data();
  return minimum_over_indices(p.depth_m.size(), kParallelFromLightLoops, [=](Eigen::Index i) {
    return crossing_time_s(length[i], depth[i], velocity[i], gravity_m_per_s2);
  });
}

Eigen::Index time_step_limiting_particle(const ParticleSet& p, double gravity_m_per_s2) {
  const double shortest = shortest_crossing_time_s(p, gravity_m_per_s2);
  const Eigen::Index count = p.depth_m.size();
  for (Eigen::Index i = 0; i < count; ++i)
    if (crossing_time_s(p.smoothing_length_m[i], p.depth_m[i], p.velocity_m_per_s[i], gravity_m_per_s2) == shortest)
      return i;
  return 0;  // every time is NaN: particle 0 stands for them
}

}  // namespace swesph
