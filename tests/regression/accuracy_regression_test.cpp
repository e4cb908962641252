// Accuracy regression guard: the shipped dam breaks (at CI-affordable particle counts) and smooth steady flows must
// not get worse by more than 30 % than the values recorded when the scheme was accepted (swesph 0.1.0, 2026-12-12,
// the commands in the README's results section; the runs are deterministic). The paper's bars, far looser, are asserted
// by the verification tests; these catch a regression long before it reaches them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/scene_run.hpp"
#include "scene/case_file.hpp"

namespace swesph {
namespace {

constexpr double kAllowedWorsening = 1.3;

struct Recorded {
  const char* case_name;
  std::vector<std::string> overrides;
  double time_s, particle_l2, grid_l2, shock_error_m;  // shock_error_m NaN: no shock in this case
};

constexpr double kFinalRecord = -1.0;  // time_s of a steady case: its last record, wherever the steady stop fell

void expect_no_worse(const Recorded& recorded) {
  SCOPED_TRACE(recorded.case_name);
  const auto dir = std::filesystem::temp_directory_path() / ("swesph_regression_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto case_file = std::filesystem::path(SWESPH_CASES_DIR) / (std::string(recorded.case_name) + ".toml");
  const Scene scene = load_case(case_file, recorded.overrides);
  const RunReport report = run_scene(scene, {dir / (scene.name + ".nc"), true});
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(report.failure) << *report.failure;
  const auto record = recorded.time_s == kFinalRecord
                          ? (report.records.empty() ? report.records.end() : report.records.end() - 1)
                          : std::find_if(report.records.begin(), report.records.end(),
                                         [&](const RecordReport& r) { return r.time_s == recorded.time_s; });
  ASSERT_NE(record, report.records.end());
  ASSERT_TRUE(record->at_particles && record->on_grid);
  EXPECT_LE(record->at_particles->paper_l2_depth, kAllowedWorsening * recorded.particle_l2);
  EXPECT_LE(record->on_grid->paper_l2_depth, kAllowedWorsening * recorded.grid_l2);
  if (!std::isnan(recorded.shock_error_m)) {
    ASSERT_TRUE(record->shock_position_m);
    // Shock errors of a few millimetres change sign between settings; bound the size, at least 5 mm.
    EXPECT_LE(std::abs(*record->shock_position_m - *record->exact_shock_position_m),
              kAllowedWorsening * std::max(std::abs(recorded.shock_error_m), 0.005));
  }
}

constexpr double kNoShock = std::numeric_limits<double>::quiet_NaN();

// The smooth steady flows at their shipped counts (the shock cases' norms swing with the particles' phase through
// the shock, 0.03-0.07, so a 30 % guard would trip on harmless changes; their verification bars stand).
TEST(AccuracyRegression, SmoothSteadyFlowsAtTheirSteadyStop) {
  expect_no_worse({"hump_paper_1", {}, kFinalRecord, 0.000519, 0.0006, kNoShock});
  expect_no_worse({"hump_paper_3", {}, kFinalRecord, 0.00426, 0.0105, kNoShock});
  expect_no_worse({"hump_goutal_subcritical", {}, kFinalRecord, 0.00164, 0.0017, kNoShock});
  expect_no_worse({"hump_goutal_transcritical", {}, kFinalRecord, 0.000846, 0.0016, kNoShock});
}

TEST(AccuracyRegression, WetDamBreaksAt2000Particles) {
  expect_no_worse({"dam_break_wet_0.1", {"particles.count=2000"}, 6.0, 0.0269, 0.0480, +0.0480});
  expect_no_worse({"dam_break_wet_0.25", {"particles.count=2000"}, 6.0, 0.0126, 0.0100, -0.0018});
  expect_no_worse({"dam_break_wet_0.5", {"particles.count=2000"}, 6.0, 0.0056, 0.0060, -0.0002});
}

TEST(AccuracyRegression, DryBedAtEveryOutputTime) {
  expect_no_worse({"dam_break_dry", {}, 0.5, 0.0078, 0.0823, kNoShock});
  expect_no_worse({"dam_break_dry", {}, 1.0, 0.0084, 0.0821, kNoShock});
  expect_no_worse({"dam_break_dry", {}, 1.5, 0.0070, 0.0723, kNoShock});
  expect_no_worse({"dam_break_dry", {}, 2.0, 0.0011, 0.0077, kNoShock});
}

TEST(AccuracyRegression, DamBreakOverAStep) { expect_no_worse({"dam_break_step", {}, 1.0, 0.0087, 0.0115, -0.0015}); }

}  // namespace
}  // namespace swesph
