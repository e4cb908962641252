// Stability at the extremes, a long lake at rest: the shipped cases/lake_at_rest_bump.toml (still water at 0.5 m over
// the bump z = 0.2 (1 - (x - 5)^2 / 4) on 3 < x < 7 m in a 10 m walled channel, 400 uniformly spaced particles, CFL
// 0.6, Monaghan alpha = 1) run for 100,000 steps instead of its 100 s (about 14,800 steps): 677 s of still water.
// The surface-datum scheme is exactly well-balanced on this lattice (README, "The method"), so nothing may drift
// beyond round-off, however long it runs. After every step (extreme/extreme_checks.hpp): positions, velocities and
// depths finite, depths positive, and the energy E = sum_i V_i g (z_i + d_i/2) (all potential) not risen by more than
// round-off (1e-11 of E); at every record (every 10,000 steps) the ledger closed to 1e-12 with no particle lost.
// Tracked over every particle and step: the surface change max |d + z - 0.5 m|, the speed max |u|, and how far any
// particle moved from where it started.
//
// Bounded form: 100,000 steps (about 5 s). The long form, 1,000,000 steps (6773 s of still water, 45 s of CPU time;
// measured once: surface change 7.8e-14 m, max |u| 3.7e-13 m/s, the same E to the last bit), is DISABLED_ below:
// run it with
//   build/tests/swesph_extreme_tests --gtest_also_run_disabled_tests --gtest_filter='LongLakeAtRest.DISABLED_*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "extreme/extreme_checks.hpp"
#include "scene/case_file.hpp"

namespace swesph {
namespace {

constexpr double kSurface = 0.5;          // m
constexpr double kStillTolerance = 1e-9;  // m and m/s: the verification suite's still-water bar (over 100 s)

struct StillOutcome {
  double surface_change_m = 0.0, speed_m_per_s = 0.0, displacement_m = 0.0;
};

StillOutcome run_lake(long long steps) {
  const Scene shipped = load_case(std::filesystem::path(SWESPH_CASES_DIR) / "lake_at_rest_bump.toml");
  // Still water keeps one time step throughout; the records fall on whole multiples of it.
  const double dt = Simulation(shipped).stable_time_step_s();
  constexpr long long kRecordEvery = 10000;
  Scene s = shipped;
  s.duration_s = static_cast<double>(steps) * dt;
  Simulation sim(s);
  const Eigen::ArrayXd start = sim.particles().position_m;
  extreme::StepMonitor monitor(sim);
  StillOutcome out;
  const auto on_step = [&](const Simulation& now) {
    monitor(now);
    const ParticleSet& p = now.particles();
    out.surface_change_m = std::max(out.surface_change_m, (p.depth_m + p.bed_elevation_m - kSurface).abs().maxCoeff());
    out.speed_m_per_s = std::max(out.speed_m_per_s, p.velocity_m_per_s.abs().maxCoeff());
    if (p.position_m.size() == start.size())
      out.displacement_m = std::max(out.displacement_m, (p.position_m - start).abs().maxCoeff());
  };
  try {
    for (long long k = kRecordEvery; k <= steps; k += kRecordEvery) {
      sim.advance_to(static_cast<double>(k) * dt, on_step);
      monitor.record(sim);
      EXPECT_LT(std::abs(sim.ledger().relative_imbalance()), extreme::kLedgerTolerance);
    }
  } catch (const InstabilityError& e) {
    ADD_FAILURE() << e.what();
  }
  std::cout << monitor.steps() << " steps (dt " << dt << " s) to t = " << sim.time_s() << " s: max |surface change| "
            << out.surface_change_m << " m, max |u| " << out.speed_m_per_s << " m/s, max displacement "
            << out.displacement_m << " m; E(end)/E(0) - 1 " << monitor.energy_change(sim) << ", largest rise in a step "
            << monitor.max_step_rise() << "\n";
  EXPECT_GE(monitor.steps(), steps);
  EXPECT_LE(monitor.steps(), steps + steps / kRecordEvery);  // at most one shortened step per record
  EXPECT_TRUE(monitor.healthy()) << monitor.problem();
  EXPECT_GT(monitor.min_depth_m(), 0.0);
  EXPECT_EQ(sim.particles().size(), static_cast<std::size_t>(s.particles.count));
  EXPECT_LE(monitor.max_step_rise(), extreme::kEnergyRoundOff);
  return out;
}

// Measured (dt = 6.77285e-3 s, 677 s of still water): max |surface change| 6.0e-14 m, max |u| 3.3e-13 m/s, no particle
// moved more than 3.6e-14 m, E at the end equal to E(0) to the last bit and never rose in a step. Bar: 1e-9 for each
// (the verification suite's still-water bar), which leaves room for four orders of magnitude of round-off growth.
TEST(LongLakeAtRest, SurfaceOverTheBumpStaysFlatForAHundredThousandSteps) {
  const StillOutcome out = run_lake(100000);
  EXPECT_LT(out.surface_change_m, kStillTolerance);
  EXPECT_LT(out.speed_m_per_s, kStillTolerance);
  EXPECT_LT(out.displacement_m, kStillTolerance);
}

// The long form (see the header).
TEST(LongLakeAtRest, DISABLED_SurfaceOverTheBumpStaysFlatForAMillionSteps) {
  const StillOutcome out = run_lake(1000000);
  EXPECT_LT(out.surface_change_m, kStillTolerance);
  EXPECT_LT(out.speed_m_per_s, kStillTolerance);
  EXPECT_LT(out.displacement_m, kStillTolerance);
}

}  // namespace
}  // namespace swesph
