#include "physics/neighbour_search.hpp"

#include <algorithm>
#include <array>

#include "physics/kernel.hpp"
#include "physics/pair_block.hpp"

namespace swesph {

namespace {
constexpr int kBlocksPerChunk = std::max<int>(1, kParticleChunk / static_cast<int>(kPairBlock));
}  // namespace

std::vector<IndexRange> interaction_ranges(std::span<const double> x, std::span<const double> l, std::size_t first,
                                           std::size_t count) {
  std::vector<IndexRange> out;
  interaction_ranges(x, l, first, count, out);
  return out;
}

void interaction_ranges(std::span<const double> x, std::span<const double> l, std::size_t first, std::size_t count,
                        std::vector<IndexRange>& out) {
  const std::size_t n = x.size();
  // Own-support ranges of every entry.
  // Per-thread scratch kept between calls (called every step): no allocation once it has grown.
  // The reference is what the OpenMP threads below share (a thread_local named inside the loop would be each
  // worker's own, empty, copy).
  thread_local std::vector<IndexRange> own_scratch;
  std::vector<IndexRange>& own = own_scratch;
  own.resize(n);
  double longest = 0.0;  // the longest smoothing length: no support reaches farther than twice it
  // Sorted positions put the entries within an entry's support next to it, so its range is counted, not walked:
  // end_j = j + 1 + #{d >= 1 : x_{j+d} - x_j < 2 l_j}, begin_j = j - #{d >= 1 : x_j - x_{j-d} < 2 l_j}. Counted
  // offset by offset for a block of entries together, until an offset reaches none of them: no branch per entry, so
  // the loop runs in vector lanes (pair_block.hpp). The ranges are exact, the same as a walk gives, for any number
  // of threads.
  const std::size_t blocks = (n + kPairBlock - 1) / kPairBlock;
  const auto signed_n = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(dynamic, kBlocksPerChunk) reduction(max : longest) if (n > kParallelFromLightLoops)
  for (std::size_t block = 0; block < blocks; ++block) {
    const std::size_t j0 = block * kPairBlock, in_block = std::min(kPairBlock, n - j0);
    std::array<double, kPairBlock> radius{};
    std::array<EntryIndex, kPairBlock> below{}, above{};
    for (std::size_t b = 0; b < in_block; ++b) {
      radius[b] = Kernel::support_factor * l[j0 + b];
      longest = std::max(longest, l[j0 + b]);
    }
    for (std::ptrdiff_t d = 1;; ++d) {  // up: lanes whose entry j + d lies in the cloud
      const auto lanes = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
          signed_n - d - static_cast<std::ptrdiff_t>(j0), 0, static_cast<std::ptrdiff_t>(in_block)));
      EntryIndex reached = 0;
      for (std::size_t b = 0; b < lanes; ++b) {
        const EntryIndex inside = x[j0 + b + static_cast<std::size_t>(d)] - x[j0 + b] < radius[b];
        above[b] += inside;
        reached |= inside;
      }
      if (!reached) break;
    }
    for (std::ptrdiff_t d = 1;; ++d) {  // down: lanes whose entry j - d lies in the cloud
      const auto lowest_lane = static_cast<std::size_t>(
          std::clamp<std::ptrdiff_t>(d - static_cast<std::ptrdiff_t>(j0), 0, static_cast<std::ptrdiff_t>(in_block)));
      EntryIndex reached = 0;
      for (std::size_t b = lowest_lane; b < in_block; ++b) {
        const EntryIndex inside = x[j0 + b] - x[j0 + b - static_cast<std::size_t>(d)] < radius[b];
        below[b] += inside;
        reached |= inside;
      }
      if (!reached) break;
    }
    for (std::size_t b = 0; b < in_block; ++b) own[j0 + b] = IndexRange::of(j0 + b - below[b], j0 + b + 1 + above[b]);
  }
  // Entry i lies in own[j] for j in [first j with own[j].end > i, last j with own[j].begin <= i]. Prefix maxima
  // of end and suffix minima of begin are monotone, so two pointers find both bounds: one walking up for the
  // begins, one walking down for the ends. Each chunk of entries starts its pointers where a serial walk would
  // have them, found by scanning the entries within reach (twice the longest smoothing length, with a margin for
  // rounding): integers only, so the ranges are the same for any number of threads, and no array beyond own.
  const double reach = Kernel::support_factor * longest * (1.0 + 1e-9);
  out.resize(count);
  const std::size_t chunk = kParticleChunk;
  const auto chunks = static_cast<std::ptrdiff_t>((count + chunk - 1) / chunk);
#pragma omp parallel for schedule(dynamic) if (count > kParallelFromLightLoops)
  for (std::ptrdiff_t c = 0; c < chunks; ++c) {
    const std::size_t k0 = static_cast<std::size_t>(c) * chunk, k1 = std::min(count, k0 + chunk);
    const std::size_t i0 = first + k0, i1 = first + k1;
    // Up: left is the first j whose own range passes i, prefix_max_end the largest end up to it.
    const auto below = std::lower_bound(x.begin(), x.end(), x[i0] - reach) - x.begin();
    std::size_t left = static_cast<std::size_t>(std::max<std::ptrdiff_t>(below - 1, 0));
    while (left < i0 && own[left].end <= i0) ++left;
    std::size_t prefix_max_end = own[left].end;
    for (std::size_t k = k0; k < k1; ++k) {
      const std::size_t i = first + k;
      while (left < i && prefix_max_end <= i) prefix_max_end = std::max<std::size_t>(prefix_max_end, own[++left].end);
      out[k].begin = static_cast<EntryIndex>(std::min<std::size_t>(own[i].begin, left));
    }
    // Down: right is the last j whose own range reaches back to i, suffix_min_begin the smallest begin from it on.
    const auto above = std::upper_bound(x.begin(), x.end(), x[i1 - 1] + reach) - x.begin();
    std::size_t right = std::min(static_cast<std::size_t>(above), n - 1);
    while (right > i1 - 1 && own[right].begin > i1 - 1) --right;
    std::size_t suffix_min_begin = own[right].begin;
    for (std::size_t k = k1; k-- > k0;) {
      const std::size_t i = first + k;
      while (right > i && suffix_min_begin > i)
        suffix_min_begin = std::min<std::size_t>(suffix_min_begin, own[--right].begin);
      out[k].end = static_cast<EntryIndex>(std::max<std::size_t>(own[i].end, right + 1));
    }
  }
}

}  // namespace swesph
