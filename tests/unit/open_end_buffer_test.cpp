// Buffer particles beyond an open end (core/open_end_buffer.hpp; data/DESIGN.md section 3 "Open boundaries";
// Vacondio et al., J. Hydraul. Eng. 138(6) 2012): new buffer particles are spawned one spacing s = V / A_B beyond the
// outermost, the layer covers a kernel support beyond the end, every crossing of the end is booked with its volume;
// and, in a real Simulation, a uniform flow through a channel open at both ends (discharge in, depth out) stays
// uniform, receives the imposed discharge, has no gaps or clumps at the inlet and keeps its particle count.
#include "core/open_end_buffer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/simulation.hpp"
#include "support/scenes.hpp"

namespace swesph {
namespace {

constexpr double kEnd = 1.0;  // x of the right end in the buffer-only tests; the left end is at 0

// n particles of a uniform flow: positions x0 + k dx, depth d (unit width, so A = d), V = d dx, l = ratio dx.
ParticleSet lattice(double x0, double dx, int n, double depth, double velocity, double ratio = 1.0) {
  ParticleSet p;
  p.resize(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    p.position_m[k] = x0 + static_cast<double>(k) * dx;
    p.velocity_m_per_s[k] = velocity;
    p.volume[k] = depth * dx;
    p.wetted_area[k] = depth;
    p.depth_m[k] = depth;
    p.smoothing_length_m[k] = ratio * dx;
    p.smoothing_constant[k] = ratio * dx * depth;
    p.grad_h_omega[k] = 1.0;
  }
  return p;
}

// 20 fluid particles 0.05 m apart filling (0, 1) m, 0.5 m deep: V = 0.025 m^2, l = 0.05 m.
ParticleSet channel_fluid(double velocity = 0.5) { return lattice(0.025, 0.05, 20, 0.5, velocity); }

EndCondition boundary(double depth, double velocity) {
  EndCondition c;
  c.state = {depth, velocity};
  return c;
}

double end_of(EndSide side) { return side == EndSide::Left ? 0.0 : kEnd; }
double outward(EndSide side, double x) { return outward_normal(side) * (x - end_of(side)); }
// The fluid particle nearest the end.
double outermost_fluid(const ParticleSet& fluid, EndSide side) {
  return side == EndSide::Left ? fluid.position_m[0] : fluid.position_m[fluid.position_m.size() - 1];
}

const RectangularSection kUnitWidth(1.0, false);

// A bed that varies across the buffer (a bump 0.1 m high centred on the end), so a wrong bed is visible.
Bathymetry bump_at(EndSide side) {
  BedSpec bed;
  bed.shape = BedShape::ParabolicBump;
  bed.bump_centre_m = end_of(side);
  bed.bump_half_width_m = 1.0;
  bed.bump_height_m = 0.1;
  return Bathymetry(bed);
}

// open_end_buffer.hpp (Vacondio et al. 2012): new inflow buffer particles are spawned one spacing s apart, each of
// volume V = A_B s, A_B the wetted area at the boundary depth, starting one spacing beyond the outermost fluid
// particle, and
// each carries the boundary state: depth d_B, velocity u_B, area A_B, smoothing length ratio V / A_B, Omega = 1,
// the bed Z(x) at its own position. Checked at both ends for boundary depths 0.25, 0.5 and 0.8 m in a unit-width
// channel and 0.4 m in a 2 m rectangular one (A_B = 0.8 m^2), with s = 0.05 m and ratio 1.3. Measured: spacings
// equal s to 8e-17 m; the other fields exact.
TEST(OpenEndBuffer, SpawnsAtSpacingVolumeOverArea) {
  const RectangularSection two_metres(2.0, true);
  struct Case {
    double depth;
    const CrossSection* section;
  };
  const double spacing = 0.05, ratio = 1.3, velocity = 0.37;
  for (EndSide side : {EndSide::Left, EndSide::Right}) {
    const Bathymetry bed = bump_at(side);
    for (const Case& k :
         {Case{0.25, &kUnitWidth}, Case{0.5, &kUnitWidth}, Case{0.8, &kUnitWidth}, Case{0.4, &two_metres}}) {
      const ParticleSet fluid = channel_fluid();
      OpenEndBuffer buffer(side, end_of(side), spacing, ratio);
      buffer.update(boundary(k.depth, -outward(side, end_of(side) + 1.0) * velocity), fluid, *k.section, bed);
      const ParticleSet& b = buffer.particles();
      const double area = k.section->area_m2(k.depth, end_of(side));
      const double volume = area * spacing;
      ASSERT_GE(b.size(), 2u);
      // Ascending positions: the innermost is last at x = 0, first at x = length.
      const Eigen::Index inner = side == EndSide::Left ? b.position_m.size() - 1 : 0;
      EXPECT_NEAR(std::abs(b.position_m[inner] - outermost_fluid(fluid, side)), spacing, 1e-15) << "depth " << k.depth;
      for (Eigen::Index i = 0; i < b.position_m.size(); ++i) {
        if (i > 0) {
          EXPECT_NEAR(b.position_m[i] - b.position_m[i - 1], spacing, 1e-15) << "depth " << k.depth;
        }
        EXPECT_GT(outward(side, b.position_m[i]), 0.0);  // all beyond the end
        EXPECT_DOUBLE_EQ(b.volume[i], volume);
        EXPECT_EQ(b.depth_m[i], k.depth);
        EXPECT_EQ(std::abs(b.velocity_m_per_s[i]), velocity);
        EXPECT_DOUBLE_EQ(b.wetted_area[i], area);
        EXPECT_DOUBLE_EQ(b.smoothing_length_m[i], ratio * volume / area);
        EXPECT_EQ(b.grad_h_omega[i], 1.0);
        EXPECT_EQ(b.bed_elevation_m[i], bed.elevation_m(b.position_m[i]));
        EXPECT_EQ(b.acceleration_m_per_s2[i], 0.0);
      }
    }
  }
}

// open_end_buffer.hpp / DESIGN.md section 3: the layer is at least one kernel support deep, so every fluid particle
// near the end has all its neighbours: the outermost buffer particle lies at least 2 l_max beyond the end, l_max the
// longest smoothing length among the fluid particles near the end and the buffer's own, and less than 2 l_max + 2 s
// (particles beyond are deleted). Cases: fluid and buffer both l = 0.05 m; fluid l = 0.12 m (ratio 2.4) longer than
// the buffer's; a 0.1 m boundary depth giving buffer particles l = s = 0.25 m. On the l = dx lattice, where the cubic
// spline is a partition of unity, the Shepard sum sum_j (V_j/A_j) W(x_i - x_j, l) of the end fluid particle over
// fluid and buffer is then exactly 1 (measured |sum - 1| <= 8e-16; 5/6 from the fluid alone).
TEST(OpenEndBuffer, LayerCoversTwoSmoothingLengths) {
  struct Case {
    double fluid_ratio, boundary_depth;
  };
  const Kernel kernel(KernelType::CubicSpline);
  for (EndSide side : {EndSide::Left, EndSide::Right}) {
    for (const Case& k : {Case{1.0, 0.5}, Case{2.4, 0.5}, Case{1.0, 0.1}}) {
      const ParticleSet fluid = lattice(0.025, 0.05, 20, 0.5, 0.0, k.fluid_ratio);
      OpenEndBuffer buffer(side, end_of(side), 0.025 / k.boundary_depth, 1.0);
      buffer.update(boundary(k.boundary_depth, 0.0), fluid, kUnitWidth, bump_at(side));
      const ParticleSet& b = buffer.particles();
      const double spacing = 0.025 / k.boundary_depth;
      const double longest = std::max(0.05 * k.fluid_ratio, spacing);
      double deepest = 0.0;
      for (Eigen::Index i = 0; i < b.position_m.size(); ++i)
        deepest = std::max(deepest, outward(side, b.position_m[i]));
      EXPECT_GE(deepest, 2.0 * longest) << "fluid ratio " << k.fluid_ratio << ", depth " << k.boundary_depth;
      EXPECT_LT(deepest, 2.0 * longest + 2.0 * spacing) << "fluid ratio " << k.fluid_ratio;
    }
    // The full kernel at the end particle (l = dx = 0.05 m everywhere).
    const ParticleSet fluid = channel_fluid();
    OpenEndBuffer buffer(side, end_of(side), 0.05, 1.0);
    buffer.update(boundary(0.5, 0.0), fluid, kUnitWidth, bump_at(side));
    const double x = outermost_fluid(fluid, side), l = 0.05;
    double shepard = 0.0;
    for (const ParticleSet* set : {&fluid, &buffer.particles()})
      for (Eigen::Index j = 0; j < set->position_m.size(); ++j)
        shepard += set->volume[j] / set->wetted_area[j] * kernel.value(x - set->position_m[j], l);
    EXPECT_NEAR(shepard, 1.0, 1e-12);
  }
}

// open_end_buffer.hpp: a buffer particle that crosses into the channel (x <= 0 at the left end, x <= length at the
// right) becomes fluid and a fluid particle that leaves becomes buffer; each crossing is added to the end's tally
// with its own volume (DESIGN.md section 3: count every volume that crosses each boundary). Here one buffer particle
// (V = 0.025) enters and one fluid particle of a distinct volume (0.0123) leaves in the same exchange, at each end,
// onto tallies that already hold earlier crossings; then an exchange with nothing crossing changes nothing. The
// volume of fluid + buffer is unchanged, and fluid after = fluid before + in - out, to round-off.
TEST(OpenEndBuffer, ExchangeBooksEveryCrossingVolume) {
  for (EndSide side : {EndSide::Left, EndSide::Right}) {
    const double n = outward_normal(side);
    ParticleSet fluid = channel_fluid(-0.5 * n);          // flowing in
    OpenEndBuffer buffer(side, end_of(side), 0.05, 1.0);  // V = 0.5 m * 0.05 m = 0.025 m^2
    buffer.update(boundary(0.5, -0.5 * n), fluid, kUnitWidth, bump_at(side));
    // The fluid particle nearest the end steps outside with a distinct volume.
    const Eigen::Index leaver = side == EndSide::Left ? 0 : fluid.position_m.size() - 1;
    fluid.position_m[leaver] = end_of(side) + n * 0.001;
    fluid.volume[leaver] = 0.0123;
    const double fluid_before = fluid.volume.sum(), total_before = fluid_before + buffer.particles().volume.sum();
    const std::size_t fluid_count = fluid.size(), buffer_count = buffer.particles().size();

    buffer.drift(0.06);  // 0.03 m inwards: the innermost buffer particle (0.025 m outside) enters, the next does not
    EndCrossings crossings{1.0, 2.0, 3, 4};
    buffer.exchange(fluid, crossings);
    EXPECT_DOUBLE_EQ(crossings.inflow_volume, 1.0 + 0.025);
    EXPECT_DOUBLE_EQ(crossings.outflow_volume, 2.0 + 0.0123);
    EXPECT_EQ(crossings.particles_in, 3 + 1);
    EXPECT_EQ(crossings.particles_out, 4 + 1);
    EXPECT_EQ(fluid.size(), fluid_count);  // one in, one out
    EXPECT_EQ(buffer.particles().size(), buffer_count);
    EXPECT_NEAR(fluid.volume.sum(), fluid_before + 0.025 - 0.0123, 1e-15);
    EXPECT_NEAR(fluid.volume.sum() + buffer.particles().volume.sum(), total_before, 1e-15);
    // The entered particle is appended last, inside, with its buffer state; the leaver is in the buffer.
    const Eigen::Index last = fluid.position_m.size() - 1;
    EXPECT_NEAR(outward(side, fluid.position_m[last]), -0.005, 1e-15);
    EXPECT_EQ(fluid.volume[last], 0.025);
    EXPECT_EQ(fluid.velocity_m_per_s[last], -0.5 * n);
    for (Eigen::Index i = 0; i < fluid.position_m.size(); ++i) EXPECT_LE(outward(side, fluid.position_m[i]), 0.0);
    const ParticleSet& b = buffer.particles();
    EXPECT_EQ(std::count(b.volume.begin(), b.volume.end(), 0.0123), 1);
    for (Eigen::Index i = 0; i < b.position_m.size(); ++i) EXPECT_GT(outward(side, b.position_m[i]), 0.0);
    EXPECT_TRUE(std::is_sorted(b.position_m.begin(), b.position_m.end()));

    const EndCrossings booked = crossings;
    buffer.exchange(fluid, crossings);  // nothing crosses
    EXPECT_EQ(crossings.inflow_volume, booked.inflow_volume);
    EXPECT_EQ(crossings.outflow_volume, booked.outflow_volume);
    EXPECT_EQ(crossings.particles_in, booked.particles_in);
    EXPECT_EQ(crossings.particles_out, booked.particles_out);
  }
}

// open_end_buffer.hpp: "an inflow delivers V u_B / s = A_B u_B, the imposed discharge, without gaps or clumps". The
// kinematics alone, at both ends and both ways: fluid and buffer move at the boundary velocity (0.5 m/s in or out,
// 100 steps of 0.013 s, 0.65 m), and each step drifts, exchanges and updates as the Simulation does. Fluid and
// buffer together must stay one lattice of spacing s = 0.05 m (measured: max |gap - s| = 5e-16 m), the layer keep
// its depth, and exactly 13 particles (0.325 m^2 = A_B u_B t) cross, in or out.
TEST(OpenEndBuffer, UniformDriftKeepsOneLattice) {
  const double dt = 0.013, spacing = 0.05;
  for (EndSide side : {EndSide::Left, EndSide::Right}) {
    for (double inwards : {1.0, -1.0}) {
      const double u = -outward_normal(side) * inwards * 0.5;
      ParticleSet fluid = channel_fluid(u);
      OpenEndBuffer buffer(side, end_of(side), spacing, 1.0);
      const Bathymetry bed = bump_at(side);
      buffer.update(boundary(0.5, u), fluid, kUnitWidth, bed);
      EndCrossings crossings;
      double worst_gap = 0.0;
      for (int step = 0; step < 100; ++step) {
        fluid.position_m += dt * u;
        buffer.drift(dt);
        buffer.exchange(fluid, crossings);
        fluid.sort_by_position();
        buffer.update(boundary(0.5, u), fluid, kUnitWidth, bed);
        std::vector<double> x(fluid.position_m.begin(), fluid.position_m.end());
        x.insert(x.end(), buffer.particles().position_m.begin(), buffer.particles().position_m.end());
        std::sort(x.begin(), x.end());
        for (std::size_t i = 1; i < x.size(); ++i) worst_gap = std::max(worst_gap, std::abs(x[i] - x[i - 1] - spacing));
        double deepest = 0.0;
        for (double xb : buffer.particles().position_m) deepest = std::max(deepest, outward(side, xb));
        EXPECT_GE(deepest, 2.0 * spacing) << "step " << step;
        EXPECT_LT(deepest, 4.0 * spacing) << "step " << step;
      }
      EXPECT_LT(worst_gap, 1e-12) << "inwards " << inwards;
      if (inwards > 0) {
        EXPECT_EQ(crossings.particles_in, 13);
        EXPECT_EQ(crossings.particles_out, 0);
        EXPECT_NEAR(crossings.inflow_volume, 13 * 0.025, 1e-14);
      } else {
        EXPECT_EQ(crossings.particles_in, 0);
        EXPECT_EQ(crossings.particles_out, 13);
        EXPECT_NEAR(crossings.outflow_volume, 13 * 0.025, 1e-14);
      }
    }
  }
}

// --- Simulation level: a flat, frictionless, unit-width channel 10 m long with 200 particles in a uniform flow,
// 0.5 m deep at 0.5 m/s (Froude 0.23), discharge 0.25 m^2/s imposed at x = 0 and depth 0.5 m at x = 10 m, Monaghan
// viscosity alpha 1. The cubic spline at l = dx (smoothing ratio 1) is a partition of unity on the equal-volume
// lattice and the buffers continue that lattice, so the uniform flow is an exact discrete equilibrium: it must hold
// to round-off, far inside the engineering bounds (0.5 % depth, 1 % velocity, 20 % spacing) one would otherwise ask.

Scene open_channel(double inflow_m2_per_s = 0.25) {
  Scene s = testing::base_scene("test_open_channel", 10.0, 200, 20.0);
  s.channel.left = s.channel.right = BoundaryType::Open;
  s.channel.left_end.flow = ImposedFlow::Discharge;
  s.channel.left_end.flow_value = TimeSeries::constant(inflow_m2_per_s);
  s.channel.right_end.depth_m = TimeSeries::constant(0.5);
  s.initial.type = InitialStateType::UniformDepthFlow;
  s.initial.depth_m = 0.5;
  s.initial.discharge_m3_per_s = 0.25;
  s.particles.smoothing_ratio = 1.0;
  s.particles.kernel = KernelType::CubicSpline;
  s.viscosity = ViscositySpec{1.0, 0.0};
  return s;
}

// The volume delivered through x = 0 so far, free of the one-particle quantisation of the ledger: the booked inflow
// plus the fraction of the next buffer particle's spacing already travelled (1 + x/s for the innermost buffer
// particle at x in (-s, 0]). Exactly V u_B t / s when the buffer moves uniformly.
double delivered_volume(const Simulation& sim) {
  const ParticleSet& b = sim.buffer(EndSide::Left)->particles();
  const Eigen::Index inner = b.position_m.size() - 1;
  const double spacing = b.volume[inner] / b.wetted_area[inner];
  return sim.ledger().left.inflow_volume + b.volume[inner] * (1.0 + b.position_m[inner] / spacing);
}

// Largest |x_{i+1} - x_i - s_i| / s_i over consecutive fluid particles in [0, 2 m], s_i the mean of their V/A.
double inlet_spacing_deviation(const ParticleSet& p) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i + 1 < p.position_m.size() && p.position_m[i] < 2.0; ++i) {
    const double expected = 0.5 * (p.volume[i] / p.wetted_area[i] + p.volume[i + 1] / p.wetted_area[i + 1]);
    worst = std::max(worst, std::abs(p.position_m[i + 1] - p.position_m[i] - expected) / expected);
  }
  return worst;
}

