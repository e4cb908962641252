// Stability at the extremes, dam breaks: wet beds from a downstream/upstream depth ratio of 0.9 down to 1e-4, dry
// beds from 1 mm to 1 m of water, and the same dam break in a 0.1 m flume and a 100 km river.
//
// Every run is a closed (walled), frictionless channel with Monaghan viscosity alpha = 1, beta = 0 (the shipped
// cases' value), driven through Simulation::advance_to with a StepMonitor (extreme/extreme_checks.hpp) that checks
// after every step: positions, velocities and depths finite, depths positive; and at every record: the ledger
// closed to 1e-12 relative, nothing lost, and the energy E = sum_i V_i (u_i^2/2 + g (z_i + d_i/2)) not risen since
// the previous record by more than round-off (1e-11 of E(0)). Per step E is printed, not held: in the first few
// steps after the dam is removed it rises by up to 8.3e-8 of E(0) at the small ratios and 2.5e-7 on the dry beds
// (the leap-frog's O(dt^2) energy error at the discontinuity, not round-off); it never rises per step at ratios 0.9
// and 0.138 or in the scale-invariance runs. Where an analytic solution exists the error is held to a stated bound:
//  * wet beds, Stoker: the source paper's L2 = 0.038 (normalised depth norm at the particles, data/DESIGN.md
//    section 4; the paper's wet-bed bar at 8000 particles), over every particle whose exact depth exceeds
//    numerics.dry_depth (set to a tenth of the downstream depth, so the shallow reach counts); the shock within one
//    initial particle spacing of the undisturbed downstream reach (its resolution there);
//  * dry beds, Ritter: the paper's dry-bed L2 = 0.0982 at every record, and the front;
//  * scale invariance: the flume and the river against each other, in dimensionless form.
// Bounded forms (the whole extreme label runs in 75-80 s on the shared two-core machine): 2000-4000 particles, 6 s. The
// long forms are the paper's 8000 particles (wet) and, for the small ratios, uniform spacing; measured once at 8000
// with graded spacing: L2 0.0302 (ratio 1e-3, 32270 steps) and 0.0376 (ratio 1e-4 to 5.5 s, 38534 steps); uniform
// spacing at 2000 particles: 0.0665 (ratio 1e-2, 28777 steps), 0.201 (ratio 1e-3, 140893 steps, a minute).
// g = 9.81 m/s^2 throughout.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "extreme/extreme_checks.hpp"
#include "output/profile_interpolation.hpp"
#include "reference/error_norms.hpp"
#include "reference/ritter_dam_break.hpp"
#include "reference/stoker_dam_break.hpp"
#include "support/scenes.hpp"

