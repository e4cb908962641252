// Times the profile output (interpolate_profile: depth, velocity and discharge at fixed chainage points) on the
// grid a run writes by default, spaced at the finest particle spacing, from the particles with their ghosts, as
// each output record does. Items are particles; the grid has about twice as many points (the shallow reach's
// particles are ten times wider apart than the deep reach's, whose spacing sets the grid).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "core/scene_run.hpp"
#include "dam_break_states.hpp"
#include "output/profile_interpolation.hpp"

namespace swesph::bench {
namespace {

void BM_ProfileInterpolationOnParticleGrid(benchmark::State& state) {
  const Simulation& sim = developed_dam_break(static_cast<int>(state.range(0)), Bed::Flat);
  const Scene& scene = sim.scene();
  const ParticleSet& p = sim.particles();
  const Eigen::ArrayXd spacing = p.volume / p.wetted_area;
  const std::vector<double> chainage = output_chainage(scene, spacing.minCoeff());
  const NeighbourCloud cloud = sim.neighbour_cloud();
  const ParticleView view{cloud.position_m,         cloud.volume,           cloud.depth_m,
                          cloud.smoothing_length_m, cloud.velocity_m_per_s, cloud.bed_elevation_m};
  const auto bed = [&sim](double x) { return sim.bathymetry().elevation_m(x); };
  const auto width = [&sim](double x) { return sim.section().top_width_m(0.0, x); };
  for (auto _ : state) {
    ProfileFields fields =
        interpolate_profile(chainage, view, scene.numerics.dry_depth_m, bed, width, scene.particles.kernel);
    benchmark::DoNotOptimize(fields.water_depth_m.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.size()));
  state.counters["grid_points"] = static_cast<double>(chainage.size());
}
BENCHMARK(BM_ProfileInterpolationOnParticleGrid)->Apply(over_particle_counts);

}  // namespace
}  // namespace swesph::bench