// The uniform flow stays uniform: at every step of 20 s (about 1800 steps; each particle crosses half the channel,
// 200 are exchanged at each end) every fluid particle keeps depth 0.5 m and velocity 0.5 m/s, and both ends stay
// subcritical, unlimited, at the uniform state. Measured: max relative deviation 2.3e-12 (depth), 1.1e-11
// (velocity); tolerance 1e-9 (0.5 % and 1 % would be the engineering bounds).
TEST(OpenChannel, UniformFlowStaysUniform) {
  Simulation sim(open_channel());
  double depth_error = 0.0, velocity_error = 0.0;
  sim.advance_to(20.0, [&](const Simulation& s) {
    depth_error = std::max(depth_error, (s.particles().depth_m / 0.5 - 1.0).abs().maxCoeff());
    velocity_error = std::max(velocity_error, (s.particles().velocity_m_per_s / 0.5 - 1.0).abs().maxCoeff());
  });
  EXPECT_LT(depth_error, 1e-9);
  EXPECT_LT(velocity_error, 1e-9);
  EXPECT_GT(sim.stats().steps, 1000);
  for (EndSide side : {EndSide::Left, EndSide::Right}) {
    const EndCondition& c = sim.buffer(side)->condition();
    EXPECT_EQ(c.regime, side == EndSide::Left ? EndRegime::SubcriticalInflow : EndRegime::SubcriticalOutflow);
    EXPECT_FALSE(c.critical_limited);
    EXPECT_NEAR(c.state.depth_m, 0.5, 1e-9);
    EXPECT_NEAR(c.state.velocity_m_per_s, 0.5, 1e-9);
  }
}

