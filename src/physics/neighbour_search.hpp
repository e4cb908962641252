// Neighbour search in one dimension. The neighbour cloud is sorted by position, so the neighbours of
// a point are one contiguous index range. Ranges are found by walking from a hint (the previous
// particle's range), which is amortised O(1) per particle: the whole search is O(N), no cells needed.
// A pair (i, j) interacts when |x_i - x_j| < 2 max(l_i, l_j) (either support covers the other).
#pragma once
#include <span>
#include <vector>

namespace swesph {

struct IndexRange {
  std::size_t begin = 0, end = 0;  // [begin, end)
};

// Entries of the ascending positions with |x_j - x| < radius, walking from hint.
IndexRange range_within(std::span<const double> positions, double x, double radius, IndexRange hint);

// For entries first .. first+count-1, a range holding every j with |x_i - x_j| < 2 max(l_i, l_j).
// The range may hold a few entries that fail the test; callers test each pair.
std::vector<IndexRange> interaction_ranges(std::span<const double> positions,
                                           std::span<const double> smoothing_lengths, std::size_t first,
                                           std::size_t count);

}  // namespace swesph