namespace swesph {
namespace {

using extreme::span_of;

constexpr double kG = 9.81;
constexpr double kPaperL2WetBed = 0.038;   // Stoker, the source paper's bar
constexpr double kPaperL2DryBed = 0.0982;  // Ritter, the source paper's bar

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// ---------------------------------------------------------------------------------------------------------------
// Wet beds. The paper's channel: 200 m, dam at 100 m, 10 m upstream, ratio * 10 m downstream, walls at both ends,
// to t = 6 s (records every 0.5 s). At ratio 1e-4 the shock runs at 16.8 m/s and would reach the wall at 5.95 s,
// so that run stops at 5.5 s (shock at 192.47 m). Stoker's intermediate states: ratio 0.9 d_m = 9.4933 m; 0.138
// (the critical ratio: the flow behind the shock is critical, Fr = u_m/c_m = 1.00) 4.4413 m; 1e-2 1.7118 m; 1e-3
// 0.6683 m; 1e-4 0.2396 m.
struct WetCase {
  double ratio;
  int count;
  ParticleSpacing spacing;
  double end_s;
};

struct WetOutcome {
  double paper_l2 = 0.0, shock_error_m = 0.0, downstream_spacing_m = 0.0;
};

WetOutcome run_wet(const WetCase& c) {
  const double upstream = 10.0, downstream = c.ratio * upstream;
  Scene s = testing::dam_break_scene(200.0, 100.0, upstream, downstream, c.count, c.end_s);
  s.viscosity = ViscositySpec{1.0, 0.0};
  s.particles.spacing = c.spacing;
  s.numerics.dry_depth_m = 0.1 * downstream;
  const auto start = Clock::now();
  Simulation sim(s);
  const ParticleSet& p0 = sim.particles();
  WetOutcome out;
  const Eigen::Index last = p0.position_m.size() - 1;
  out.downstream_spacing_m = p0.volume[last] / p0.wetted_area[last];
  extreme::StepMonitor monitor(sim);
  const auto failure = advance_through(sim, monitor, extreme::record_times(0.5, c.end_s));
  EXPECT_FALSE(failure) << *failure;
  const StokerDamBreak stoker(upstream, downstream, 100.0, kG);
  const ParticleSet& p = sim.particles();
  const ErrorNorms norms = compute_error_norms(span_of(p.position_m), span_of(p.depth_m), span_of(p.velocity_m_per_s),
                                               stoker, sim.time_s(), s.numerics.dry_depth_m, kG);
  const double shock =
      shock_position_m(span_of(p.position_m), span_of(p.depth_m), 0.5 * (stoker.intermediate_depth_m() + downstream));
  out.paper_l2 = norms.paper_l2_depth;
  out.shock_error_m = shock - stoker.shock_position_m(sim.time_s());
  const char* spacing = c.spacing == ParticleSpacing::Graded    ? "graded"
                        : c.spacing == ParticleSpacing::Uniform ? "uniform"
                                                                : "equal_volume";
  std::cout << "ratio " << c.ratio << ", " << c.count << " particles, " << spacing << ", t = " << sim.time_s()
            << " s: paper L2 depth " << norms.paper_l2_depth << " velocity " << norms.paper_l2_velocity << " ("
            << norms.wet_points << " points); shock at " << shock << " m, exact "
            << stoker.shock_position_m(sim.time_s()) << " m, error " << out.shock_error_m << " m (downstream spacing "
            << out.downstream_spacing_m << " m); wall " << seconds_since(start) << " s\n";
  extreme::expect_sound_closed_run(sim, monitor, static_cast<std::size_t>(c.count));
  return out;
}

void expect_matches_stoker(const WetCase& c) {
  const WetOutcome out = run_wet(c);
  EXPECT_LT(out.paper_l2, kPaperL2WetBed);
  EXPECT_LT(std::abs(out.shock_error_m), out.downstream_spacing_m);
}

// Near the still-water limit the waves are weak: measured L2 0.0017, shock error -0.0004 m (spacing 0.105 m).
TEST(ExtremeDamBreak, DepthRatioNineTenthsMatchesStoker) {
  expect_matches_stoker({0.9, 2000, ParticleSpacing::EqualVolume, 6.0});
}

// The critical ratio, default spacing: measured L2 0.0116, shock +0.032 m (spacing 0.41 m).
TEST(ExtremeDamBreak, DepthRatioCriticalPoint138MatchesStoker) {
  expect_matches_stoker({0.138, 2000, ParticleSpacing::EqualVolume, 6.0});
}

// Below a ratio of about 0.05 equal volumes leave the shallow reach 1/ratio times sparser than the deep one (the
// README's advice: choose graded). Graded spacing, measured: ratio 1e-2 at 2000 particles L2 0.023, shock +0.067 m
// (spacing 0.55 m).
TEST(ExtremeDamBreak, DepthRatioOneInAHundredMatchesStokerWithGradedSpacing) {
  expect_matches_stoker({1e-2, 2000, ParticleSpacing::Graded, 6.0});
}

// Graded, 4000 particles (at 2000 the L2 is 0.0407, above the bar): measured L2 0.0357, shock -0.076 m (spacing
// 0.82 m).
TEST(ExtremeDamBreak, DepthRatioOneInAThousandMatchesStokerWithGradedSpacing) {
  expect_matches_stoker({1e-3, 4000, ParticleSpacing::Graded, 6.0});
}

// 1 mm downstream of 10 m. Graded, 4000 particles (2000: L2 0.0586): measured L2 0.0333, shock -0.34 m (spacing
// 2.5 m: graded spacing ~ 1/sqrt(depth) leaves the 1 mm reach 100 times sparser than the deep one).
TEST(ExtremeDamBreak, DepthRatioOneInTenThousandMatchesStokerWithGradedSpacing) {
  expect_matches_stoker({1e-4, 4000, ParticleSpacing::Graded, 5.5});
}

// The default spacing (equal volumes) at the small ratios: sound (finite, positive, ledger, energy) but not accurate,
// the README's known limit. Measured L2 0.166 (1e-2) and 0.686 (1e-3), held below 1.25 times that: a regression
// guard, not an accuracy claim (the graded tests above make that). Ratio 1e-4 is left out: the 100 m of 1 mm water
// hold a fifth of one particle's volume, so the case file refuses it below 10,001 particles ("each wet reach must
// hold at least one particle"); built in code at 2000 it runs as a dry bed (L2 2.96 against Stoker), and at 10,001
// (one particle downstream; 9107 steps) it is sound but L2 0.85.
TEST(ExtremeDamBreak, SmallDepthRatiosStayFiniteAndPositiveAtDefaultSpacing) {
  const std::vector<std::pair<WetCase, double>> cases{{{1e-2, 2000, ParticleSpacing::EqualVolume, 6.0}, 0.166},
                                                      {{1e-3, 2000, ParticleSpacing::EqualVolume, 6.0}, 0.686}};
  for (const auto& [c, measured] : cases) {
    SCOPED_TRACE("ratio " + std::to_string(c.ratio));
    const WetOutcome out = run_wet(c);
    EXPECT_LT(out.paper_l2, 1.25 * measured);
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Dry beds, Ritter. The shipped dry-bed case's reservoir (3.37 m of 0.25 m water: 13.48 h0 long) scaled with the
// upstream depth h0, a dry reach 40 h0 long beyond it and walls at both ends; 674 particles (the paper's count).
// In units of h0 and sqrt(h0/g) every run is the same: records at t* = t sqrt(g/h0) = 2, 4, 8, 12 (the rarefaction
// reaches the upstream wall at t* = 13.48; the front, at x* = 2 t*, is 24 h0 beyond the dam at t* = 12, far from
// the downstream wall). numerics.dry_depth scales too: 0.004 h0 (the 1 mm of the 0.25 m case), whose exact contour
// runs at xi = 2 c0 - 3 sqrt(g dry) = (2 - 3 sqrt(0.004)) c0 = 1.8103 c0 behind the front proper at 2 c0.
struct DryRecord {
  double front_star = 0.0, leading_star = 0.0, paper_l2 = 0.0;
  std::vector<double> x_star, d_star;
};

std::vector<DryRecord> run_dry(double h0) {
  const double reservoir = 13.48 * h0, length = reservoir + 40.0 * h0, c0 = std::sqrt(kG * h0);
  const double time_scale = std::sqrt(h0 / kG);
  Scene s = testing::dam_break_scene(length, reservoir, h0, 0.0, 674, 12.0 * time_scale);
  s.viscosity = ViscositySpec{1.0, 0.0};
  s.numerics.dry_depth_m = 0.004 * h0;
  Simulation sim(s);
  extreme::StepMonitor monitor(sim);
  const RitterDamBreak ritter(h0, reservoir, kG);
  std::vector<DryRecord> records;
  std::vector<double> times;
  for (const double t_star : {2.0, 4.0, 8.0, 12.0}) times.push_back(t_star * time_scale);
  const auto failure = advance_through(sim, monitor, times, [&](const Simulation& now) {
    const ParticleSet& p = now.particles();
    const double t = now.time_s();
    DryRecord r;
    // The front as the output reads it: the SPH depth interpolated onto points h0/100 apart beyond the dam.
    const NeighbourCloud cloud = now.neighbour_cloud();
    const ParticleView view{cloud.position_m,         cloud.volume,           cloud.depth_m,
                            cloud.smoothing_length_m, cloud.velocity_m_per_s, cloud.bed_elevation_m};
    std::vector<double> points;
    for (int k = 0; k <= 4000; ++k) points.push_back(reservoir + 0.01 * h0 * k);
    const ProfileFields grid = interpolate_profile(
        points, view, s.numerics.dry_depth_m, [](double) { return 0.0; }, [](double) { return 1.0; });
    r.front_star = (front_position_m(points, grid.water_depth_m, s.numerics.dry_depth_m) - reservoir) / (c0 * t);
    r.leading_star = (p.position_m.maxCoeff() - reservoir) / (c0 * t);
    r.paper_l2 = compute_error_norms(span_of(p.position_m), span_of(p.depth_m), span_of(p.velocity_m_per_s), ritter, t,
                                     s.numerics.dry_depth_m, kG)
                     .paper_l2_depth;
    for (Eigen::Index i = 0; i < p.position_m.size(); ++i) {
      r.x_star.push_back((p.position_m[i] - reservoir) / h0);
      r.d_star.push_back(p.depth_m[i] / h0);
    }
    std::cout << "h0 " << h0 << " m, t* " << t / time_scale << ": front (" << s.numerics.dry_depth_m
              << " m contour) / (c0 t) = " << r.front_star
              << " (exact 1.8103), leading particle / (c0 t) = " << r.leading_star << " (exact front 2); paper L2 "
              << r.paper_l2 << "\n";
    records.push_back(std::move(r));
  });
  EXPECT_FALSE(failure) << *failure;
  extreme::expect_sound_closed_run(sim, monitor, 674);
  return records;
}

// The front is read as the output reads it (the SPH depth interpolated onto points, output/profile_interpolation.hpp)
// at the 0.004 h0 contour. Measured, both depths alike, at t* = 2, 4, 8, 12: front / (c0 t) = 1.7603, 1.7801,
// 1.7775, 1.7800 against the exact contour's 1.8103 (the README's known 1 mm lag: fixed-volume particles thin out
// at the front); the leading particle at 1.466, 1.574, 1.661, 1.702 against the exact front's 2; paper L2 0.0081,
// 0.0078, 0.0104, 0.0169 (bar 0.0982). Bars: the front within 0.075 of 1.8103 (the measured 0.050 lag at t* = 2
// and a half again), the paper's L2. The two runs agree to 5.7e-12 in x/h0 and 1.2e-12 in d/h0 over every particle
// and record (the front to 1e-12); bar 1e-10.
TEST(ExtremeDryBed, OneMillimetreAndOneMetreReservoirsGiveTheSameDimensionlessFront) {
  const std::vector<DryRecord> thin = run_dry(1e-3), deep = run_dry(1.0);
  ASSERT_EQ(thin.size(), 4u);
  ASSERT_EQ(deep.size(), 4u);
  const double exact_contour = 2.0 - 3.0 * std::sqrt(0.004);
  double worst_x = 0.0, worst_d = 0.0;
  for (std::size_t k = 0; k < thin.size(); ++k) {
    SCOPED_TRACE("record " + std::to_string(k));
    for (const DryRecord* r : {&thin[k], &deep[k]}) {
      EXPECT_LT(r->paper_l2, kPaperL2DryBed);
      EXPECT_NEAR(r->front_star, exact_contour, 0.075);
    }
    ASSERT_EQ(thin[k].x_star.size(), deep[k].x_star.size());
    for (std::size_t i = 0; i < thin[k].x_star.size(); ++i) {
      worst_x = std::max(worst_x, std::abs(thin[k].x_star[i] - deep[k].x_star[i]));
      worst_d = std::max(worst_d, std::abs(thin[k].d_star[i] - deep[k].d_star[i]));
    }
    std::cout << "record " << k << ": front / (c0 t), 1 mm minus 1 m: " << thin[k].front_star - deep[k].front_star
              << "\n";
    EXPECT_NEAR(thin[k].front_star, deep[k].front_star, 1e-10);
  }
  std::cout << "1 mm against 1 m: max |dx/h0| " << worst_x << ", max |dd/h0| " << worst_d << "\n";
  EXPECT_LT(worst_x, 1e-10);
  EXPECT_LT(worst_d, 1e-10);
}

// ---------------------------------------------------------------------------------------------------------------
// Scale invariance. Froude similarity: the paper's ratio-0.1 dam break (200 m, dam at 100 m, 10 m and 1 m, 6 s)
// with lengths and depths scaled by s = L / 200 m and times by sqrt(s): a 0.1 m flume (5 mm and 0.5 mm of water,
// 0.134 s) and a 100 km river (5 km and 500 m, 134 s), 2000 particles each. Nothing in the scheme has a length or
// time scale of its own (the depth tolerance, the smoothing-length cap and the viscosity's 0.01 l^2 are relative),
// so d/h0 against x/L must agree to round-off amplified over the run. Both against Stoker too (the paper's 0.038).
struct ScaledRun {
  std::vector<std::vector<double>> x_star, d_star, u_star;
  double paper_l2 = 0.0;
};

ScaledRun run_scaled(double length_m) {
  const double scale = length_m / 200.0, time_scale = std::sqrt(scale);
  const double upstream = 10.0 * scale, downstream = 1.0 * scale;
  Scene s = testing::dam_break_scene(length_m, 100.0 * scale, upstream, downstream, 2000, 6.0 * time_scale);
  s.viscosity = ViscositySpec{1.0, 0.0};
  s.numerics.dry_depth_m = 0.1 * downstream;
  Simulation sim(s);
  extreme::StepMonitor monitor(sim);
  ScaledRun run;
  std::vector<double> times;
  for (const double t : {1.5, 3.0, 4.5, 6.0}) times.push_back(t * time_scale);
  const auto failure = advance_through(sim, monitor, times, [&](const Simulation& now) {
    const ParticleSet& p = now.particles();
    std::vector<double> x, d, u;
    for (Eigen::Index i = 0; i < p.position_m.size(); ++i) {
      x.push_back(p.position_m[i] / length_m);
      d.push_back(p.depth_m[i] / upstream);
      u.push_back(p.velocity_m_per_s[i] / std::sqrt(kG * upstream));
    }
    run.x_star.push_back(std::move(x));
    run.d_star.push_back(std::move(d));
    run.u_star.push_back(std::move(u));
  });
  EXPECT_FALSE(failure) << *failure;
  const StokerDamBreak stoker(upstream, downstream, 100.0 * scale, kG);
  const ParticleSet& p = sim.particles();
  run.paper_l2 = compute_error_norms(span_of(p.position_m), span_of(p.depth_m), span_of(p.velocity_m_per_s), stoker,
                                     sim.time_s(), s.numerics.dry_depth_m, kG)
                     .paper_l2_depth;
  std::cout << "L = " << length_m << " m: paper L2 " << run.paper_l2 << "\n";
  extreme::expect_sound_closed_run(sim, monitor, 2000);
  return run;
}

// Measured: paper L2 0.026857 for both (bar 0.038); over the four records (t = 1.5, 3, 4.5, 6 s in the 200 m
// channel's time) the largest difference at any particle is 1.1e-11 in x/L, 6.0e-10 in d/h0 and 3.0e-9 in
// u/sqrt(g h0): the depth solve stops within 1e-12 relative at a different iterate at each scale, and the shock
// amplifies the difference. Bar 1e-8 for each (three times the largest measured).
TEST(ScaleInvariance, FlumeAndRiverDamBreaksHaveTheSameDimensionlessProfiles) {
  const ScaledRun flume = run_scaled(0.1), river = run_scaled(100000.0);
  EXPECT_LT(flume.paper_l2, kPaperL2WetBed);
  EXPECT_LT(river.paper_l2, kPaperL2WetBed);
  ASSERT_EQ(flume.x_star.size(), 4u);
  ASSERT_EQ(river.x_star.size(), 4u);
  for (std::size_t k = 0; k < flume.x_star.size(); ++k) {
    double worst_x = 0.0, worst_d = 0.0, worst_u = 0.0;
    ASSERT_EQ(flume.x_star[k].size(), river.x_star[k].size());
    for (std::size_t i = 0; i < flume.x_star[k].size(); ++i) {
      worst_x = std::max(worst_x, std::abs(flume.x_star[k][i] - river.x_star[k][i]));
      worst_d = std::max(worst_d, std::abs(flume.d_star[k][i] - river.d_star[k][i]));
      worst_u = std::max(worst_u, std::abs(flume.u_star[k][i] - river.u_star[k][i]));
    }
    std::cout << "record " << k << ": max |d(x/L)| " << worst_x << ", max |d(d/h0)| " << worst_d
              << ", max |d(u/sqrt(g h0))| " << worst_u << "\n";
    EXPECT_LT(worst_x, 1e-8);
    EXPECT_LT(worst_d, 1e-8);
    EXPECT_LT(worst_u, 1e-8);
  }
}

}  // namespace
}  // namespace swesph