// DESIGN.md section 3 (a public code lost up to 2 % of its inflow volume): the inlet delivers the imposed discharge
// and the ledger closes. Over 20 s the booked inflow is 200 particles of 0.025 m^2 = q t: |inflow / t - q| / q
// measured 1e-12 (tolerance 1e-3; at t = 20 s the buffer is back at its starting phase, in between the ledger runs
// up to one particle, 0.025 m^2, behind q t, so this check is only this sharp at whole particle counts); the
// phase-free delivered volume (delivered_volume) equals q t at every step after 1 s, measured 1.4e-13 relative
// (tolerance 1e-9); the ledger |current + outflow - initial - inflow| measured <= 1.1e-16 (initial + inflow) at
// every step (tolerance 1e-12).
TEST(OpenChannel, InflowDeliversTheImposedDischarge) {
  const double q = 0.25;
  Simulation sim(open_channel(q));
  const double delivered_at_start = delivered_volume(sim);
  double worst_delivery = 0.0, worst_imbalance = 0.0;
  sim.advance_to(20.0, [&](const Simulation& s) {
    worst_imbalance = std::max(worst_imbalance, std::abs(s.ledger().relative_imbalance()));
    if (s.time_s() >= 1.0)
      worst_delivery =
          std::max(worst_delivery, std::abs((delivered_volume(s) - delivered_at_start) / s.time_s() - q) / q);
  });
  const VolumeLedger& ledger = sim.ledger();
  EXPECT_NEAR(ledger.inflow() / sim.time_s(), q, 1e-3 * q) << "inflow " << ledger.inflow();
  EXPECT_EQ(ledger.right.inflow_volume, 0.0);
  EXPECT_EQ(ledger.left.outflow_volume, 0.0);
  EXPECT_LT(worst_delivery, 1e-9);
  EXPECT_LE(std::abs(ledger.current + ledger.outflow() - ledger.initial - ledger.inflow()),
            1e-12 * (ledger.initial + ledger.inflow()));
  EXPECT_LT(worst_imbalance, 1e-12);
}

