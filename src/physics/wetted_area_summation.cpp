#include "physics/wetted_area_summation.hpp"

#include <algorithm>
#include <cmath>

#include "physics/neighbour_search.hpp"

namespace swesph {

namespace {

// One pass of per-particle Newton solves with the neighbours' masses m_ij held fixed.
// Returns the largest relative change of any particle's area.
double summation_pass(ParticleSet& p, const NeighbourCloud& cloud, const Kernel& kernel, const CrossSection& section,
                      const Eigen::ArrayXd& reference_length, const SummationSettings& settings, bool bed_coupled,
                      SummationStats& stats) {
  const std::span<const double> x(cloud.position_m);
  IndexRange hint{cloud.first_real, cloud.first_real};
  double largest_change = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const double xi = p.position_m[i];
    const double constant = p.smoothing_constant[i];
    const double l_cap = settings.max_smoothing_growth * reference_length[i];
    const double previous_area = p.wetted_area[i] > 0.0 ? p.wetted_area[i] : constant / reference_length[i];
    double area = previous_area;
    const double zi = p.bed_elevation_m[i];
    const double width = section.top_width_m(p.depth_m[i], xi);
    double omega = 1.0;
    double l = constant / area;
    const auto sums = [&](double length, double& sum, double& sum_dl) {
      hint = range_within(x, xi, Kernel::support_factor * length, hint);
      sum = 0.0;
      sum_dl = 0.0;
      for (std::size_t j = hint.begin; j < hint.end; ++j) {
        const double r = xi - x[j];
        double m = cloud.volume[j];
        if (bed_coupled) m += cloud.volume[j] / cloud.wetted_area[j] * width * (cloud.bed_elevation_m[j] - zi);
        sum += m * kernel.value(r, length);
        sum_dl += m * kernel.d_dl(r, length);
      }
    };
    double residual = 0.0;
    for (int it = 0; it < settings.max_iterations; ++it) {
      l = std::min(constant / area, l_cap);
      double sum = 0.0, sum_dl = 0.0;
      sums(l, sum, sum_dl);
      ++stats.newton_iterations;
      if (l >= l_cap) {  // capped: the area is the plain sum at the capped length
        area = sum;
        omega = 1.0;
        ++stats.capped_particles;
        residual = 0.0;
        break;
      }
      omega = 1.0 + (l / area) * sum_dl;
      const double f = area - sum;
      // Newton step on F(A); keep the area positive if Omega misbehaves far from the root.
      double next = area - f / (omega > 0.1 ? omega : 1.0);
      next = std::clamp(next, 0.5 * area, 2.0 * area);
      residual = std::abs(next - area) / area;
      area = next;
      if (residual < settings.relative_tolerance) break;
    }
    stats.worst_relative_residual = std::max(stats.worst_relative_residual, residual);
    largest_change = std::max(largest_change, std::abs(area - previous_area) / previous_area);
    p.wetted_area[i] = area;
    p.smoothing_length_m[i] = std::min(constant / area, l_cap);
    p.grad_h_omega[i] = omega;
  }
  return largest_change;
}

}  // namespace

SummationStats sum_wetted_area(ParticleSet& p, NeighbourCloud& cloud, const Kernel& kernel, const CrossSection& section,
                               const Eigen::ArrayXd& reference_length, const SummationSettings& settings,
                               bool bed_coupled) {
  SummationStats stats;
  for (int pass = 0; pass < settings.max_iterations; ++pass) {
    ++stats.passes;
    const double change = summation_pass(p, cloud, kernel, section, reference_length, settings, bed_coupled, stats);
    if (!bed_coupled || change < settings.relative_tolerance) break;
    refresh_ghost_fields(cloud, p);
  }
  return stats;
}

}  // namespace swesph
