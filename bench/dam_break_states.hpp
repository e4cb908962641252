// The particle states the kernel benchmarks time: the shipped wet dam break (the default case, depth ratio 0.1) at
// a chosen particle count, built and stepped by the solver itself, so each kernel sees the positions, depths,
// smoothing lengths and ghosts it sees in a run. Built once per count and kept: a million-particle state takes
// seconds to make, and Google Benchmark calls each benchmark several times.
#pragma once
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "core/particle_set.hpp"
#include "core/simulation.hpp"
#include "physics/ghost_walls.hpp"
#include "scene/scene.hpp"

namespace swesph::bench {

// Every kernel benchmark runs at 1e3, 1e4, 1e5 and 1e6 particles.
inline void over_particle_counts(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMicrosecond);
}

enum class Bed { Flat, Bump };

// The default case with `count` particles; Bed::Bump lays a 0.5 m parabolic bump along the whole channel, so
// every particle's depth is summed from its own bed (the bed-coupled summation).
Scene dam_break_scene(int count, Bed bed);

// That scene a few leap-frog steps in (the dam has started to break, the depths are the solver's).
const Simulation& developed_dam_break(int count, Bed bed);

// What the depth iteration is given at the next step of `sim`: the particles kicked and drifted as the step's
// first half moves them (sorted, bed elevations updated), still holding the previous step's areas, which start
// the Newton solves; and their neighbour cloud with ghosts, holding the previous areas too (the bed-coupled
// masses read them). The iteration overwrites the areas, so each timed call first restores them.
struct DepthIterationInput {
  ParticleSet particles;
  NeighbourCloud cloud;
  Eigen::ArrayXd previous_particle_area;
  std::vector<double> previous_cloud_area;
  void restore_previous_areas();
};
DepthIterationInput next_step_depth_input(const Simulation& sim);

}  // namespace swesph::bench