// Not an equilibrium: 0.3 m^2/s imposed into the 0.25 m^2/s flow. A surge (0.518 m, 0.579 m/s at the inlet) runs
// down, the 0.5 m tailwater reflects it, and waves keep crossing for the 20 s. The phase-free delivered volume over
// 20 s must still match q t: measured 4.3e-4 q (a lag, not a drift: the buffer layer keeps the spacing it was
// spawned with while the boundary depth moves, 1.6e-3 q at worst after 5 s); tolerance 2e-3 q. The ledger closes
// (measured 6.7e-16; tolerance 1e-12), and the spacing at the inlet follows V/A through the transient (measured
// max deviation 3.9e-3 over every step; tolerance 2 %).
TEST(OpenChannel, InflowDeliversARaisedDischarge) {
  const double q = 0.3;
  Simulation sim(open_channel(q));
  const double delivered_at_start = delivered_volume(sim);
  double worst_imbalance = 0.0, worst_spacing = 0.0;
  sim.advance_to(20.0, [&](const Simulation& s) {
    worst_imbalance = std::max(worst_imbalance, std::abs(s.ledger().relative_imbalance()));
    worst_spacing = std::max(worst_spacing, inlet_spacing_deviation(s.particles()));
  });
  EXPECT_NEAR((delivered_volume(sim) - delivered_at_start) / sim.time_s(), q, 2e-3 * q);
  EXPECT_GT(sim.ledger().right.particles_out, 200);  // the surge left through the outlet
  EXPECT_LT(worst_imbalance, 1e-12);
  EXPECT_LT(worst_spacing, 0.02);
}

