// Claims about the steady-state test (core/steady_state.hpp): window means of depth and discharge on the grid,
// compared window to window by RMS over the grid, relative to the largest depth and the largest |discharge|.
#include "core/steady_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swesph {
namespace {

ProfileFields grid(std::size_t points, double depth_m, double discharge_m3_per_s) {
  ProfileFields f;
  f.water_depth_m.assign(points, depth_m);
  f.discharge_m3_per_s.assign(points, discharge_m3_per_s);
  f.velocity_m_per_s.assign(points, discharge_m3_per_s / depth_m);
  return f;
}

constexpr int kWindow = SteadyStateMonitor::kSamplesPerWindow;

// Two windows make one comparison; kQuietWindows comparisons in a row make steady: at the end of window 4.
TEST(SteadyState, ConstantFlowIsSteadyAfterThreeQuietComparisons) {
  SteadyStateMonitor monitor(SteadySpec{2.0, 1e-3}, 5);
  EXPECT_DOUBLE_EQ(monitor.sample_interval_s(), 2.0 / kWindow);
  const int windows = SteadyStateMonitor::kQuietWindows + 1;
  for (int k = 1; k <= windows * kWindow; ++k) {
    EXPECT_FALSE(monitor.steady()) << "sample " << k;
    monitor.add_sample(k * monitor.sample_interval_s(), grid(5, 0.5, 0.2));
  }
  EXPECT_TRUE(monitor.steady());
  EXPECT_DOUBLE_EQ(monitor.steady_time_s(), 2.0 * windows);
  EXPECT_EQ(monitor.depth_residual(), 0.0);
  EXPECT_EQ(monitor.discharge_residual(), 0.0);
}

// Depth rising by 0.01 m per window at one of 4 points: RMS change 0.01/sqrt(4) = 0.005 m, over the largest mean
// depth; the discharge is constant. A fluctuation within each window that averages out does not count.
TEST(SteadyState, ResidualIsTheRmsChangeOfWindowMeansOverTheLargestValue) {
  SteadyStateMonitor monitor(SteadySpec{1.0, 1e-3}, 4);
  double t = 0.0;
  for (int window = 0; window < 6; ++window) {
    for (int k = 0; k < kWindow; ++k) {
      ProfileFields f = grid(4, 1.0, 0.3);
      f.water_depth_m[2] = 1.0 + 0.01 * window + (k % 2 == 0 ? 0.05 : -0.05);  // flicker, mean 0
      monitor.add_sample(t += monitor.sample_interval_s(), f);
    }
  }
  EXPECT_NEAR(monitor.depth_residual(), 0.005 / 1.05, 1e-12);
  EXPECT_NEAR(monitor.discharge_residual(), 0.0, 1e-15);
  EXPECT_FALSE(monitor.steady());
}

TEST(SteadyState, DryPointsCountAsNoDischarge) {
  SteadyStateMonitor monitor(SteadySpec{1.0, 1e-3}, 3);
  ProfileFields f = grid(3, 0.2, 0.1);
  f.discharge_m3_per_s[0] = std::numeric_limits<double>::quiet_NaN();  // dry: written as fill, NaN here
  for (int k = 0; k < (SteadyStateMonitor::kQuietWindows + 1) * kWindow; ++k) monitor.add_sample(k + 1.0, f);
  EXPECT_TRUE(monitor.steady());
  EXPECT_TRUE(std::isfinite(monitor.discharge_residual()));
}

TEST(SteadyState, ResidualsAreInfiniteBeforeTheFirstComparison) {
  SteadyStateMonitor monitor(SteadySpec{1.0, 1e-3}, 2);
  for (int k = 0; k < kWindow; ++k) monitor.add_sample(k + 1.0, grid(2, 1.0, 1.0));
  EXPECT_TRUE(std::isinf(monitor.depth_residual()));
  EXPECT_FALSE(monitor.steady());
}

}  // namespace
}  // namespace swesph
