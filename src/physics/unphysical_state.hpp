// A particle state the solver cannot go on from: a non-finite position, velocity, depth or acceleration, a depth
// that is not positive (d > 0 is what the summation and the wave speed sqrt(g d) need), or a particle beyond a
// wall (the ghosts mirror particles inside the channel; one outside has gone through it).
#pragma once
#include <Eigen/Core>

#include "core/particle_set.hpp"

namespace swesph {

struct ChannelWalls {
  bool left = false, right = false;  // a wall at x = 0, at x = length_m
  double length_m = 0.0;
};

// What is wrong with particle i, or nullptr if nothing.
const char* unphysical_state(const ParticleSet& p, Eigen::Index i, const ChannelWalls& walls);

// The first particle with something wrong, as a serial scan finds it, or p.size() if none. Nearly every step finds
// nothing: a first pass runs the tests without a branch per particle, and the scan that names one runs only then.
Eigen::Index first_unphysical_particle(const ParticleSet& p, const ChannelWalls& walls);

}  // namespace swesph
