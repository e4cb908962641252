#include "physics/wetted_area_summation.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "physics/neighbour_search.hpp"
#include "physics/pair_block.hpp"

namespace swesph {

namespace {

// What a neighbour weighs in the sum: its volume (a flat bed), its surface-datum mass over i's bed (a constant-width
// rectangle), or its section-datum mass (any other section). A template parameter, so the hot loop holds one.
enum class Masses { Volume, SurfaceDatum, SectionDatum };

// Particles whose first Newton iterate is summed together (physics/pair_block.hpp).
constexpr std::size_t kBlock = kPairBlock;
constexpr int kBlocksPerChunk = std::max<int>(1, kParticleChunk / static_cast<int>(kBlock));

// One pass of per-particle Newton solves with the neighbours' masses m_ij held fixed, over the
// particles flagged in `active`. Flags in `changed` the particles whose area moved by more than the
// tolerance.
template <Masses kMasses, class K>
void summation_pass(K kernel, ParticleSet& p, const NeighbourCloud& cloud, const CrossSection& section,
                    const Eigen::ArrayXd& reference_length, const SummationSettings& settings,
                    const std::vector<char>& active, std::vector<char>& changed, SummationStats& stats) {
  const std::span<const double> x(cloud.position_m);
  // Datum masses: each neighbour's length V_j/A_j, and for the section datum its surface z_j + d_j (fixed during a
  // pass).
  thread_local std::vector<double> length_j, surface_j;
  if constexpr (kMasses != Masses::Volume) {
    const std::size_t entries = cloud.size();
    length_j.resize(entries);
    if (kMasses == Masses::SectionDatum) surface_j.resize(entries);
    std::vector<double>& lengths_out = length_j;
    std::vector<double>& surfaces_out = surface_j;
#pragma omp parallel for schedule(static) if (entries > kParallelFromLightLoops)
    for (std::size_t j = 0; j < entries; ++j) {
      lengths_out[j] = cloud.volume[j] / cloud.wetted_area[j];
      if constexpr (kMasses == Masses::SectionDatum) surfaces_out[j] = cloud.bed_elevation_m[j] + cloud.depth_m[j];
    }
  }
  const std::vector<double>& lengths = length_j;
  const std::vector<double>& surfaces = surface_j;
  // Quadratic convergence: a Newton step of relative size delta leaves an error ~ delta^2, so a step
  // below sqrt(tolerance) is accepted without one more evaluation of the sums.
  const double accept_step = std::sqrt(settings.relative_tolerance);
  // m_ij W and m_ij dW/dl of neighbour j for particle i (its position, bed and width; 1/l at this iterate).
  const auto add_pair = [&](std::size_t j, double xi, double zi, double width, double inverse_length, double& sum,
                            double& sum_dl) {
    double m = cloud.volume[j];
    if constexpr (kMasses == Masses::SectionDatum)
      m = section_datum_mass(lengths[j], surfaces[j], zi, xi, section);
    else if constexpr (kMasses == Masses::SurfaceDatum)
      m = surface_datum_mass(cloud.volume[j], lengths[j], width, cloud.bed_elevation_m[j], zi);
    double w, w_dl;
    kernel.value_and_d_dl(xi - x[j], inverse_length, w, w_dl);
    sum += m * w;
    sum_dl += m * w_dl;
  };
  long long newton_iterations = 0, capped_particles = 0, unconverged = 0;
  // Each particle's solve reads only the cloud and writes only its own entries, so the result is the same for any
  // number of threads.
  const auto count = static_cast<std::ptrdiff_t>(p.size());
  const auto blocks = (count + static_cast<std::ptrdiff_t>(kBlock) - 1) / static_cast<std::ptrdiff_t>(kBlock);
#pragma omp parallel for schedule(dynamic, kBlocksPerChunk) \
    reduction(+ : newton_iterations, capped_particles, unconverged) if (p.size() > kParallelFrom)
  for (std::ptrdiff_t block = 0; block < blocks; ++block) {
    const std::size_t k0 = static_cast<std::size_t>(block) * kBlock;
    const std::size_t lanes = std::min<std::size_t>(kBlock, p.size() - k0);
    // The block's first iterate, evaluated lane by lane for each offset j - i in turn (below): the lanes' loop
    // reads consecutive entries, so the compiler runs it in vector registers. Each lane adds its neighbours in
    // ascending order as a loop over its own range would, with exact zeros beyond its support: the same bits.
    struct Lane {
      double x, bed, width, area, smoothing_length, inverse_length, length_cap, sum, sum_dl;
      IndexRange range;
    };
    std::array<double, kBlock> xs{}, beds{}, widths{}, inverse_lengths{}, sums{}, sums_dl{};
    std::array<Lane, kBlock> lane{};
    const std::size_t i0 = cloud.first_real + k0;
    std::ptrdiff_t lowest = 0, highest = 0;  // offsets j - i spanned by the lanes' ranges, [lowest, highest)
    IndexRange hint = IndexRange::at(i0);
    bool any_active = false;
    for (std::size_t b = 0; b < lanes; ++b) {
      const std::size_t k = k0 + b;
      changed[k] = 0;
      if (!active[k]) continue;
      const auto i = static_cast<Eigen::Index>(k);
      Lane& l = lane[b];
      l.x = xs[b] = p.position_m[i];
      l.bed = beds[b] = p.bed_elevation_m[i];
      l.width = widths[b] = kMasses == Masses::SurfaceDatum ? section.top_width_m(p.depth_m[i], l.x) : 0.0;
      l.length_cap = settings.max_smoothing_growth * reference_length[i];
      l.area = p.wetted_area[i] > 0.0 ? p.wetted_area[i] : p.smoothing_constant[i] / reference_length[i];
      l.smoothing_length = std::min(p.smoothing_constant[i] / l.area, l.length_cap);
      l.inverse_length = inverse_lengths[b] = 1.0 / l.smoothing_length;
      hint = l.range = range_within(x, l.x, kernel_support_factor * l.smoothing_length, hint);
      const auto own = static_cast<std::ptrdiff_t>(i0 + b);
      lowest = any_active ? std::min(lowest, l.range.begin - own) : l.range.begin - own;
      highest = any_active ? std::max(highest, l.range.end - own) : l.range.end - own;
      any_active = true;
    }
    if (!any_active) continue;
    const auto entries = static_cast<std::ptrdiff_t>(x.size());
    for (std::ptrdiff_t offset = lowest; offset < highest; ++offset) {
      // Lanes whose entry i + offset lies in the cloud (the others' ranges do not reach that far).
      const std::ptrdiff_t first_entry = static_cast<std::ptrdiff_t>(i0) + offset;
      const auto b0 = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, -first_entry));
      const auto b1 = static_cast<std::size_t>(
          std::clamp<std::ptrdiff_t>(entries - first_entry, 0, static_cast<std::ptrdiff_t>(lanes)));
      for (std::size_t b = b0; b < b1; ++b)
        add_pair(static_cast<std::size_t>(first_entry) + b, xs[b], beds[b], widths[b], inverse_lengths[b], sums[b],
                 sums_dl[b]);
    }
    for (std::size_t b = 0; b < lanes; ++b) {
      const std::size_t k = k0 + b;
      if (!active[k]) continue;
      const auto i = static_cast<Eigen::Index>(k);
      Lane& l = lane[b];
      const double previous_area = l.area;
      double area = l.area, omega = 1.0, sum = sums[b], sum_dl = sums_dl[b], smoothing_length_m = l.smoothing_length;
      bool converged = false;
      for (int it = 0; it < settings.max_iterations && !converged; ++it) {
        if (it > 0) {  // later iterates, for the few lanes that need them, one at a time
          smoothing_length_m = std::min(p.smoothing_constant[i] / area, l.length_cap);
          const double inverse_length = 1.0 / smoothing_length_m;
          l.range = range_within(x, l.x, kernel_support_factor * smoothing_length_m, l.range);
          sum = sum_dl = 0.0;
          for (std::size_t j = l.range.begin; j < l.range.end; ++j)
            add_pair(j, l.x, l.bed, l.width, inverse_length, sum, sum_dl);
        }
        ++newton_iterations;
        if (smoothing_length_m >= l.length_cap) {  // capped: the area is the plain sum at the capped length
          area = sum;
          omega = 1.0;
          ++capped_particles;
          converged = true;
          break;
        }
        omega = 1.0 + (smoothing_length_m / area) * sum_dl;
        // Newton step on F(A) = A - sum; keep the area positive if Omega misbehaves far from the root.
        double next = area - (area - sum) / (omega > 0.1 ? omega : 1.0);
        next = std::clamp(next, 0.5 * area, 2.0 * area);
        converged = std::abs(next - area) < accept_step * area;
        area = next;
      }
      if (!converged) ++unconverged;
      changed[k] = std::abs(area - previous_area) > settings.relative_tolerance * previous_area;
      p.wetted_area[i] = area;
      p.smoothing_length_m[i] = std::min(p.smoothing_constant[i] / area, l.length_cap);
      p.grad_h_omega[i] = omega;
    }
  }
  stats.newton_iterations += newton_iterations;
  stats.capped_particles += capped_particles;
  stats.unconverged += unconverged;
}

}  // namespace

