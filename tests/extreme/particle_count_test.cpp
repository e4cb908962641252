// Stability at the extremes, particle counts: the paper's wet dam break (ratio 0.1: 200 m walled channel, dam at
// 100 m, 10 m and 1 m of still water, frictionless, Monaghan alpha = 1, equal particle volumes) from 50 particles to
// 100,000. Every step is watched (extreme/extreme_checks.hpp): positions, velocities and depths finite, depths
// positive; at every record the ledger closes to 1e-12 with nothing lost and the energy has not risen beyond
// round-off. Against Stoker (d_m = 3.96175 m, u_m = 7.34077 m/s, shock speed 9.81929 m/s) the paper's normalised L2
// at the particles.
//
// Bounded forms: 50, 500 and 5000 particles to the paper's 6 s; 100,000 particles to 0.02 s (307 steps, 10-16 s of
// wall time: 3-5 times the per-particle cost of the smaller runs, a third of it system time). The long form,
// 1,000,000 particles to the same 0.02 s (about 3000 steps; estimated at half an hour, not run here), is DISABLED_
// below: run it with
//   build/tests/swesph_extreme_tests --gtest_also_run_disabled_tests --gtest_filter='ParticleCount.DISABLED_*'
// g = 9.81 m/s^2.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

#include "extreme/extreme_checks.hpp"
#include "reference/error_norms.hpp"
#include "reference/stoker_dam_break.hpp"
#include "support/scenes.hpp"

namespace swesph {
namespace {

using extreme::span_of;

constexpr double kG = 9.81;
constexpr double kPaperL2WetBed = 0.038;

using Clock = std::chrono::steady_clock;

// Runs the ratio-0.1 dam break with `count` particles to end_s (records at `interval_s`); returns the paper L2 at the
// end, having made the sound-run claims.
double run_count(int count, double end_s, double interval_s) {
  Scene s = testing::dam_break_scene(200.0, 100.0, 10.0, 1.0, count, end_s);
  s.viscosity = ViscositySpec{1.0, 0.0};
  const auto start = Clock::now();
  Simulation sim(s);
  extreme::StepMonitor monitor(sim);
  const auto failure = advance_through(sim, monitor, extreme::record_times(interval_s, end_s));
  EXPECT_FALSE(failure) << *failure;
  const StokerDamBreak stoker(10.0, 1.0, 100.0, kG);
  const ParticleSet& p = sim.particles();
  const ErrorNorms norms = compute_error_norms(span_of(p.position_m), span_of(p.depth_m), span_of(p.velocity_m_per_s),
                                               stoker, sim.time_s(), s.numerics.dry_depth_m, kG);
  std::cout << count << " particles, t = " << sim.time_s() << " s: paper L2 depth " << norms.paper_l2_depth
            << " velocity " << norms.paper_l2_velocity << "; wall "
            << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
  extreme::expect_sound_closed_run(sim, monitor, static_cast<std::size_t>(count));
  return norms.paper_l2_depth;
}

// Measured paper L2 at 6 s: 50 particles 0.128 (48 steps), 500 0.0658 (459), 5000 0.0167 (4509); E fell at every
// step of every run. Bars: the paper's 0.038 at 5000 (the paper's own count is 8000), and the error falling with each
// decade of particles.
TEST(ParticleCount, FiftyToFiveThousandStayFiniteAndConvergeToStoker) {
  std::vector<double> l2;
  for (const int count : {50, 500, 5000}) {
    SCOPED_TRACE(std::to_string(count) + " particles");
    l2.push_back(run_count(count, 6.0, 1.0));
  }
  EXPECT_LT(l2[1], l2[0]);
  EXPECT_LT(l2[2], l2[1]);
  EXPECT_LT(l2[2], kPaperL2WetBed);
}

// 100,000 particles (1.1 mm apart upstream, 11 mm downstream) to 0.02 s, records every 0.005 s. Measured: paper L2
// 0.00183 (the wave is 0.2 m long by then; the shock has moved 0.2 m), E fell at every step. Bar: the paper's 0.038.
TEST(ParticleCount, HundredThousandStaysFiniteAndPositive) {
  EXPECT_LT(run_count(100000, 0.02, 0.005), kPaperL2WetBed);
}

// The long form: 1,000,000 particles to 0.1 s (see the header for how to run it).
TEST(ParticleCount, DISABLED_MillionStaysFiniteAndPositive) {
  EXPECT_LT(run_count(1000000, 0.02, 0.005), kPaperL2WetBed);
}

}  // namespace
}  // namespace swesph
