// Verification at the source paper's particle counts where they are too slow for the default test run: the
// wet-bed dam breaks at 8000 particles (the shipped cases, unmodified). The dry-bed (674), step (2000) and
// lake-at-rest cases already run at their shipped counts in dam_break_test.cpp.
//
// Every test here is named FullCount.*; CTest gives these the label verification_full (tests/CMakeLists.txt),
// which CI excludes. Same bars as dam_break_test.cpp, at the paper's count:
//   paper L2 of depth at the N wet particles, sqrt((1/N) sum ((d - d_exact)/d_exact)^2) < 0.038 at t = 6 s, and
//   the shock (where depth crosses the mean of the intermediate and downstream depths) within 0.3 m of exact.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "core/scene_run.hpp"
#include "scene/case_file.hpp"
#include "support/scratch_directory_test.hpp"

namespace swesph {
namespace {

constexpr double kPaperL2WetBed = 0.038;   // data/DESIGN.md section 4, Table 1: Stoker, 8000 particles, t = 6 s
constexpr double kShockTolerance_m = 0.3;  // the shock bar at t = 6 s
constexpr int kPaperWetBedParticles = 8000;

class FullCount : public testing::ScratchDirectoryTest {
 protected:
  // Stoker (1957); SWASHES (Delestre et al. 2013), "dam break on a wet domain without friction": 200 m channel, dam
  // at 100 m, d_L = 10 m, t = 6 s. The intermediate state solves
  //   2 (c_L - c_m) = (d_m - d_R) sqrt(g (d_m + d_R) / (2 d_m d_R)),  c = sqrt(g d),  u_m = 2 (c_L - c_m),
  // and the shock runs at S = d_m u_m / (d_m - d_R).
  void check_stoker(const std::string& stem) {
    const Scene scene = load_shipped_case(stem);
    ASSERT_EQ(scene.particles.count, kPaperWetBedParticles) << "the shipped case is no longer at the paper's count";
    RunOptions options;
    options.output = output_dir_ / (scene.name + ".nc");
    options.overwrite = true;
    const RunReport report = run_scene(scene, options);
    std::cout << format_report(report);
    ASSERT_FALSE(report.failure) << *report.failure;
    ASSERT_FALSE(report.records.empty());
    const RecordReport& record = report.records.back();
    EXPECT_DOUBLE_EQ(record.time_s, 6.0);
    ASSERT_TRUE(record.at_particles && record.shock_position_m && record.exact_shock_position_m);
    EXPECT_LT(record.at_particles->paper_l2_depth, kPaperL2WetBed);
    // The goal at the paper's count: half the paper's norm, at the particles.
    EXPECT_LT(record.at_particles->paper_l2_depth, 0.5 * kPaperL2WetBed);
    EXPECT_LT(std::abs(*record.shock_position_m - *record.exact_shock_position_m), kShockTolerance_m)
        << "shock at " << *record.shock_position_m << " m, exact " << *record.exact_shock_position_m << " m";
  }
};

// Stoker, d_R/d_L = 0.1: d_m = 3.96175 m, u_m = 7.34077 m/s, S = 9.81929 m/s, shock at 158.916 m at 6 s.
TEST_F(FullCount, DamBreakWetBedRatio0_1At8000Particles) { check_stoker("dam_break_wet_0.1"); }
// Stoker, d_R/d_L = 0.25: d_m = 5.51747 m, u_m = 5.09496 m/s, S = 9.31619 m/s, shock at 155.897 m at 6 s.
TEST_F(FullCount, DamBreakWetBedRatio0_25At8000Particles) { check_stoker("dam_break_wet_0.25"); }
// Stoker, d_R/d_L = 0.5: d_m = 7.26920 m, u_m = 2.91993 m/s, S = 9.35376 m/s, shock at 156.123 m at 6 s.
TEST_F(FullCount, DamBreakWetBedRatio0_5At8000Particles) { check_stoker("dam_break_wet_0.5"); }

}  // namespace
}  // namespace swesph

namespace swesph {
namespace {

// Hydraulic jumps at inflow Froude 5.74 and 7.0 in the Gharangik & Chaudhry (1991) flume (13.695 m reach), 400
// particles at the start: the gradually-varied-flow equation dd/dx = -S_f/(1 - Fr^2) integrated from both ends,
// the jump where the momentum functions Q^2/(g A) + B d^2/2 match (reference/frictional_jump.hpp). They take
// 150-190 s of flow (1-2 minutes of wall time) to settle. Bars: steady, the ledger closed to 1e-10, the paper's
// L2 0.178 (against its experiment; here against the reference), the toe within 5 % of the flume length.
void check_long_jump(const RunReport& report) {
  std::cout << format_report(report);
  ASSERT_FALSE(report.failure) << *report.failure;
  EXPECT_TRUE(report.steady && report.steady->reached);
  EXPECT_LT(std::abs(report.relative_volume_imbalance), 1e-10);
  const RecordReport& record = report.records.back();
  ASSERT_TRUE(record.at_particles && record.shock_position_m && record.exact_shock_position_m);
  EXPECT_LT(record.at_particles->paper_l2_depth, 0.178);
  EXPECT_LT(std::abs(*record.shock_position_m - *record.exact_shock_position_m), 0.05 * 13.695);
}

TEST_F(FullCount, HydraulicJumpFroude5_74SettlesWhereFrictionPutsIt) {
  RunOptions options;
  options.output = output_dir_ / "hydraulic_jump_fr5.74.nc";
  check_long_jump(run_scene(load_shipped_case("hydraulic_jump_fr5.74"), options));
}

TEST_F(FullCount, HydraulicJumpFroude7_0SettlesWhereFrictionPutsIt) {
  RunOptions options;
  options.output = output_dir_ / "hydraulic_jump_fr7.0.nc";
  check_long_jump(run_scene(load_shipped_case("hydraulic_jump_fr7.0"), options));
}

}  // namespace
}  // namespace swesph
