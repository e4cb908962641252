// Ghost-particle walls: ghosts are exact mirrors (position reflected, velocity reversed, every other field copied),
// the neighbour cloud is sorted and holds each real particle once, in order, and every real particle that some real
// particle interacts with across a wall has its ghost (checked by brute force on random particles whose smoothing
// lengths vary by 10x, where a small particle near the wall needs a ghost only because a big one reaches it).
#include "physics/ghost_walls.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

namespace swesph {
namespace {

constexpr double kLength = 10.0;

// n particles at sorted random positions in (0, kLength), smoothing lengths uniform in [0.5, 5] times the mean
// spacing, and distinct random values in every other field so a mis-copied field shows.
ParticleSet random_particles(std::uint32_t seed, std::size_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(1e-6, kLength - 1e-6);
  std::uniform_real_distribution<double> ratio(0.5, 5.0);
  std::uniform_real_distribution<double> value(0.1, 2.0);
  std::vector<double> x(n);
  for (double& xi : x) xi = position(rng);
  std::sort(x.begin(), x.end());
  ParticleSet p;
  p.resize(n);
  const double spacing = kLength / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    p.position_m[e] = x[i];
    p.smoothing_length_m[e] = ratio(rng) * spacing;
    p.velocity_m_per_s[e] = value(rng) - 1.0;
    p.volume[e] = value(rng);
    p.wetted_area[e] = value(rng);
    p.depth_m[e] = value(rng);
    p.grad_h_omega[e] = value(rng);
    p.bed_elevation_m[e] = value(rng);
  }
  return p;
}

// At an open end the ghosts continue the flow (zero gradient): the block of end particles repeated beyond the end,
// in order, one particle length (V/A) after the last particle, velocity kept. A wall at the other end still
// mirrors and reverses. Mirroring at an open end would push back like a wall and hold the outflow.
TEST(GhostWalls, ExtendedEndContinuesTheFlow) {
  const ParticleSet p = random_particles(7u, 400);
  NeighbourCloud c = build_neighbour_cloud(p, WallSet{EndGhosts::Mirror, EndGhosts::Extend, kLength});
  refresh_ghost_fields(c, p);
  const std::size_t first_ghost = c.first_real + c.real_count;
  ASSERT_LT(first_ghost, c.size());
  const auto last = static_cast<Eigen::Index>(p.size() - 1);
  const auto first_source = static_cast<Eigen::Index>(c.source[first_ghost]);
  const double shift = p.position_m[last] - p.position_m[first_source] + p.volume[last] / p.wetted_area[last];
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto s = static_cast<Eigen::Index>(c.source[k]);
    if (k < c.first_real) {
      EXPECT_EQ(c.velocity_m_per_s[k], -p.velocity_m_per_s[s]) << "entry " << k;
    } else if (k >= first_ghost) {
      EXPECT_DOUBLE_EQ(c.position_m[k], p.position_m[s] + shift) << "entry " << k;
      EXPECT_EQ(c.velocity_m_per_s[k], p.velocity_m_per_s[s]) << "entry " << k;
      EXPECT_EQ(c.source[k], c.source[first_ghost] + (k - first_ghost)) << "entry " << k;  // in order
    }
  }
  EXPECT_EQ(c.source.back(), p.size() - 1);
}

// Ghost k of the cloud mirrors a real particle: position reflected in its wall exactly as 2 x_w - x, velocity
// reversed (the wall-normal velocity), volume, wetted area, smoothing length, Omega and bed copied; real entries are
// the particles themselves. A mirror error is a wrong wall force.
TEST(GhostWalls, MirrorPositionsAndReverseVelocity) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const ParticleSet p = random_particles(seed, 400);
    NeighbourCloud c = build_neighbour_cloud(p, WallSet{EndGhosts::Mirror, EndGhosts::Mirror, kLength});
    refresh_ghost_fields(c, p);
    ASSERT_EQ(c.velocity_m_per_s.size(), c.size());
    std::size_t left_ghosts = 0, right_ghosts = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      ASSERT_LT(c.source[k], p.size());
      const auto s = static_cast<Eigen::Index>(c.source[k]);
      const bool left = k < c.first_real, right = k >= c.first_real + c.real_count;
      const bool ghost = left || right;
      left_ghosts += left;
      right_ghosts += right;
      const double x_expected = left ? -p.position_m[s] : right ? 2.0 * kLength - p.position_m[s] : p.position_m[s];
      EXPECT_EQ(c.position_m[k], x_expected) << "entry " << k;
      EXPECT_EQ(c.velocity_sign[k], ghost ? -1.0 : 1.0) << "entry " << k;
      EXPECT_EQ(c.velocity_m_per_s[k], (ghost ? -1.0 : 1.0) * p.velocity_m_per_s[s]) << "entry " << k;
      EXPECT_EQ(c.volume[k], p.volume[s]) << "entry " << k;
      EXPECT_EQ(c.wetted_area[k], p.wetted_area[s]) << "entry " << k;
      EXPECT_EQ(c.depth_m[k], p.depth_m[s]) << "entry " << k;
      EXPECT_EQ(c.smoothing_length_m[k], p.smoothing_length_m[s]) << "entry " << k;
      EXPECT_EQ(c.grad_h_omega[k], p.grad_h_omega[s]) << "entry " << k;
      EXPECT_EQ(c.bed_elevation_m[k], p.bed_elevation_m[s]) << "entry " << k;
    }
    EXPECT_GT(left_ghosts, 0u);  // the test must see ghosts on both sides
    EXPECT_GT(right_ghosts, 0u);
  }
}