// DESIGN.md section 3 (public codes report clumping at inlets): after 20 s the gaps between consecutive fluid
// particles within 2 m of the inlet equal V/A. Measured max relative deviation 3.3e-13 at 20 s (tolerance 1e-9; a
// gap or clump would be of order 1, far above the 20 % the issue allows), and the same at every step of the run.
TEST(OpenChannel, NoGapsOrClumpsAtTheInlet) {
  Simulation sim(open_channel());
  double worst = 0.0;
  sim.advance_to(20.0, [&](const Simulation& s) { worst = std::max(worst, inlet_spacing_deviation(s.particles())); });
  EXPECT_LT(inlet_spacing_deviation(sim.particles()), 1e-9);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(sim.particles().position_m[0], 0.05 + 1e-9);  // the inlet itself is filled
  EXPECT_GE(sim.particles().position_m[0], 0.0);
}

// In the uniform flow what enters equals what leaves: 0.5 m/s for 20 s moves 200 spacings of 0.05 m, and the channel
// (10 m = 200 spacings) has the inlet and outlet lattices in phase, so particles enter and leave in the same step.
// Measured: 200 particles at every step, 200 in and 200 out; tolerance one particle either way.
TEST(OpenChannel, ParticleCountIsSteadyInUniformFlow) {
  Simulation sim(open_channel());
  long long fewest = 200, most = 200;
  sim.advance_to(20.0, [&](const Simulation& s) {
    fewest = std::min(fewest, static_cast<long long>(s.particles().size()));
    most = std::max(most, static_cast<long long>(s.particles().size()));
  });
  EXPECT_GE(fewest, 199);
  EXPECT_LE(most, 201);
  EXPECT_NEAR(static_cast<double>(sim.ledger().left.particles_in), 200.0, 1.0);
  EXPECT_NEAR(static_cast<double>(sim.ledger().right.particles_out), 200.0, 1.0);
  EXPECT_EQ(sim.ledger().left.particles_out, 0);
  EXPECT_EQ(sim.ledger().right.particles_in, 0);
  EXPECT_EQ(static_cast<long long>(sim.particles().size()),
            200 + sim.ledger().left.particles_in - sim.ledger().right.particles_out);
}

}  // namespace
}  // namespace swesph
