// What an open end imposes, by the flow regime, through the Riemann invariants R = u +/- 2c, c = sqrt(g d)
// (data/DESIGN.md section 3 "Open boundaries"; Vacondio et al., J. Hydraul. Eng. 138(6) 2012). The end's outward
// normal n is -1 at x = 0 and +1 at x = length; the characteristic leaving through the end carries
// R_out = u + 2 n c from the interior, the one entering carries R_in = u - 2 n c. g = 9.81 m/s^2 throughout.
#include "physics/open_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swesph {
namespace {

constexpr double g = 9.81;
constexpr double kUnitWidth = 1.0;
constexpr double kMinimumDepth = 1e-3;

double celerity(const EndState& s) { return std::sqrt(g * s.depth_m); }

OpenEndSpec imposing_velocity(double u) {
  OpenEndSpec spec;
  spec.flow = ImposedFlow::Velocity;
  spec.flow_value = TimeSeries::constant(u);
  return spec;
}

OpenEndSpec imposing_discharge(double q) {
  OpenEndSpec spec;
  spec.flow = ImposedFlow::Discharge;
  spec.flow_value = TimeSeries::constant(q);
  return spec;
}

OpenEndSpec imposing_depth(double d) {
  OpenEndSpec spec;
  spec.depth_m = TimeSeries::constant(d);
  return spec;
}

EndCondition condition(const OpenEndSpec& spec, EndSide side, const EndState& interior, double incoming = 0.0,
                       double time_s = 0.0, double width_m = kUnitWidth) {
  return open_end_condition(spec, side, interior, interior, incoming, time_s, width_m, g, kMinimumDepth);
}

// A subcritical interior: 0.5 m deep at 0.5 m/s (Froude 0.23).
const EndState kInterior{0.5, 0.5};

// DESIGN.md section 3, subcritical inflow with a velocity imposed at the upstream end (x = 0, flow in +x): the
// outgoing invariant u - 2c is carried out of the domain, so u_B - 2 c_B = u_I - 2 c_I, i.e.
//   d_B = [sqrt(d_I) + (u_B - u_I)/(2 sqrt g)]^2.
// A faster imposed inflow than the interior's must deepen the end (u_B > u_I -> d_B > d_I) and a slower one
// shallow it; the other sign (public codes disagree) would do the opposite. Measured: relative error <= 2e-16.
TEST(OpenBoundary, SubcriticalInflowVelocityTakesDepthFromOutgoingInvariant) {
  for (double u_b : {0.2, 0.5, 0.8, 1.2}) {
    const EndCondition c = condition(imposing_velocity(u_b), EndSide::Left, kInterior);
    const double expected =
        std::pow(std::sqrt(kInterior.depth_m) + (u_b - kInterior.velocity_m_per_s) / (2.0 * std::sqrt(g)), 2);
    EXPECT_EQ(c.state.velocity_m_per_s, u_b);  // imposed exactly
    EXPECT_NEAR(c.state.depth_m, expected, 1e-14 * expected) << "u_B = " << u_b;
    EXPECT_EQ(c.regime, EndRegime::SubcriticalInflow);
    EXPECT_FALSE(c.critical_limited);
    if (u_b > kInterior.velocity_m_per_s) {
      EXPECT_GT(c.state.depth_m, kInterior.depth_m);
    } else if (u_b < kInterior.velocity_m_per_s) {
      EXPECT_LT(c.state.depth_m, kInterior.depth_m);
    }
  }
}

// DESIGN.md section 3 / Vacondio et al. 2012, subcritical inflow with a discharge q (per unit width) at x = 0: the
// depth comes from the outgoing invariant, u_B - 2 c_B = u_I - 2 c_I, with u_B d_B = q. For a rectangular section of
// width B the discharge per unit width is Q / B: Q = 0.8 m^3/s over B = 2 m gives the state of q = 0.4 m^2/s.
// Measured: invariant residual 3.1e-15 m/s, q residual 2.8e-17 m^2/s (the root is bisected to 1e-15 relative).
TEST(OpenBoundary, SubcriticalInflowDischargeConservesOutgoingInvariant) {
  const double outgoing = kInterior.velocity_m_per_s - 2.0 * celerity(kInterior);
  for (double q : {0.1, 0.25, 0.4, 0.6}) {
    const EndCondition c = condition(imposing_discharge(q), EndSide::Left, kInterior);
    EXPECT_NEAR(c.state.velocity_m_per_s - 2.0 * celerity(c.state), outgoing, 1e-13) << "q = " << q;
    EXPECT_NEAR(c.state.velocity_m_per_s * c.state.depth_m, q, 1e-14) << "q = " << q;
    EXPECT_EQ(c.regime, EndRegime::SubcriticalInflow);
    EXPECT_FALSE(c.critical_limited);
    EXPECT_LT(c.state.velocity_m_per_s, celerity(c.state));  // the subcritical root
  }
  const EndCondition unit = condition(imposing_discharge(0.4), EndSide::Left, kInterior);
  const EndCondition wide = condition(imposing_discharge(0.8), EndSide::Left, kInterior, 0.0, 0.0, 2.0);
  EXPECT_NEAR(wide.state.depth_m, unit.state.depth_m, 1e-14);
  EXPECT_NEAR(wide.state.velocity_m_per_s, unit.state.velocity_m_per_s, 1e-14);
}

// DESIGN.md section 3, subcritical outflow with a depth d_B imposed at the downstream end (x = length): the outgoing
// invariant u + 2c gives u_B = u_I + 2 sqrt(g) (sqrt(d_I) - sqrt(d_B)); the depth is imposed exactly.
// Measured: velocity error <= 2e-16 m/s.
TEST(OpenBoundary, SubcriticalOutflowDepthTakesVelocityFromOutgoingInvariant) {
  for (double d_b : {0.4, 0.45, 0.5, 0.55}) {
    const EndCondition c = condition(imposing_depth(d_b), EndSide::Right, kInterior);
    const double expected =
        kInterior.velocity_m_per_s + 2.0 * std::sqrt(g) * (std::sqrt(kInterior.depth_m) - std::sqrt(d_b));
    EXPECT_EQ(c.state.depth_m, d_b);
    EXPECT_NEAR(c.state.velocity_m_per_s, expected, 1e-14) << "d_B = " << d_b;
    EXPECT_EQ(c.regime, EndRegime::SubcriticalOutflow);
    EXPECT_FALSE(c.critical_limited);
  }
}

// DESIGN.md section 3: at a supercritical inflow both characteristics enter, so depth and velocity are both imposed,
// whatever the (subcritical) interior: 0.1 m at 5 m/s (Froude 5.0) given as a discharge 0.5 m^2/s, or as a velocity,
// at x = 0; and mirrored, -5 m/s at x = length.
TEST(OpenBoundary, SupercriticalInflowImposesBoth) {
  OpenEndSpec by_discharge = imposing_discharge(0.5);
  by_discharge.depth_m = TimeSeries::constant(0.1);
  OpenEndSpec by_velocity = imposing_velocity(5.0);
  by_velocity.depth_m = TimeSeries::constant(0.1);
  for (const OpenEndSpec& spec : {by_discharge, by_velocity}) {
    const EndCondition c = condition(spec, EndSide::Left, kInterior);
    EXPECT_DOUBLE_EQ(c.state.depth_m, 0.1);
    EXPECT_DOUBLE_EQ(c.state.velocity_m_per_s, 5.0);
    EXPECT_EQ(c.regime, EndRegime::SupercriticalInflow);
    EXPECT_FALSE(c.critical_limited);
  }
  OpenEndSpec right = imposing_discharge(-0.5);
  right.depth_m = TimeSeries::constant(0.1);
  const EndCondition c = condition(right, EndSide::Right, {0.5, -0.5});
  EXPECT_DOUBLE_EQ(c.state.depth_m, 0.1);
  EXPECT_DOUBLE_EQ(c.state.velocity_m_per_s, -5.0);
  EXPECT_EQ(c.regime, EndRegime::SupercriticalInflow);
}

// DESIGN.md section 3: at a supercritical outflow every characteristic leaves, so nothing is imposed and the end
// takes the interior state, even when the case gives a tailwater depth (and a discharge) too low to drown it:
// 0.1 m at 3 m/s (Froude 3.0, q = 0.3 m2/s, momentum function q^2/(g d) + d^2/2 = 0.0967 m2) against a 0.15 m
// tailwater (0.0724 m2), leaving at x = length, and mirrored at x = 0.
TEST(OpenBoundary, SupercriticalOutflowImposesNothing) {
  const EndState fast{0.1, 3.0};
  OpenEndSpec depth_and_flow = imposing_discharge(0.2);
  depth_and_flow.depth_m = TimeSeries::constant(0.15);
  for (const OpenEndSpec& spec : {imposing_depth(0.15), depth_and_flow, OpenEndSpec{}}) {
    const EndCondition c = condition(spec, EndSide::Right, fast, 1.234);
    EXPECT_EQ(c.state.depth_m, fast.depth_m);
    EXPECT_EQ(c.state.velocity_m_per_s, fast.velocity_m_per_s);
    EXPECT_EQ(c.regime, EndRegime::SupercriticalOutflow);
    EXPECT_FALSE(c.critical_limited);
  }
  const EndCondition left = condition(imposing_depth(0.15), EndSide::Left, {0.1, -3.0});
  EXPECT_EQ(left.state.depth_m, 0.1);
  EXPECT_EQ(left.state.velocity_m_per_s, -3.0);
  EXPECT_EQ(left.regime, EndRegime::SupercriticalOutflow);
}

// A jump standing at the end itself: the near probe sits in it (0.3 m at 1 m/s, subcritical) while the stream four
// supports in is supercritical (0.1 m at 3 m/s, momentum function q^2/(g d) + d^2/2 = 0.0967 m2). A 0.15 m tailwater
// (0.0724 m2) cannot hold it: the end passes the stream on, imposing nothing; a 0.5 m one (0.1433 m2) holds its
// depth (open_boundary.hpp).
TEST(OpenBoundary, JumpStuckAtTheEndIsSweptOutUnlessTheTailwaterHoldsIt) {
  const EndState in_the_jump{0.3, 1.0}, stream{0.1, 3.0};
  const EndCondition swept = open_end_condition(imposing_depth(0.15), EndSide::Right, in_the_jump, stream, 0.0, 0.0,
                                                kUnitWidth, g, kMinimumDepth);
  EXPECT_EQ(swept.regime, EndRegime::SupercriticalOutflow);
  EXPECT_EQ(swept.state.depth_m, stream.depth_m);
  EXPECT_EQ(swept.state.velocity_m_per_s, stream.velocity_m_per_s);
  const EndCondition held = open_end_condition(imposing_depth(0.5), EndSide::Right, in_the_jump, stream, 0.0, 0.0,
                                               kUnitWidth, g, kMinimumDepth);
  EXPECT_EQ(held.regime, EndRegime::SubcriticalOutflow);
  EXPECT_EQ(held.state.depth_m, 0.5);
}

// A tailwater whose momentum function at the stream's discharge exceeds the stream's drowns a supercritical
// outflow: a jump forms at the end and runs in, so the end holds the tailwater depth with the stream's discharge,
// u_B = q_I / d_B (mass across the jump; open_boundary.hpp). 0.1 m at 3 m/s (M = 0.0967 m2) against 0.5 m
// (M = 0.1433 m2), at either end.
TEST(OpenBoundary, HighTailwaterDrownsASupercriticalOutflow) {
  const EndCondition right = condition(imposing_depth(0.5), EndSide::Right, {0.1, 3.0});
  EXPECT_DOUBLE_EQ(right.state.depth_m, 0.5);
  EXPECT_NEAR(right.state.velocity_m_per_s, 0.3 / 0.5, 1e-15);
  EXPECT_EQ(right.regime, EndRegime::SubcriticalOutflow);
  const EndCondition left = condition(imposing_depth(0.5), EndSide::Left, {0.1, -3.0});
  EXPECT_DOUBLE_EQ(left.state.depth_m, 0.5);
  EXPECT_NEAR(left.state.velocity_m_per_s, -0.3 / 0.5, 1e-15);
}

// DESIGN.md section 3 / open_boundary.hpp: an end that imposes nothing is non-reflecting: the incoming invariant
// R_in = u - 2 n c keeps its t = 0 value and the outgoing R_out = u + 2 n c comes from the interior; together
//   u_B = (R_out + R_in)/2,  c_B = n (R_out - R_in)/4.
// With the interior still at its initial state the end is that state; with a wave arriving (0.55 m, 0.6 m/s into an
// initial 0.5 m, 0.5 m/s) both invariants hold. Measured: residuals 0 (exact in these cases).
TEST(OpenBoundary, FreeEndIsNonReflecting) {
  const EndState arriving{0.55, 0.6};
  for (EndSide side : {EndSide::Left, EndSide::Right}) {
    const double n = outward_normal(side);
    const double incoming = riemann_invariant(kInterior, -n, g);  // at t = 0
    const EndCondition at_rest = condition(OpenEndSpec{}, side, kInterior, incoming);
    EXPECT_NEAR(at_rest.state.depth_m, kInterior.depth_m, 1e-14);
    EXPECT_NEAR(at_rest.state.velocity_m_per_s, kInterior.velocity_m_per_s, 1e-14);
    EXPECT_FALSE(at_rest.critical_limited);

    const EndCondition c = condition(OpenEndSpec{}, side, arriving, incoming);
    EXPECT_NEAR(riemann_invariant(c.state, -n, g), incoming, 1e-14) << "incoming, n = " << n;
    EXPECT_NEAR(riemann_invariant(c.state, n, g), riemann_invariant(arriving, n, g), 1e-14) << "outgoing, n = " << n;
    EXPECT_FALSE(c.critical_limited);
  }
  EXPECT_EQ(
      condition(OpenEndSpec{}, EndSide::Right, arriving, kInterior.velocity_m_per_s - 2 * celerity(kInterior)).regime,
      EndRegime::SubcriticalOutflow);
  EXPECT_EQ(
      condition(OpenEndSpec{}, EndSide::Left, arriving, kInterior.velocity_m_per_s + 2 * celerity(kInterior)).regime,
      EndRegime::SubcriticalInflow);
}

// DESIGN.md section 3: the regime is decided from the flow at each moment, not fixed by the case. The same spec (a
// 0.5 m tailwater at x = length) under an interior 0.5 m deep speeding up from 0.2 m/s to 2 c_I = 4.43 m/s and
// back: subcritical outflow with the depth imposed (u_B = u_I, since d_B = d_I) while u_I < c_I = 2.215 m/s,
// supercritical outflow with the interior state beyond.
TEST(OpenBoundary, RegimeFollowsTheInterior) {
  const OpenEndSpec tailwater = imposing_depth(0.5);
  const double c_i = std::sqrt(g * 0.5);
  std::vector<double> speeds;
  for (int k = 0; k <= 40; ++k) speeds.push_back(0.2 + (2.0 * c_i - 0.2) * k / 40.0);
  for (int k = 40; k >= 0; --k) speeds.push_back(0.2 + (2.0 * c_i - 0.2) * k / 40.0 + 0.01);
  int switches = 0;
  EndRegime previous = EndRegime::SubcriticalOutflow;
  for (double u : speeds) {
    const EndState interior{0.5, u};
    const EndCondition c = condition(tailwater, EndSide::Right, interior);
    if (u < c_i) {
      EXPECT_EQ(c.regime, EndRegime::SubcriticalOutflow) << "u_I = " << u;
      EXPECT_EQ(c.state.depth_m, 0.5);
      EXPECT_NEAR(c.state.velocity_m_per_s, u, 1e-14);
    } else {
      EXPECT_EQ(c.regime, EndRegime::SupercriticalOutflow) << "u_I = " << u;
      EXPECT_EQ(c.state.depth_m, interior.depth_m);
      EXPECT_EQ(c.state.velocity_m_per_s, u);
    }
    if (c.regime != previous) ++switches;
    previous = c.regime;
  }
  EXPECT_EQ(switches, 2);  // up through critical, and back down
}

// open_boundary.hpp (DESIGN.md section 3): an end cannot pull the flow through critical. At x = length the
// subcritical solution for a depth d_B is u_B = R_out - 2 c_B, subcritical only while c_B >= R_out / 3, i.e.
// d_B >= d_crit = R_out^2 / (9 g) (0.2752 m for the 0.5 m, 0.5 m/s interior). A tailwater below that is replaced
// by the critical state on the outgoing invariant, u_B = c_B = R_out / 3, flagged critical_limited; one just above
// is imposed as given. Measured: residuals <= 5.6e-17.
TEST(OpenBoundary, TooLowTailwaterIsLimitedToCritical) {
  const double outgoing = riemann_invariant(kInterior, 1.0, g);
  const double critical_depth = outgoing * outgoing / (9.0 * g);
  for (double d_b : {0.01, 0.1, 0.2, 0.99 * critical_depth}) {
    const EndCondition c = condition(imposing_depth(d_b), EndSide::Right, kInterior);
    EXPECT_TRUE(c.critical_limited) << "d_B = " << d_b;
    EXPECT_NEAR(c.state.depth_m, critical_depth, 1e-14) << "d_B = " << d_b;
    EXPECT_NEAR(c.state.velocity_m_per_s, celerity(c.state), 1e-14);   // critical
    EXPECT_NEAR(riemann_invariant(c.state, 1.0, g), outgoing, 1e-14);  // on R_out
    EXPECT_EQ(c.regime, EndRegime::SubcriticalOutflow);
  }
  const EndCondition above = condition(imposing_depth(1.01 * critical_depth), EndSide::Right, kInterior);
  EXPECT_FALSE(above.critical_limited);
  EXPECT_EQ(above.state.depth_m, 1.01 * critical_depth);
  EXPECT_LT(above.state.velocity_m_per_s, celerity(above.state));
}

// open_boundary.cpp with_discharge: at x = 0 the subcritical root of u_B - 2 c_B = R_out with u_B d_B = q exists only
// while R_out <= -c_crit, c_crit = (q g)^(1/3) (u - 2c falls from -c_crit at critical depth). q = 8 m^2/s into the
// 0.5 m, 0.5 m/s interior (R_out = -3.93 m/s, c_crit = 4.28 m/s) has none: the end gives a critical inflow, flagged
// critical_limited, and counts as subcritical. q = 2 m^2/s (c_crit = 2.70 m/s) is carried subcritically. The
// discharge is kept: it enters at its own critical depth (q^2/g)^(1/3) (open_boundary.hpp), so u_B - 2 c_B =
// -c_crit, not R_out. Measured: d_B = 1.8686 m, u_B = c_B = 4.2814 m/s to 9e-16, u_B d_B = 8 exactly.
TEST(OpenBoundary, TooLargeDischargeIsLimitedToCritical) {
  const EndCondition c = condition(imposing_discharge(8.0), EndSide::Left, kInterior);
  EXPECT_TRUE(c.critical_limited);
  EXPECT_NEAR(c.state.velocity_m_per_s, celerity(c.state), 1e-12);
  EXPECT_GT(c.state.velocity_m_per_s, 0.0);
  EXPECT_EQ(c.regime, EndRegime::SubcriticalInflow);
  const EndCondition carried = condition(imposing_discharge(2.0), EndSide::Left, kInterior);
  EXPECT_FALSE(carried.critical_limited);
  EXPECT_LT(carried.state.velocity_m_per_s, celerity(carried.state));
}

// open_boundary.hpp: "an end cannot pull the flow through critical". At x = 0 an imposed velocity takes
// c_B = c_I + (u_B - u_I)/2 from u_B - 2 c_B = R_out; for u_B = 5 m/s into the 0.5 m, 0.5 m/s interior that is
// c_B = 4.46 m/s < u_B, supercritical, so the end takes the critical inflow on R_out instead: u_B = c_B = -R_out =
// 2 c_I - u_I = 3.929 m/s, flagged. Measured: residuals 0.
TEST(OpenBoundary, TooFastImposedVelocityIsLimitedToCritical) {
  const double outgoing = riemann_invariant(kInterior, -1.0, g);
  const EndCondition c = condition(imposing_velocity(5.0), EndSide::Left, kInterior);
  EXPECT_TRUE(c.critical_limited);
  EXPECT_NEAR(c.state.velocity_m_per_s, -outgoing, 1e-14);
  EXPECT_NEAR(celerity(c.state), -outgoing, 1e-14);
  EXPECT_NEAR(riemann_invariant(c.state, -1.0, g), outgoing, 1e-14);
  EXPECT_EQ(c.regime, EndRegime::SubcriticalInflow);
}

// open_boundary.hpp: "a supercritical inflow that imposes only one quantity takes the other from the interior".
// With the interior already flowing in supercritically at x = 0 (0.1 m at 3 m/s, Froude 3.0): a discharge
// 0.5 m^2/s keeps the interior depth and gives u_B = q / d_I = 5 m/s; a velocity 4 m/s keeps the depth; a depth
// 0.2 m keeps the interior velocity.
TEST(OpenBoundary, SupercriticalInflowWithOneQuantityTakesTheOtherFromInside) {
  const EndState fast{0.1, 3.0};
  const EndCondition by_discharge = condition(imposing_discharge(0.5), EndSide::Left, fast);
  EXPECT_EQ(by_discharge.regime, EndRegime::SupercriticalInflow);
  EXPECT_EQ(by_discharge.state.depth_m, 0.1);
  EXPECT_DOUBLE_EQ(by_discharge.state.velocity_m_per_s, 5.0);
  const EndCondition by_velocity = condition(imposing_velocity(4.0), EndSide::Left, fast);
  EXPECT_EQ(by_velocity.regime, EndRegime::SupercriticalInflow);
  EXPECT_EQ(by_velocity.state.depth_m, 0.1);
  EXPECT_EQ(by_velocity.state.velocity_m_per_s, 4.0);
  const EndCondition by_depth = condition(imposing_depth(0.2), EndSide::Left, fast);
  EXPECT_EQ(by_depth.regime, EndRegime::SupercriticalInflow);
  EXPECT_EQ(by_depth.state.depth_m, 0.2);
  EXPECT_EQ(by_depth.state.velocity_m_per_s, 3.0);
}

// A time-varying boundary value is read at the current time (scene/time_series.hpp: linear between samples, held
// beyond): a discharge hydrograph 0.2 -> 0.6 m^2/s over 0..100 s at x = 0 delivers u_B d_B = 0.2, 0.3, 0.5 and 0.6
// at t = 0, 25, 75 and 200 s; a stage record 0.5 -> 0.4 m over 0..10 s at x = length imposes 0.45 m at 5 s.
TEST(OpenBoundary, HydrographValuesFollowTime) {
  OpenEndSpec hydrograph;
  hydrograph.flow = ImposedFlow::Discharge;
  hydrograph.flow_value = TimeSeries({0.0, 100.0}, {0.2, 0.6});
  for (auto [t, q] : {std::pair{0.0, 0.2}, {25.0, 0.3}, {75.0, 0.5}, {200.0, 0.6}}) {
    const EndCondition c = condition(hydrograph, EndSide::Left, kInterior, 0.0, t);
    EXPECT_NEAR(c.state.velocity_m_per_s * c.state.depth_m, q, 1e-14) << "t = " << t;
  }
  OpenEndSpec stage;
  stage.depth_m = TimeSeries({0.0, 10.0}, {0.5, 0.4});
  EXPECT_NEAR(condition(stage, EndSide::Right, kInterior, 0.0, 5.0).state.depth_m, 0.45, 1e-15);
  EXPECT_EQ(condition(stage, EndSide::Right, kInterior, 0.0, 0.0).state.depth_m, 0.5);
  EXPECT_EQ(condition(stage, EndSide::Right, kInterior, 0.0, 10.0).state.depth_m, 0.4);
}

// Mirror-image symmetry: x -> length - x turns a left end with flow u into a right end with flow -u; discharges and
// velocities (positive in +x) change sign, depths do not, and the t = 0 incoming invariant R_in = u - 2 n c of the
// mirrored end is -R_in. Every regime (imposed velocity or discharge in and out, depth, nothing, supercritical inflow
// and outflow, critical limiting) must give the mirrored state and the same regime. Measured: bit-identical.
TEST(OpenBoundary, MirrorImageEndsAgree) {
  struct Case {
    OpenEndSpec left, right;
    EndState interior;
  };
  const auto mirrored_flow = [](const OpenEndSpec& s) {
    OpenEndSpec m = s;
    if (s.flow_value) m.flow_value = TimeSeries::constant(-s.flow_value->at(0.0));
    return m;
  };
  OpenEndSpec supercritical = imposing_discharge(0.5);
  supercritical.depth_m = TimeSeries::constant(0.1);
  std::vector<Case> cases;
  for (const OpenEndSpec& spec : {imposing_velocity(0.8), imposing_velocity(5.0), imposing_velocity(-0.3),
                                  imposing_discharge(0.3), imposing_discharge(8.0), imposing_discharge(-0.2),
                                  imposing_depth(0.45), imposing_depth(0.05), OpenEndSpec{}, supercritical})
    for (const EndState& interior : {kInterior, EndState{0.55, 0.6}, EndState{0.4, -0.3}, EndState{0.1, -3.0}})
      cases.push_back({spec, mirrored_flow(spec), interior});
  const double initial_incoming = riemann_invariant(kInterior, 1.0, g);  // left: R_in = u + 2c
  for (const Case& k : cases) {
    const EndCondition l = condition(k.left, EndSide::Left, k.interior, initial_incoming);
    const EndCondition r =
        condition(k.right, EndSide::Right, {k.interior.depth_m, -k.interior.velocity_m_per_s}, -initial_incoming);
    EXPECT_DOUBLE_EQ(r.state.depth_m, l.state.depth_m) << regime_name(l.regime);
    EXPECT_DOUBLE_EQ(r.state.velocity_m_per_s, -l.state.velocity_m_per_s) << regime_name(l.regime);
    EXPECT_EQ(r.critical_limited, l.critical_limited) << regime_name(l.regime);
    EXPECT_EQ(r.regime, l.regime) << regime_name(l.regime) << " vs " << regime_name(r.regime);
  }
}

}  // namespace
}  // namespace swesph
