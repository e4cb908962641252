// Times the depth iteration (sum_wetted_area: per-particle Newton solves of A_i = sum_j m_ij W(x_ij, C_i/A_i)) on
// the input a real step gives it: particles just drifted, the previous step's areas as the starting iterate. Flat
// bed: one pass of plain sums. Over a bump: the bed-coupled (surface-datum) masses, repeated in Jacobi passes over
// the particles whose neighbours changed, as compute_rates runs it for any bed that is not flat.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "dam_break_states.hpp"
#include "physics/kernel.hpp"
#include "physics/wetted_area_summation.hpp"

namespace swesph::bench {
namespace {

void time_depth_iteration(benchmark::State& state, Bed bed) {
  const Simulation& sim = developed_dam_break(static_cast<int>(state.range(0)), bed);
  const Scene& scene = sim.scene();
  DepthIterationInput input = next_step_depth_input(sim);
  const Kernel kernel(scene.particles.kernel);
  const Eigen::ArrayXd reference_length = input.particles.column("reference_length_m");
  SummationSettings settings;
  settings.relative_tolerance = scene.numerics.depth_tolerance;
  settings.max_iterations = scene.numerics.max_depth_iterations;
  const bool bed_coupled = bed == Bed::Bump;
  SummationStats stats;
  for (auto _ : state) {
    input.restore_previous_areas();
    stats =
        sum_wetted_area(input.particles, input.cloud, kernel, sim.section(), reference_length, settings, bed_coupled);
    benchmark::DoNotOptimize(input.particles.wetted_area.data());
    benchmark::ClobberMemory();
  }
  const auto n = static_cast<double>(input.particles.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(input.particles.size()));
  state.counters["newton_iterations_per_particle"] = static_cast<double>(stats.newton_iterations) / n;
  state.counters["passes"] = static_cast<double>(stats.passes);
}

void BM_DepthIterationFlatBed(benchmark::State& state) { time_depth_iteration(state, Bed::Flat); }
BENCHMARK(BM_DepthIterationFlatBed)->Apply(over_particle_counts);

void BM_DepthIterationOverBump(benchmark::State& state) { time_depth_iteration(state, Bed::Bump); }
BENCHMARK(BM_DepthIterationOverBump)->Apply(over_particle_counts);

}  // namespace
}  // namespace swesph::bench
