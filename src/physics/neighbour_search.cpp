#include "physics/neighbour_search.hpp"

#include <algorithm>

#include "physics/kernel.hpp"

namespace swesph {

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
  // Each entry's walk starts at the entry itself, so the ranges are the same for any number of threads.
#pragma omp parallel for schedule(static) if (n > kParallelFromLightLoops)
  for (std::size_t j = 0; j < n; ++j) own[j] = range_within(x, x[j], Kernel::support_factor * l[j], {j, j + 1});
  // Entry i lies in own[j] for j in [first j with own[j].end > i, last j with own[j].begin <= i].
  // Prefix maxima of end and suffix minima of begin are monotone, so two pointers find both bounds.
  out.resize(count);
  std::size_t left = 0;
  std::size_t prefix_max_end = own.empty() ? 0 : own[0].end;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = first + k;
    while (left < i && prefix_max_end <= i) {
      ++left;
      prefix_max_end = std::max(prefix_max_end, own[left].end);
    }
    out[k].begin = std::min(own[i].begin, left);
  }
  std::size_t right = n == 0 ? 0 : n - 1;
  std::size_t suffix_min_begin = own.empty() ? 0 : own[right].begin;
  for (std::size_t k = count; k-- > 0;) {
    const std::size_t i = first + k;
    while (right > i && suffix_min_begin > i) {
      --right;
      suffix_min_begin = std::min(suffix_min_begin, own[right].begin);
    }
    out[k].end = std::max(own[i].end, right + 1);
  }
}

}  // namespace swesph
