// ParticleSet: every structural change (reorder, erase, sort) is applied to every column, core and registered, so
// no column can fall out of step with the others; registering a column twice is a logic error.
#include "core/particle_set.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace swesph {
namespace {

// Pointers to the core columns, in a fixed order, so a test can fill and check them all.
std::array<Eigen::ArrayXd*, 10> core_columns(ParticleSet& p) {
  return {&p.position_m,         &p.velocity_m_per_s,   &p.volume,       &p.wetted_area,     &p.depth_m,
          &p.smoothing_length_m, &p.smoothing_constant, &p.grad_h_omega, &p.bed_elevation_m, &p.acceleration_m_per_s2};
}

// Value of column c at particle i: unique per (column, particle), so any misplaced entry is detected.
double tag(std::size_t column, std::size_t particle) {
  return 1000.0 * static_cast<double>(column + 1) + static_cast<double>(particle);
}

// A set of n particles with every core column tagged and two registered columns "a" and "b" tagged too.
ParticleSet tagged_set(std::size_t n) {
  ParticleSet p;
  p.resize(n);
  p.register_column("a");
  p.register_column("b");
  auto columns = core_columns(p);
  for (std::size_t i = 0; i < n; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    for (std::size_t c = 0; c < columns.size(); ++c) (*columns[c])[e] = tag(c, i);
    p.column("a")[e] = tag(10, i);
    p.column("b")[e] = tag(11, i);
  }
  return p;
}

// Every column of p holds, at position k, the tag of old particle expected[k].
void expect_columns_hold(ParticleSet& p, const std::vector<std::size_t>& expected) {
  ASSERT_EQ(p.size(), expected.size());
  auto columns = core_columns(p);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    ASSERT_EQ(columns[c]->size(), static_cast<Eigen::Index>(expected.size())) << "core column " << c;
    for (std::size_t k = 0; k < expected.size(); ++k)
      EXPECT_EQ((*columns[c])[static_cast<Eigen::Index>(k)], tag(c, expected[k]))
          << "core column " << c << ", entry " << k;
  }
  for (const auto& [name, index] : {std::pair<std::string, std::size_t>{"a", 10}, {"b", 11}}) {
    const Eigen::ArrayXd& column = p.column(name);
    ASSERT_EQ(column.size(), static_cast<Eigen::Index>(expected.size())) << "registered column " << name;
    for (std::size_t k = 0; k < expected.size(); ++k)
      EXPECT_EQ(column[static_cast<Eigen::Index>(k)], tag(index, expected[k]))
          << "registered column " << name << ", entry " << k;
  }
}

// reorder() must permute all ten core columns and every registered column identically (result k = old perm[k]).
TEST(ParticleSet, ReorderMovesEveryColumnIncludingRegistered) {
  ParticleSet p = tagged_set(6);
  const std::vector<std::size_t> permutation = {3, 0, 5, 1, 4, 2};
  p.reorder(permutation);
  expect_columns_hold(p, permutation);
}

// erase() must drop exactly the flagged particles from every column and keep the survivors in their old order.
TEST(ParticleSet, EraseKeepsOrderAndRegisteredColumns) {
  ParticleSet p = tagged_set(7);
  p.erase({true, false, true, false, false, true, false});
  expect_columns_hold(p, {1, 3, 4, 6});

  ParticleSet untouched = tagged_set(3);  // nothing flagged: nothing changes
  untouched.erase({false, false, false});
  expect_columns_hold(untouched, {0, 1, 2});

  ParticleSet emptied = tagged_set(3);  // everything flagged: every column becomes empty
  emptied.erase({true, true, true});
  expect_columns_hold(emptied, {});
}

// sort_by_position() must restore ascending positions, carry every column along, and be stable for equal positions
// (the comment in particle_set.cpp promises a stable insertion sort).
TEST(ParticleSet, SortByPositionRestoresOrder) {
  ParticleSet p = tagged_set(8);
  // Old particle i gets position x[i]; particles 2 and 6 tie, as do 1 and 4.
  const std::vector<double> x = {0.5, 0.3, 0.9, 0.1, 0.3, 0.7, 0.9, 0.2};
  for (std::size_t i = 0; i < x.size(); ++i) p.position_m[static_cast<Eigen::Index>(i)] = x[i];
  p.sort_by_position();

  for (Eigen::Index k = 1; k < p.position_m.size(); ++k)
    EXPECT_LE(p.position_m[k - 1], p.position_m[k]) << "entry " << k;
  // Expected old indices in ascending (stable) order: 0.1(3) 0.2(7) 0.3(1) 0.3(4) 0.5(0) 0.7(5) 0.9(2) 0.9(6).
  const std::vector<std::size_t> expected = {3, 7, 1, 4, 0, 5, 2, 6};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const auto e = static_cast<Eigen::Index>(k);
    EXPECT_EQ(p.position_m[e], x[expected[k]]);
    EXPECT_EQ(p.velocity_m_per_s[e], tag(1, expected[k])) << "entry " << k;
    EXPECT_EQ(p.acceleration_m_per_s2[e], tag(9, expected[k])) << "entry " << k;
    EXPECT_EQ(p.column("a")[e], tag(10, expected[k])) << "entry " << k;
    EXPECT_EQ(p.column("b")[e], tag(11, expected[k])) << "entry " << k;
  }

  ParticleSet sorted = tagged_set(4);  // already sorted (tags ascend): left exactly as it is
  sorted.sort_by_position();
  expect_columns_hold(sorted, {0, 1, 2, 3});
}

// A second registration under the same name would alias one module's column to another's: it must throw
// std::logic_error and leave the first column (and its contents) intact.
TEST(ParticleSet, RegisteringTwiceIsAnError) {
  ParticleSet p;
  p.resize(3);
  p.register_column("reference_length_m") = Eigen::ArrayXd::Constant(3, 2.5);
  EXPECT_THROW(p.register_column("reference_length_m"), std::logic_error);
  ASSERT_TRUE(p.has_column("reference_length_m"));
  EXPECT_EQ(p.column("reference_length_m").size(), 3);
  EXPECT_EQ(p.column("reference_length_m")[1], 2.5);
  EXPECT_THROW(p.column("never_registered"), std::logic_error);
}

// resize() promises "new entries are zero" for every column. Growing a column whose storage previously held
// non-zero values must therefore show zeros in the new entries (Simulation relies on this for the initial velocity,
// which place_particles never writes).
TEST(ParticleSet, ResizeZeroesNewEntries) {
  ParticleSet p;
  p.resize(64);
  p.register_column("extra");
  for (Eigen::ArrayXd* c : core_columns(p)) c->setConstant(7.0);
  p.column("extra").setConstant(7.0);
  p.resize(2);   // shrink: the storage keeps its old contents beyond the new size
  p.resize(64);  // grow again: entries 2..63 must be zero, not the stale 7.0
  auto columns = core_columns(p);
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (Eigen::Index i = 2; i < 64; ++i) ASSERT_EQ((*columns[c])[i], 0.0) << "core column " << c << ", entry " << i;
  for (Eigen::Index i = 2; i < 64; ++i) ASSERT_EQ(p.column("extra")[i], 0.0) << "registered column, entry " << i;
}

}  // namespace
}  // namespace swesph
