#include "transport/sph_dispersion.hpp"

#include <algorithm>
#include <cmath>

#include "physics/neighbour_search.hpp"

namespace swesph::transport {

namespace {

// F_ij = -x_ij Wbar'_ij / (x_ij^2 + 0.01 lbar^2), the gradients' mean over the two smoothing lengths.
template <class Cloud>
double pair_factor(const Cloud& cloud, const Kernel& kernel, std::size_t i, std::size_t j) {
  const double r = cloud.position_m[i] - cloud.position_m[j];
  const double li = cloud.smoothing_length_m[i], lj = cloud.smoothing_length_m[j], mean_length = 0.5 * (li + lj);
  const double gradient = 0.5 * (kernel.gradient(r, li) + kernel.gradient(r, lj));
  return -r * gradient / (r * r + 0.01 * mean_length * mean_length);
}

}  // namespace

void SphDispersion::build(const NeighbourCloud& cloud, std::span<const double> coefficient, const Kernel& kernel) {
  // Second-moment normalisation: N_i = sum_j (V_j/A_j) F_ij x_ij^2 is 1 for the continuous kernel but not on a
  // lattice (0.99 for the cubic spline at l = dx, which would make variances grow 1 % slow). Dividing F_ij by
  // (N_i + N_j)/2 makes the operator exact for a quadratic concentration wherever the sums are whole, and keeps
  // the pairs symmetric, so conservation is untouched.
  const std::vector<IndexRange> all = interaction_ranges(cloud.position_m, cloud.smoothing_length_m, 0, cloud.size());
  std::vector<double> second_moment(cloud.size(), 1.0);
  pair_factor_.clear();
  std::size_t first_real_pair = 0;  // the rate pass reads the real entries' factors from here on, in stored order
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (i == cloud.first_real) first_real_pair = pair_factor_.size();
    double sum = 0.0;
    for (std::size_t j = all[i].begin; j < all[i].end; ++j) {
      if (j == i) continue;
      const double r = cloud.position_m[i] - cloud.position_m[j];
      const double factor = pair_factor(cloud, kernel, i, j);
      pair_factor_.push_back(factor);
      sum += cloud.volume[j] / cloud.wetted_area[j] * factor * r * r;
    }
    // Entries at the cloud's outer edges see a truncated sum: they keep the continuous value.
    const bool whole = i >= cloud.first_real && i < cloud.first_real + cloud.real_count;
    if (whole && sum > 0.0) second_moment[i] = sum;
  }
  offsets_.assign(1, 0);
  neighbour_.clear();
  rate_.clear();
  largest_rate_sum_ = 0.0;
  std::size_t pair = first_real_pair;
  for (std::size_t k = 0; k < cloud.real_count; ++k) {
    const std::size_t i = cloud.first_real + k;
    const double ai = cloud.wetted_area[i];
    double sum = 0.0;
    for (std::size_t j = all[i].begin; j < all[i].end; ++j) {
      if (j == i) continue;
      const double f = pair_factor_[pair++] * 2.0 / (second_moment[i] + second_moment[j]);
      if (!(f > 0.0)) continue;
      const double aj = cloud.wetted_area[j];
      const double a = (cloud.volume[j] / aj) * (ai * coefficient[i] + aj * coefficient[j]) * f / ai;
      if (!(a > 0.0)) continue;
      neighbour_.push_back(j);
      rate_.push_back(a);
      sum += a;
    }
    offsets_.push_back(neighbour_.size());
    largest_rate_sum_ = std::max(largest_rate_sum_, sum);
  }
}

std::size_t SphDispersion::substeps(double dt_s) const {
  const double needed = dt_s * largest_rate_sum_;
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(needed * (1.0 + 1e-12))));
}

SphDispersion::BoundaryExchange SphDispersion::advance(std::span<double> c, double dt_s, std::size_t substeps,
                                                       const NeighbourCloud& cloud) const {
  BoundaryExchange exchange;
  const double dt = dt_s / static_cast<double>(substeps);
  const std::size_t first = cloud.first_real, last = cloud.first_real + cloud.real_count;
  change_.resize(cloud.real_count);
  for (std::size_t step = 0; step < substeps; ++step) {
    for (std::size_t k = 0; k < cloud.real_count; ++k) {
      const std::size_t i = first + k;
      double sum = 0.0;
      for (std::size_t p = offsets_[k]; p < offsets_[k + 1]; ++p) {
        const std::size_t j = neighbour_[p];
        const double flux = rate_[p] * (c[j] - c[i]);
        sum += flux;
        if (j < first) exchange.left += cloud.volume[i] * flux * dt;
        if (j >= last) exchange.right += cloud.volume[i] * flux * dt;
      }
      change_[k] = dt * sum;
    }
    for (std::size_t k = 0; k < cloud.real_count; ++k) c[first + k] += change_[k];
  }
  return exchange;
}

}  // namespace swesph::transport