// The cloud must be ascending in position (the neighbour search assumes it) and hold every real particle exactly once,
// in order, between the left and right ghosts; each side mirrors a particle at most once; no wall, no ghosts.
TEST(GhostWalls, CloudIsSortedAndHoldsEveryReal) {
  for (std::uint32_t seed : {4u, 5u, 6u}) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const ParticleSet p = random_particles(seed, 500);
    for (const WallSet walls :
         {WallSet{EndGhosts::Mirror, EndGhosts::Mirror, kLength}, WallSet{EndGhosts::Mirror, EndGhosts::None, kLength},
          WallSet{EndGhosts::None, EndGhosts::Mirror, kLength}, WallSet{EndGhosts::None, EndGhosts::None, kLength}}) {
      SCOPED_TRACE(::testing::Message() << "left wall " << (walls.left == EndGhosts::Mirror) << ", right wall "
                                        << (walls.right == EndGhosts::Mirror));
      const NeighbourCloud c = build_neighbour_cloud(p, walls);
      ASSERT_EQ(c.real_count, p.size());
      ASSERT_EQ(c.source.size(), c.size());
      ASSERT_EQ(c.velocity_sign.size(), c.size());
      ASSERT_EQ(c.volume.size(), c.size());
      ASSERT_LE(c.first_real + c.real_count, c.size());
      for (std::size_t k = 1; k < c.size(); ++k) EXPECT_LE(c.position_m[k - 1], c.position_m[k]) << "entry " << k;
      for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_EQ(c.source[c.first_real + i], i);
        EXPECT_EQ(c.velocity_sign[c.first_real + i], 1.0);
      }
      std::set<std::size_t> left(c.source.begin(), c.source.begin() + static_cast<std::ptrdiff_t>(c.first_real));
      std::set<std::size_t> right(c.source.begin() + static_cast<std::ptrdiff_t>(c.first_real + c.real_count),
                                  c.source.end());
      EXPECT_EQ(left.size(), c.first_real) << "a particle mirrored twice in the left wall";
      EXPECT_EQ(right.size(), c.size() - c.first_real - c.real_count) << "a particle mirrored twice in the right wall";
      if (walls.left == EndGhosts::None) {
        EXPECT_EQ(c.first_real, 0u);
      }
      if (walls.right == EndGhosts::None) {
        EXPECT_EQ(c.size(), c.first_real + c.real_count);
      }
      for (std::size_t k = 0; k < c.size(); ++k) {
        if (k >= c.first_real && k < c.first_real + c.real_count) continue;
        EXPECT_EQ(c.velocity_sign[k], -1.0) << "entry " << k;
      }
    }
  }
}

// Real particles i and k interact across the left wall when the distance from k to i's ghost, x_i + x_k, is below
// 2 max(l_i, l_k) (across the right wall: (L - x_i) + (L - x_k)); i == k counts (a particle sees its own ghost).
// Every such i must be mirrored, or the wall leaks force. Brute force over all pairs.
TEST(GhostWalls, EveryInteractingParticleHasItsGhost) {
  long long needed_only_for_a_neighbour = 0;  // i's own support misses the wall: only a bigger neighbour needs it
  for (std::uint32_t seed : {7u, 8u, 9u, 10u, 11u}) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const ParticleSet p = random_particles(seed, 600);
    const NeighbourCloud c = build_neighbour_cloud(p, WallSet{EndGhosts::Mirror, EndGhosts::Mirror, kLength});
    const std::set<std::size_t> left(c.source.begin(), c.source.begin() + static_cast<std::ptrdiff_t>(c.first_real));
    const std::set<std::size_t> right(c.source.begin() + static_cast<std::ptrdiff_t>(c.first_real + c.real_count),
                                      c.source.end());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto ei = static_cast<Eigen::Index>(i);
      const double xi = p.position_m[ei], li = p.smoothing_length_m[ei];
      bool needs_left = false, needs_right = false;
      for (std::size_t k = 0; k < p.size(); ++k) {
        const auto ek = static_cast<Eigen::Index>(k);
        const double xk = p.position_m[ek], reach = 2.0 * std::max(li, p.smoothing_length_m[ek]);
        needs_left = needs_left || xi + xk < reach;
        needs_right = needs_right || (kLength - xi) + (kLength - xk) < reach;
      }
      if (needs_left) {
        EXPECT_TRUE(left.count(i)) << "particle " << i << " at x = " << xi << " (l = " << li << ") has no left ghost";
        if (xi >= 2.0 * li) ++needed_only_for_a_neighbour;
      }
      if (needs_right) {
        EXPECT_TRUE(right.count(i)) << "particle " << i << " at x = " << xi << " (l = " << li << ") has no right ghost";
        if (kLength - xi >= 2.0 * li) ++needed_only_for_a_neighbour;
      }
    }
  }
  EXPECT_GT(needed_only_for_a_neighbour, 0) << "the random particles never exercised the neighbour-driven case";
}

}  // namespace
}  // namespace swesph
