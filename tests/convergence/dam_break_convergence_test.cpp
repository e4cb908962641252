// Convergence: the dam breaks rerun as the particle count doubles, 500 -> 1000 -> 2000 -> 4000.
//
// The measure is the L1 depth error on the output grid, (1/M) sum_k |d_k - d_exact(x_k)| over the M grid points
// where the exact depth is wet (the grid is uniform, at the finest initial particle spacing: the mean error over
// the channel, the norm the finite-volume peers report). A shock smeared over a few particle spacings bounds the
// attainable order: ~1 in L1, ~1/2 in RMS (error ~ jump over a width ~ dx), so RMS and the paper's L2 at the
// particles are printed beside it but not asserted. The observed order p of e ~ N^-p is the least-squares slope
// of log e against log N over the four counts (pairwise orders log2(e_N / e_2N) printed too).
//
// Bars: the L1 error falls at every doubling, and p exceeds the case's bar (stated with each test).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "core/scene_run.hpp"
#include "scene/case_file.hpp"
#include "support/scratch_directory_test.hpp"

namespace swesph {
namespace {

const std::vector<int> kParticleCounts{500, 1000, 2000, 4000};

struct Sample {
  int particles = 0;
  double grid_l1_depth_m = 0.0, grid_rms_depth_m = 0.0, particle_rms_depth_m = 0.0, paper_l2_depth = 0.0;
  double shock_error_m = 0.0;
  double wall_time_s = 0.0;
};

// Least-squares slope of -log(e) against log(N).
double observed_order(const std::vector<Sample>& samples, double Sample::*error) {
  double mean_x = 0.0, mean_y = 0.0;
  for (const Sample& s : samples) {
    mean_x += std::log(static_cast<double>(s.particles));
    mean_y += std::log(s.*error);
  }
  const auto n = static_cast<double>(samples.size());
  mean_x /= n;
  mean_y /= n;
  double sxy = 0.0, sxx = 0.0;
  for (const Sample& s : samples) {
    const double dx = std::log(static_cast<double>(s.particles)) - mean_x;
    sxy += dx * (std::log(s.*error) - mean_y);
    sxx += dx * dx;
  }
  return -sxy / sxx;
}

class ConvergenceTest : public testing::ScratchDirectoryTest {
 protected:
  // Runs cases/<stem>.toml at each count and checks the bars on the final record (at final_time_s).
  void check_convergence(const std::string& stem, double final_time_s, double minimum_order) {
    std::vector<Sample> samples;
    std::string reference_name;
    for (const int count : kParticleCounts) {
      SCOPED_TRACE(stem + " at " + std::to_string(count) + " particles");
      const Scene scene = load_shipped_case(stem, {"particles.count=" + std::to_string(count)});
      RunOptions options;
      options.output = output_dir_ / (scene.name + "_" + std::to_string(count) + ".nc");
      options.overwrite = true;
      const RunReport report = run_scene(scene, options);
      ASSERT_FALSE(report.failure) << *report.failure;
      ASSERT_FALSE(report.records.empty());
      reference_name = report.reference_name;
      const RecordReport& record = report.records.back();
      ASSERT_DOUBLE_EQ(record.time_s, final_time_s);
      ASSERT_TRUE(record.at_particles && record.on_grid && record.shock_position_m && record.exact_shock_position_m);
      samples.push_back({count, record.on_grid->l1_depth_m, record.on_grid->rms_depth_m,
                         record.at_particles->rms_depth_m, record.at_particles->paper_l2_depth,
                         *record.shock_position_m - *record.exact_shock_position_m, report.wall_time_s});
    }

    std::printf("%s at t = %g s, against %s\n", stem.c_str(), final_time_s, reference_name.c_str());
    std::printf("%9s %15s %7s %16s %7s %16s %13s %14s %10s\n", "particles", "grid L1 d [m]", "order", "grid RMS d [m]",
                "order", "particle RMS [m]", "paper L2 (p)", "shock err [m]", "wall [s]");
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const Sample& s = samples[k];
      std::string l1_order, rms_order;
      if (k > 0) {
        l1_order = fmt::format("{:.3f}", std::log2(samples[k - 1].grid_l1_depth_m / s.grid_l1_depth_m));
        rms_order = fmt::format("{:.3f}", std::log2(samples[k - 1].grid_rms_depth_m / s.grid_rms_depth_m));
      }
      std::printf("%9d %15.4e %7s %16.4e %7s %16.4e %13.4f %+14.4f %10.3f\n", s.particles, s.grid_l1_depth_m,
                  l1_order.c_str(), s.grid_rms_depth_m, rms_order.c_str(), s.particle_rms_depth_m, s.paper_l2_depth,
                  s.shock_error_m, s.wall_time_s);
    }
    const double l1_order = observed_order(samples, &Sample::grid_l1_depth_m);
    const double rms_order = observed_order(samples, &Sample::grid_rms_depth_m);
    std::printf("observed order (least squares over %zu counts): grid L1 %.3f, grid RMS %.3f\n", samples.size(),
                l1_order, rms_order);

    for (std::size_t k = 1; k < samples.size(); ++k)
      EXPECT_LT(samples[k].grid_l1_depth_m, samples[k - 1].grid_l1_depth_m)
          << "grid L1 depth error did not fall from " << samples[k - 1].particles << " to " << samples[k].particles
          << " particles";
    EXPECT_GT(l1_order, minimum_order);
  }
};

class DamBreakWetBed : public ConvergenceTest {};

// Stoker (1957), SWASHES: 200 m channel, dam at 100 m, d_L = 10 m, d_R = 1 m (ratio 0.1), t = 6 s;
// intermediate state from 2 (c_L - c_m) = (d_m - d_R) sqrt(g (d_m + d_R) / (2 d_m d_R)): d_m = 3.96175 m,
// u_m = 7.34077 m/s, shock at 158.916 m.
// Bar: order > 0.8 in L1 (first order, as a shock-capturing scheme should be).
TEST_F(DamBreakWetBed, ConvergesAsParticlesDouble) { check_convergence("dam_break_wet_0.1", 6.0, 0.8); }

class DamBreakStep : public ConvergenceTest {};

// Dam break over a 1 m step (SWASHES energy closure; Han & Warnecke 2014): 4 m | 1 m over the step at 10 m,
// t = 1 s; d1 = 3.09228 m, u1 = 1.51287 m/s below the step, d2 = 1.89991 m, u2 = 2.46233 m/s on it, from
// d1 u1 = d2 u2 and d1 + u1^2/(2g) = d2 + u2^2/(2g) + 1 m; shock at 15.1985 m.
// Bar: order > 0.5 in L1. Lower than the flat bed's because the scheme's own jump across the step lies between
// the energy and momentum closures (plateaus measured up to 16000 particles: d1 = 3.0964 m against 3.09228 m by
// energy and 3.11268 m by momentum), so the error approaches a floor of ~1.8e-3 m instead of zero.
TEST_F(DamBreakStep, ConvergesAsParticlesDouble) { check_convergence("dam_break_step", 1.0, 0.5); }

}  // namespace
}  // namespace swesph
