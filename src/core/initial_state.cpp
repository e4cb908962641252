#include "core/initial_state.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace swesph {

std::function<double(double)> initial_depth_profile(const Scene& scene, const std::function<double(double)>& bed) {
  const InitialSpec init = scene.initial;
  if (init.type == InitialStateType::LakeAtRest)
    return [init, bed](double x) { return std::max(0.0, init.surface_elevation_m - bed(x)); };
  return [init](double x) { return x < init.dam_position_m ? init.upstream_depth_m : init.downstream_depth_m; };
}

ParticleSet place_particles(const Scene& scene, const CrossSection& section,
                            const std::function<double(double)>& target_depth,
                            const std::function<double(double)>& bed) {
  const double length = scene.channel.length_m;
  const std::size_t n = static_cast<std::size_t>(scene.particles.count);
  // Cumulative wetted volume on a fine grid (linear within cells), to place equal-volume particles.
  const std::size_t cells = std::max<std::size_t>(64 * n, 100000);
  const double cell = length / static_cast<double>(cells);
  std::vector<double> cumulative(cells + 1, 0.0);
  double wet_begin = length, wet_end = 0.0;
  for (std::size_t k = 0; k < cells; ++k) {
    const double xm = (static_cast<double>(k) + 0.5) * cell;
    const double depth = target_depth(xm);
    cumulative[k + 1] = cumulative[k] + section.area_m2(depth, xm) * cell;
    if (depth > 0.0) {
      wet_begin = std::min(wet_begin, xm - 0.5 * cell);
      wet_end = std::max(wet_end, xm + 0.5 * cell);
    }
  }
  if (wet_end <= wet_begin) throw std::invalid_argument("the initial state holds no water");
  const double total = cumulative.back();

  ParticleSet p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    double x = 0.0;
    if (scene.particles.spacing == ParticleSpacing::EqualVolume) {
      const double target = (static_cast<double>(i) + 0.5) * total / static_cast<double>(n);
      const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
      const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()), 1, cells);
      const double fraction = (target - cumulative[k - 1]) / (cumulative[k] - cumulative[k - 1]);
      x = (static_cast<double>(k - 1) + fraction) * cell;
      p.volume[e] = total / static_cast<double>(n);
    } else {
      const double spacing = (wet_end - wet_begin) / static_cast<double>(n);
      x = wet_begin + (static_cast<double>(i) + 0.5) * spacing;
      p.volume[e] = section.area_m2(target_depth(x), x) * spacing;
    }
    p.position_m[e] = x;
    p.bed_elevation_m[e] = bed(x);
    p.depth_m[e] = target_depth(x);
    p.wetted_area[e] = section.area_m2(p.depth_m[e], x);
    p.smoothing_constant[e] = scene.particles.smoothing_ratio * p.volume[e];
    p.smoothing_length_m[e] = p.smoothing_constant[e] / p.wetted_area[e];
    p.grad_h_omega[e] = 1.0;
  }
  return p;
}

}  // namespace swesph
