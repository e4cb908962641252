// Verification: the shipped cases, run end to end through run_scene(), against their analytic solutions, held to
// the bars of the issue (the source paper's Table 1 norms, data/DESIGN.md section 4).
//
// The norm is the paper's: for depth d at the N wet points (exact depth > numerics.dry_depth),
//   L2 = sqrt( (1/N) sum_i ((d_i - d_i^exact) / d_i^exact)^2 ),
// evaluated AT THE PARTICLES, as the paper does (RunReport's at_particles; the grid norm is printed beside it).
// Where the paper's particle count is too slow for the default run, the case runs here at a CI-affordable count
// through a `particles.count=` override and the paper's count runs in full_count_test.cpp (label
// verification_full). Each test prints run_scene()'s report, so the measured numbers are in the test log.
// g = 9.81 m/s^2 throughout (the case files' value).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "core/scene_run.hpp"
#include "scene/case_file.hpp"
#include "support/scratch_directory_test.hpp"

namespace swesph {
namespace {

// The paper's L2 depth norms (data/DESIGN.md section 4, Table 1) and the other bars.
constexpr double kPaperL2DryBed = 0.0982;      // Ritter, at 0.5, 1.0, 1.5 and 2.0 s, 674 particles
constexpr double kPaperL2WetBed = 0.038;       // Stoker, t = 6 s, each ratio, 8000 particles
constexpr double kPaperL2Step = 0.219;         // step dam break, t = 1 s, 2000 particles
constexpr double kShockTolerance_m = 0.3;      // Stoker shock within 0.3 m of exact at t = 6 s
constexpr double kStillWaterTolerance = 1e-9;  // m and m/s, after 100 s
constexpr double kVolumeTolerance = 1e-12;     // relative, closed channels

// Runs one shipped case (cases/<stem>.toml) with `--set`-style overrides, writing its profile into a directory of
// its own that is removed when the test passes (kept for inspection when it fails).
class SceneRunTest : public testing::ScratchDirectoryTest {
 protected:
  static Scene load(const std::string& stem, const std::vector<std::string>& overrides = {}) {
    return load_shipped_case(stem, overrides);
  }

