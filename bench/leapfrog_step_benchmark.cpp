// Times one whole leap-frog step of the wet dam break (Simulation::advance_to one stable time step on): kicks,
// drift, sort, neighbour cloud, depth iteration, accelerations and the state check, everything a run repeats.
// The run starts from the dam at rest and is restarted, untimed, before it would pass the case's duration. The
// timing includes one CFL scan more than a run makes (the step length asked for; advance_to finds it again).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <optional>

#include "dam_break_states.hpp"

namespace swesph::bench {
namespace {

void BM_LeapFrogStep(benchmark::State& state) {
  const Scene scene = dam_break_scene(static_cast<int>(state.range(0)), Bed::Flat);
  std::optional<Simulation> sim(std::in_place, scene);
  for (auto _ : state) {
    double dt = sim->stable_time_step_s();
    if (sim->time_s() + 2.0 * dt > scene.duration_s) {
      state.PauseTiming();
      sim.emplace(scene);
      dt = sim->stable_time_step_s();
      state.ResumeTiming();
    }
    sim->advance_to(sim->time_s() + dt);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim->particles().size()));
}
BENCHMARK(BM_LeapFrogStep)->Apply(over_particle_counts);

}  // namespace
}  // namespace swesph::bench