SummationStats sum_wetted_area(ParticleSet& p, NeighbourCloud& cloud, const Kernel& kernel, const CrossSection& section,
                               const Eigen::ArrayXd& reference_length, const SummationSettings& settings,
                               bool bed_coupled) {
  SummationStats stats;
  const std::size_t n = p.size();
  std::vector<char> active(n, 1), changed(n, 0);
  for (int pass = 0;; ++pass) {
    if (pass == settings.max_passes) {
      ++stats.unconverged;
      break;
    }
    ++stats.passes;
    with_kernel(kernel.type(), [&](auto k) {
      if (!bed_coupled)
        summation_pass<Masses::Volume>(k, p, cloud, section, reference_length, settings, active, changed, stats);
      else if (section.prismatic_rectangle())
        summation_pass<Masses::SurfaceDatum>(k, p, cloud, section, reference_length, settings, active, changed, stats);
      else
        summation_pass<Masses::SectionDatum>(k, p, cloud, section, reference_length, settings, active, changed, stats);
    });
    if (!bed_coupled) break;
    if (!section.prismatic_rectangle()) {  // the section-datum masses read the neighbours' depths
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
      for (std::ptrdiff_t signed_k = 0; signed_k < static_cast<std::ptrdiff_t>(n); ++signed_k) {
        const auto i = static_cast<Eigen::Index>(signed_k);
        p.depth_m[i] = section.depth_m(p.wetted_area[i], p.position_m[i]);
      }
    }
    if (std::none_of(changed.begin(), changed.end(), [](char c) { return c != 0; })) break;
    // Next pass: only the particles with a changed area in their own support (their masses m_ij moved).
    refresh_ghost_fields(cloud, p);
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
    for (std::ptrdiff_t signed_k = 0; signed_k < static_cast<std::ptrdiff_t>(n); ++signed_k) {
      const auto k = static_cast<std::size_t>(signed_k);
      const auto i = static_cast<Eigen::Index>(k);
      const IndexRange hint =
          range_within(cloud.position_m, p.position_m[i], kernel_support_factor * p.smoothing_length_m[i],
                       IndexRange::at(cloud.first_real + k));
      active[k] = 0;
      for (std::size_t j = hint.begin; j < hint.end && !active[k]; ++j)
        active[k] = cloud.source[j] != NeighbourCloud::kBufferEntry && changed[cloud.source[j]];
    }
  }
  return stats;
}

}  // namespace swesph