  RunReport run(const Scene& scene) {
    RunOptions options;
    options.output = output_dir_ / (scene.name + "_" + std::to_string(scene.particles.count) + ".nc");
    options.overwrite = true;
    RunReport report = run_scene(scene, options);
    std::cout << format_report(report);
    return report;
  }
};

// The last record of a run, which must be at time_s (the final time of a dam-break case).
const RecordReport& final_record(const RunReport& report, double time_s) {
  const RecordReport& record = report.records.back();
  EXPECT_DOUBLE_EQ(record.time_s, time_s);
  return record;
}

class DamBreakWetBed : public SceneRunTest {
 protected:
  // Stoker (1957); SWASHES (Delestre et al. 2013), "dam break on a wet domain without friction".
  // 200 m channel, dam at 100 m, d_L = 10 m, d_R = ratio * d_L, t = 6 s. The intermediate state solves
  //   2 (c_L - c_m) = (d_m - d_R) sqrt(g (d_m + d_R) / (2 d_m d_R)),  c = sqrt(g d),  u_m = 2 (c_L - c_m),
  // the shock runs at S = d_m u_m / (d_m - d_R); the rarefaction is d = (2 c_L - xi)^2 / (9 g), xi = (x - 100)/t.
  // The shock position is where the depth crosses (d_m + d_R)/2 (scene_reference.cpp).
  // The paper's count is 8000 (FullCount.*); here 2000, against the same bars.
  void check_stoker(const std::string& stem) {
    const Scene scene = load(stem, {"particles.count=2000"});
    ASSERT_EQ(scene.particles.count, 2000);
    const RunReport report = run(scene);
    ASSERT_FALSE(report.failure) << *report.failure;
    ASSERT_FALSE(report.records.empty());
    const RecordReport& record = final_record(report, 6.0);
    ASSERT_TRUE(record.at_particles && record.shock_position_m && record.exact_shock_position_m);
    EXPECT_LT(record.at_particles->paper_l2_depth, kPaperL2WetBed);
    EXPECT_LT(std::abs(*record.shock_position_m - *record.exact_shock_position_m), kShockTolerance_m)
        << "shock at " << *record.shock_position_m << " m, exact " << *record.exact_shock_position_m << " m";
  }
};

// Stoker, d_R/d_L = 0.1: d_m = 3.96175 m, u_m = 7.34077 m/s, S = 9.81929 m/s, shock at 158.916 m at 6 s.
TEST_F(DamBreakWetBed, MatchesStokerAtRatio0_1) { check_stoker("dam_break_wet_0.1"); }
// Stoker, d_R/d_L = 0.25: d_m = 5.51747 m, u_m = 5.09496 m/s, S = 9.31619 m/s, shock at 155.897 m at 6 s.
TEST_F(DamBreakWetBed, MatchesStokerAtRatio0_25) { check_stoker("dam_break_wet_0.25"); }
// Stoker, d_R/d_L = 0.5: d_m = 7.26920 m, u_m = 2.91993 m/s, S = 9.35376 m/s, shock at 156.123 m at 6 s.
TEST_F(DamBreakWetBed, MatchesStokerAtRatio0_5) { check_stoker("dam_break_wet_0.5"); }

class DamBreakDryBed : public SceneRunTest {};

// Ritter (1892); SWASHES, "dam break on a dry domain without friction". 7.3 m channel, dam at 3.37 m, d0 = 0.25 m,
// c0 = sqrt(g d0) = 1.56605 m/s; with xi = (x - 3.37)/t, for -c0 <= xi <= 2 c0:
//   d = (2 c0 - xi)^2 / (9 g),  u = 2 (xi + c0) / 3,
// still water upstream, dry beyond the front x = 3.37 + 2 c0 t (which leaves the channel at 1.2548 s through the
// free outfall). The shipped case at the paper's count, 674 particles; the bar holds at EVERY output time.
TEST_F(DamBreakDryBed, MatchesRitterAtEveryOutputTime) {
  const Scene scene = load("dam_break_dry");
  ASSERT_EQ(scene.particles.count, 674);
  const RunReport report = run(scene);
  ASSERT_FALSE(report.failure) << *report.failure;
  const std::vector<double> times_s{0.5, 1.0, 1.5, 2.0};
  ASSERT_EQ(report.records.size(), times_s.size());
  for (std::size_t k = 0; k < times_s.size(); ++k) {
    const RecordReport& record = report.records[k];
    SCOPED_TRACE("t = " + std::to_string(times_s[k]) + " s");
    EXPECT_DOUBLE_EQ(record.time_s, times_s[k]);
    ASSERT_TRUE(record.at_particles) << "no Ritter comparison at this time";
    EXPECT_LT(record.at_particles->paper_l2_depth, kPaperL2DryBed);
  }
}

class DamBreakStep : public SceneRunTest {};

// Dam break over a 1 m upward step at x = 10 m (20 m channel): 4 m of still water on the low bed, 1 m over the
// step, t = 1 s. Exact solution with mass + energy conserved across the stationary jump at the step (SWASHES,
// Delestre et al. 2013; Han & Warnecke 2014): rarefaction d = (2 c0 - xi)^2/(9 g), then (d1, u1) below the step
// with u1 = 2 (c0 - c1), then (d2, u2) on it with
//   d1 u1 = d2 u2,  d1 + u1^2/(2g) = d2 + u2^2/(2g) + 1 m,  u2 = (d2 - 1) sqrt(g (d2 + 1) / (2 d2)),
// giving d1 = 3.09228 m, u1 = 1.51287 m/s, d2 = 1.89991 m, u2 = 2.46233 m/s, shock speed 5.19851 m/s (at 15.1985 m).
// The paper's initial depths are not stated; this is data/DESIGN.md's SWASHES setup, at the paper's 2000 particles.
// The shock is also held to the 0.3 m of the Stoker bar.
TEST_F(DamBreakStep, MatchesEnergyClosure) {
  const Scene scene = load("dam_break_step");
  ASSERT_EQ(scene.particles.count, 2000);
  const RunReport report = run(scene);
  ASSERT_FALSE(report.failure) << *report.failure;
  EXPECT_NE(report.reference_name.find("energy"), std::string::npos) << report.reference_name;
  ASSERT_FALSE(report.records.empty());
  const RecordReport& record = final_record(report, 1.0);
  ASSERT_TRUE(record.at_particles && record.shock_position_m && record.exact_shock_position_m);
  EXPECT_LT(record.at_particles->paper_l2_depth, kPaperL2Step);
  EXPECT_LT(std::abs(*record.shock_position_m - *record.exact_shock_position_m), kShockTolerance_m)
      << "shock at " << *record.shock_position_m << " m, exact " << *record.exact_shock_position_m << " m";
}

class LakeAtRest : public SceneRunTest {
 protected:
  // Lake at rest (SWASHES, "lake at rest with an immersed bump"; the well-balancing test): still water with a flat
  // surface eta over a bed z(x), d(x) = max(0, eta - z(x)), u = 0, for all t. The bar: after 100 s,
  // max |surface - initial surface| < 1e-9 m and max |u| < 1e-9 m/s over the particles (RunReport), and the
  // depth error at the particles at every record below 1e-9 m.
  void check_still(const std::string& stem, int expected_count) {
    const Scene scene = load(stem);
    ASSERT_EQ(scene.particles.count, expected_count);
    ASSERT_DOUBLE_EQ(scene.duration_s, 100.0);
    const RunReport report = run(scene);
    ASSERT_FALSE(report.failure) << *report.failure;
    ASSERT_FALSE(report.records.empty());
    EXPECT_DOUBLE_EQ(report.records.back().time_s, 100.0);
    EXPECT_EQ(report.final_particles, report.initial_particles);
    EXPECT_LT(report.max_surface_change_m, kStillWaterTolerance);
    EXPECT_LT(report.max_speed_m_per_s, kStillWaterTolerance);
    for (const RecordReport& record : report.records) {
      SCOPED_TRACE("t = " + std::to_string(record.time_s) + " s");
      ASSERT_TRUE(record.at_particles);
      EXPECT_LT(record.at_particles->linf_depth_m, kStillWaterTolerance);
    }
  }
};

// Surface 4 m over a 1 m step at x = 10 m (depth 4 m, then 3 m), 20 m channel, 2000 uniformly spaced particles.
TEST_F(LakeAtRest, StaysAtRestOverStepFor100s) { check_still("lake_at_rest_step", 2000); }
// Surface 0.5 m over the bump z = 0.2 (1 - (x - 5)^2 / 4) on 3 < x < 7 m, 10 m channel, 400 particles.
TEST_F(LakeAtRest, StaysAtRestOverBumpFor100s) { check_still("lake_at_rest_bump", 400); }

class VolumeBalance : public SceneRunTest {};

// Every particle carries a fixed volume, so in a channel closed by walls the total, sum_i V_i, must not change
// beyond round-off: |V(t_end) - V(0)| / V(0) < 1e-12, with nothing booked as outflow and no particle lost. Several
// runs in one process (this also catches state leaking from one Simulation into the next). Each closed shipped
// case, at a CI-affordable count or duration where the shipped one is long.
TEST_F(VolumeBalance, ClosesToRoundOffInClosedChannels) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs{
      {"dam_break_wet_0.1", {"particles.count=2000"}},
      {"dam_break_wet_0.25", {"particles.count=2000"}},
      {"dam_break_wet_0.5", {"particles.count=2000"}},
      {"dam_break_step", {}},
      {"lake_at_rest_step", {"scene.duration=10.0", "output.times=[10.0]"}},
      {"lake_at_rest_bump", {}},
  };
  for (const auto& [stem, overrides] : runs) {
    SCOPED_TRACE(stem);
    const Scene scene = load(stem, overrides);
    ASSERT_EQ(scene.channel.left, BoundaryType::Wall);
    ASSERT_EQ(scene.channel.right, BoundaryType::Wall);
    const RunReport report = run(scene);
    EXPECT_FALSE(report.failure) << *report.failure;
    EXPECT_EQ(report.final_particles, report.initial_particles);
    EXPECT_EQ(report.outflow_volume, 0.0);
    EXPECT_LT(std::abs(report.relative_volume_imbalance), kVolumeTolerance);
    EXPECT_LT(std::abs(report.final_volume - report.initial_volume) / report.initial_volume, kVolumeTolerance);
  }
}

// The open (free-outfall) channel of the dry-bed case: what is still in the channel plus what has left it must
// equal the initial volume to round-off, (V + V_out - V0)/V0 < 1e-12, and by 2 s water must have left (the
// Ritter front reaches 7.3 m at 1.2548 s).
TEST_F(VolumeBalance, BooksOutflowToRoundOffAtFreeOutfall) {
  const Scene scene = load("dam_break_dry");
  ASSERT_EQ(scene.channel.right, BoundaryType::FreeOutfall);
  const RunReport report = run(scene);
  ASSERT_FALSE(report.failure) << *report.failure;
  EXPECT_GT(report.outflow_volume, 0.0);
  EXPECT_LT(report.final_particles, report.initial_particles);
  EXPECT_LT(std::abs(report.relative_volume_imbalance), kVolumeTolerance);
}

}  // namespace
}  // namespace swesph
