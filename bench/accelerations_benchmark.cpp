// Times the momentum equation (compute_accelerations: the surface-datum pressure sum plus Monaghan viscosity over
// every interacting pair) on the developed wet dam break, with the cloud the solver hands it (ghost fields
// refreshed after the depth iteration).
#include <benchmark/benchmark.h>

#include <cstdint>

#include "dam_break_states.hpp"
#include "physics/kernel.hpp"
#include "physics/momentum_equation.hpp"

namespace swesph::bench {
namespace {

void BM_AccelerationsWithViscosity(benchmark::State& state) {
  const Simulation& sim = developed_dam_break(static_cast<int>(state.range(0)), Bed::Flat);
  const Scene& scene = sim.scene();
  if (!scene.viscosity) {
    state.SkipWithError("the default case has no [viscosity] table");
    return;
  }
  ParticleSet particles = sim.particles();
  const NeighbourCloud cloud = sim.neighbour_cloud();
  const Kernel kernel(scene.particles.kernel);
  const MomentumTerms terms{scene.gravity_m_per_s2, scene.viscosity, scene.numerics.surface_gradient};
  for (auto _ : state) {
    compute_accelerations(particles, cloud, kernel, sim.section(), terms);
    benchmark::DoNotOptimize(particles.acceleration_m_per_s2.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(particles.size()));
}
BENCHMARK(BM_AccelerationsWithViscosity)->Apply(over_particle_counts);

}  // namespace
}  // namespace swesph::bench
