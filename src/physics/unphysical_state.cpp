#include "physics/unphysical_state.hpp"

#include <cmath>

#include "physics/parallel_loops.hpp"

namespace swesph {

const char* unphysical_state(const ParticleSet& p, Eigen::Index i, const ChannelWalls& walls) {
  if (!std::isfinite(p.position_m[i])) return "has a non-finite position";
  if (!std::isfinite(p.velocity_m_per_s[i])) return "has a non-finite velocity";
  if (!std::isfinite(p.depth_m[i])) return "has a non-finite depth";
  if (!std::isfinite(p.acceleration_m_per_s2[i])) return "has a non-finite acceleration";
  if (p.depth_m[i] <= 0.0) return "has a depth that is not positive";
  if ((walls.left && p.position_m[i] < 0.0) || (walls.right && p.position_m[i] > walls.length_m))
    return "has passed through a wall";
  return nullptr;
}

Eigen::Index first_unphysical_particle(const ParticleSet& p, const ChannelWalls& walls) {
  const Eigen::Index count = p.position_m.size();
  const double *position = p.position_m.data(), *velocity = p.velocity_m_per_s.data(), *depth = p.depth_m.data(),
               *acceleration = p.acceleration_m_per_s2.data();
  const bool any = any_of_indices(count, kParallelFromLightLoops, [=](Eigen::Index i) {
    const double x = position[i];
    // | rather than ||: every test is evaluated, so there is no branch.
    return !std::isfinite(x) | !std::isfinite(velocity[i]) | !std::isfinite(depth[i]) |
           !std::isfinite(acceleration[i]) | !(depth[i] > 0.0) | (walls.left & (x < 0.0)) |
           (walls.right & (x > walls.length_m));
  });
  if (!any) return count;
  for (Eigen::Index i = 0; i < count; ++i)
    if (unphysical_state(p, i, walls) != nullptr) return i;
  return count;
}

}  // namespace swesph
