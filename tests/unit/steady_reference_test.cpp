// Claims about the steady reference solutions (steady step, flow over a bump, hydraulic jumps), checked against
// data/DESIGN.md section 4 and data/gharangik_chaudhry_1991_test4_*.csv.
//
// Tolerances on printed values are half a unit in the last printed digit (DESIGN.md's 11.6656 must lie in
// [11.66555, 11.66565]; a CSV value's tolerance follows from the digits printed in the file); derived identities
// (constant head, uniform discharge, equal momentum functions across a shock or jump) are held to round-off.
// g = 9.81 m/s^2 throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/frictional_jump.hpp"
#include "reference/open_channel_relations.hpp"
#include "reference/stationary_jump.hpp"
#include "reference/steady_bed_flow.hpp"
#include "reference/steady_step.hpp"

namespace swesph {
namespace {

constexpr double kGravity = 9.81;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kHalfUnitIn3rdDecimal = 5e-4;
constexpr double kHalfUnitIn4thDecimal = 5e-5;
constexpr double kHalfUnitIn5thDecimal = 5e-6;

// Goutal & Maurel (1997) bump, as in SWASHES: z = 0.2 (1 - (x - centre)^2/4) for |x - centre| < 2, else 0.
auto parabolic_bump(double centre_m) {
  return [centre_m](double x_m) {
    const double offset_m = x_m - centre_m;
    return std::abs(offset_m) < 2.0 ? 0.2 * (1.0 - offset_m * offset_m / 4.0) : 0.0;
  };
}
// The standard 25 m channel (bump centred at 10 m) and the paper's 10 m channel (centred at 5 m).
SteadyBedFlow goutal_channel(double discharge_m2_per_s, double outflow_depth_m) {
  return SteadyBedFlow(discharge_m2_per_s, parabolic_bump(10.0), 25.0, kNaN, outflow_depth_m, kGravity);
}
SteadyBedFlow paper_channel(double discharge_m2_per_s, double inflow_depth_m, double outflow_depth_m) {
  return SteadyBedFlow(discharge_m2_per_s, parabolic_bump(5.0), 10.0, inflow_depth_m, outflow_depth_m, kGravity);
}

std::vector<double> uniform_grid(double start_m, double end_m, std::size_t intervals) {
  std::vector<double> x_m(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) {
    x_m[i] = start_m + (end_m - start_m) * static_cast<double>(i) / static_cast<double>(intervals);
  }
  return x_m;
}

// A printed number and half a unit in its last printed digit.
struct PrintedValue {
  double value = 0.0;
  double half_unit = 0.0;
};

PrintedValue printed(const std::string& text) {
  const std::size_t point = text.find('.');
  const std::size_t decimals = point == std::string::npos ? 0 : text.size() - point - 1;
  return {std::stod(text), 0.5 * std::pow(10.0, -static_cast<double>(decimals))};
}

// quantity,value,unit rows of a data/ CSV ('#' lines are the SOURCE comments), by quantity.
std::map<std::string, PrintedValue> read_quantities(const std::string& file_name) {
  const std::string path = std::string(SWESPH_DATA_DIR) + "/" + file_name;
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::map<std::string, PrintedValue> quantities;
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("quantity,", 0) == 0) continue;
    std::istringstream fields(line);
    std::string quantity, value;
    std::getline(fields, quantity, ',');
    std::getline(fields, value, ',');
    quantities[quantity] = printed(value);
  }
  return quantities;
}

// Gharangik & Chaudhry (1991) Test 4 from data/gharangik_chaudhry_1991_test4_bc.csv.
FrictionalJumpSpec gharangik_chaudhry_test4() {
  const auto bc = read_quantities("gharangik_chaudhry_1991_test4_bc.csv");
  FrictionalJumpSpec spec;
  spec.discharge_m3_per_s = bc.at("Q_in").value;
  spec.width_m = bc.at("width_B").value;
  spec.manning_n = bc.at("manning_n").value;
  spec.bed_slope = bc.at("bed_slope").value;
  spec.inflow_position_m = bc.at("x_in").value;
  spec.inflow_depth_m = bc.at("h_in").value;
  spec.outflow_position_m = bc.at("x_out").value;
  spec.tailwater_depth_m = bc.at("h_tail").value;
  spec.gravity_m_per_s2 = kGravity;
  return spec;
}

// ----------------------------------------------------------------------------------------------------------------
// Steady step (data/DESIGN.md section 4: 20 m, step at 10 m, inflow 3.4 m at 1.419 m/s, outflow 3.27 m).

// Mass + energy (SWASHES; Han & Warnecke 2014): dz = d1 + u1^2/(2g) - d2 - u2^2/(2g), u2 = d1 u1/d2 -> 0.1217 m.
TEST(SteadyStep, EnergyGivesDesignStepHeight) {
  EXPECT_NEAR(steady_step_height_m(3.4, 1.419, 3.27, StepClosure::Energy, kGravity), 0.1217, kHalfUnitIn4thDecimal);
  const SteadyStep step(3.4, 1.419, 3.27, 10.0, StepClosure::Energy, kGravity);
  EXPECT_NEAR(step.step_height_m(), 0.1217, kHalfUnitIn4thDecimal);
  EXPECT_NEAR(step.discharge_m2_per_s(), 3.4 * 1.419, 1e-15);
  // DESIGN.md's table prints q = 4.821 m^2/s, but 3.4 x 1.419 = 4.8246; the step height does not tell them apart:
  // inflow velocity 4.821/3.4 m/s gives 0.1217 m as well.
  EXPECT_NEAR(steady_step_height_m(3.4, 4.821 / 3.4, 3.27, StepClosure::Energy, kGravity), 0.1217,
              kHalfUnitIn4thDecimal);
}

// Mass + momentum with the step-face force of step_dam_break.hpp (Alcrudo & Benkhaldoun 2001):
// d1 u1^2 + g (d1 - dz)^2/2 = d2 u2^2 + g d2^2/2 -> dz = d1 - sqrt(d2^2 + 2 q (u2 - u1)/g) = 0.1215 m.
TEST(SteadyStep, MomentumGivesDesignStepHeight) {
  EXPECT_NEAR(steady_step_height_m(3.4, 1.419, 3.27, StepClosure::Momentum, kGravity), 0.1215, kHalfUnitIn4thDecimal);
  const SteadyStep step(3.4, 1.419, 3.27, 10.0, StepClosure::Momentum, kGravity);
  EXPECT_NEAR(step.step_height_m(), 0.1215, kHalfUnitIn4thDecimal);
}

// Froude u/sqrt(g d): 1.419/sqrt(9.81 x 3.4) = 0.246 upstream, (4.8246/3.27)/sqrt(9.81 x 3.27) = 0.260 on the step
// (data/DESIGN.md): subcritical on both sides.
TEST(SteadyStep, FroudeNumbersMatchDesign) {
  const SteadyStep step(3.4, 1.419, 3.27, 10.0, StepClosure::Energy, kGravity);
  EXPECT_NEAR(froude_number(3.4, step.discharge_m2_per_s(), kGravity), 0.246, kHalfUnitIn3rdDecimal);
  EXPECT_NEAR(froude_number(3.27, step.discharge_m2_per_s(), kGravity), 0.260, kHalfUnitIn3rdDecimal);
  EXPECT_NEAR(step.outflow_velocity_m_per_s() / std::sqrt(kGravity * 3.27), 0.260, kHalfUnitIn3rdDecimal);
}

// The solved step satisfies its closure to round-off, and at(x) is piecewise constant with the depth above the local
// bed: (d1, u1) for x < 10, (d2, q/d2) from 10 on; bed 0 then dz.
TEST(SteadyStep, ProfileIsPiecewiseConstantAndSatisfiesItsClosure) {
  const SteadyStep energy(3.4, 1.419, 3.27, 10.0, StepClosure::Energy, kGravity);
  const SteadyStep momentum(3.4, 1.419, 3.27, 10.0, StepClosure::Momentum, kGravity);
  const double u1 = 1.419;
  const double u2 = energy.outflow_velocity_m_per_s();
  EXPECT_NEAR(3.4 * u1, 3.27 * u2, 1e-14);
  EXPECT_NEAR(3.4 + u1 * u1 / (2.0 * kGravity), 3.27 + u2 * u2 / (2.0 * kGravity) + energy.step_height_m(), 1e-14);
  const double dz = momentum.step_height_m();
  EXPECT_NEAR(3.4 * u1 * u1 + 0.5 * kGravity * (3.4 - dz) * (3.4 - dz), 3.27 * u2 * u2 + 0.5 * kGravity * 3.27 * 3.27,
              1e-12);
  EXPECT_EQ(energy.at(9.999, 0.0).depth_m, 3.4);
  EXPECT_EQ(energy.at(9.999, 50.0).velocity_m_per_s, 1.419);
  EXPECT_EQ(energy.at(10.0, 0.0).depth_m, 3.27);
  EXPECT_EQ(energy.at(19.0, 3.0).velocity_m_per_s, u2);
  EXPECT_EQ(energy.bed_elevation_m(9.999), 0.0);
  EXPECT_EQ(energy.bed_elevation_m(10.0), energy.step_height_m());
  // Outflow deeper than the inflow's head allows: the states need a downward step, which is not this solution.
  EXPECT_THROW(SteadyStep(3.4, 1.419, 3.6, 10.0, StepClosure::Energy, kGravity), std::invalid_argument);
}

// ----------------------------------------------------------------------------------------------------------------
// Critical flow, Bernoulli roots, momentum function, Belanger.

// d_c = (q^2/g)^(1/3) is where Fr = q/(d sqrt(g d)) = 1 and E(d) = d + q^2/(2 g d^2) is least, E(d_c) = 3 d_c/2
// (Chow 1959, section 3-2). Goutal's transcritical q = 1.53 m^2/s gives 0.6203 m (data/DESIGN.md).
TEST(CriticalDepth, IsWhereFroudeIsOneAndEnergyIsLeast) {
  EXPECT_NEAR(critical_depth_m(1.53, kGravity), 0.6203, kHalfUnitIn4thDecimal);
  for (double q : {0.18, 1.53, 4.42, 4.8246}) {
    const double critical_m = critical_depth_m(q, kGravity);
    EXPECT_NEAR(froude_number(critical_m, q, kGravity), 1.0, 1e-14) << q;
    EXPECT_NEAR(specific_energy_m(critical_m, q, kGravity), 1.5 * critical_m, 1e-14) << q;
    EXPECT_GT(specific_energy_m(critical_m * 1.001, q, kGravity), specific_energy_m(critical_m, q, kGravity)) << q;
    EXPECT_GT(specific_energy_m(critical_m * 0.999, q, kGravity), specific_energy_m(critical_m, q, kGravity)) << q;
  }
}

// The Bernoulli cubic d^3 - E d^2 + q^2/(2g) = 0 has, for E > E_c, a subcritical root (Fr < 1, above d_c) and a
// supercritical one (Fr > 1, below d_c); both satisfy d + q^2/(2 g d^2) = E to round-off (a few ulps of E: the
// root is bracketed to 4 ulps in d, and at high E the supercritical E is dominated by q^2/(2 g d^2), twice as
// sensitive).
TEST(Bernoulli, SubcriticalAndSupercriticalRootsShareTheEnergy) {
  for (double q : {0.18, 1.53, 4.42}) {
    const double critical_m = critical_depth_m(q, kGravity);
    for (double energy_ratio : {1.0 + 1e-9, 1.001, 1.1, 2.0, 10.0, 1000.0}) {
      const double energy_m = energy_ratio * 1.5 * critical_m;
      const double sub_m = bernoulli_depth_m(q, energy_m, FlowBranch::Subcritical, kGravity);
      const double super_m = bernoulli_depth_m(q, energy_m, FlowBranch::Supercritical, kGravity);
      EXPECT_NEAR(specific_energy_m(sub_m, q, kGravity), energy_m, 2e-15 * energy_m) << q << " " << energy_ratio;
      EXPECT_NEAR(specific_energy_m(super_m, q, kGravity), energy_m, 2e-15 * energy_m) << q << " " << energy_ratio;
      EXPECT_GT(sub_m, critical_m);
      EXPECT_LT(super_m, critical_m);
      EXPECT_LT(froude_number(sub_m, q, kGravity), 1.0);
      EXPECT_GT(froude_number(super_m, q, kGravity), 1.0);
      // Cubic residual, the form the roots are named for.
      EXPECT_NEAR(sub_m * sub_m * sub_m - energy_m * sub_m * sub_m + q * q / (2.0 * kGravity), 0.0,
                  1e-14 * energy_m * energy_m * energy_m);
    }
  }
}

// E = E_c: the two roots merge at d_c; E < E_c: no steady depth (std::domain_error); q = 0: still water d = E.
TEST(Bernoulli, MergesAtCriticalAndRefusesLowerEnergy) {
  const double q = 1.53;
  const double critical_m = critical_depth_m(q, kGravity);
  const double critical_energy_m = specific_energy_m(critical_m, q, kGravity);
  EXPECT_EQ(bernoulli_depth_m(q, critical_energy_m, FlowBranch::Subcritical, kGravity), critical_m);
  EXPECT_EQ(bernoulli_depth_m(q, critical_energy_m, FlowBranch::Supercritical, kGravity), critical_m);
  EXPECT_THROW((void)bernoulli_depth_m(q, 0.999 * critical_energy_m, FlowBranch::Subcritical, kGravity),
               std::domain_error);
  EXPECT_THROW((void)bernoulli_depth_m(q, 0.999 * critical_energy_m, FlowBranch::Supercritical, kGravity),
               std::domain_error);
  EXPECT_EQ(bernoulli_depth_m(0.0, 0.7, FlowBranch::Subcritical, kGravity), 0.7);
}

// Belanger (Chow 1959, eq. 3-23): d2/d1 = (sqrt(1 + 8 Fr1^2) - 1)/2; data/DESIGN.md: 2.791 at Fr 2.3, 5.503 at 4.23,
// 7.633 at 5.74, 9.412 at 7.0 (the Gharangik & Chaudhry 1991 range).
TEST(Belanger, MatchesDesignRatios) {
  EXPECT_NEAR(belanger_depth_ratio(2.3), 2.791, kHalfUnitIn3rdDecimal);
  EXPECT_NEAR(belanger_depth_ratio(4.23), 5.503, kHalfUnitIn3rdDecimal);
  EXPECT_NEAR(belanger_depth_ratio(5.74), 7.633, kHalfUnitIn3rdDecimal);
  EXPECT_NEAR(belanger_depth_ratio(7.0), 9.412, kHalfUnitIn3rdDecimal);
  EXPECT_EQ(belanger_depth_ratio(1.0), 1.0);  // critical flow is its own conjugate
}

// Conjugate depths share the momentum function M = q^2/(g d) + d^2/2 (Rankine-Hugoniot for a stationary jump), and
// the map is an involution: the conjugate of the conjugate is the original depth.
TEST(Belanger, ConjugateDepthsShareTheMomentumFunction) {
  for (double q : {0.18, 1.53, 4.42}) {
    const double critical_m = critical_depth_m(q, kGravity);
    for (double ratio : {0.1, 0.3, 0.7, 0.95}) {
      const double depth_m = ratio * critical_m;
      const double conjugate_m = conjugate_depth_m(depth_m, q, kGravity);
      EXPECT_GT(conjugate_m, critical_m);
      EXPECT_NEAR(momentum_function_m2(conjugate_m, q, kGravity), momentum_function_m2(depth_m, q, kGravity),
                  1e-14 * momentum_function_m2(depth_m, q, kGravity))
          << q << " " << ratio;
      EXPECT_NEAR(conjugate_depth_m(conjugate_m, q, kGravity), depth_m, 1e-14 * critical_m) << q << " " << ratio;
    }
  }
}

// ----------------------------------------------------------------------------------------------------------------
// Steady flow over the Goutal & Maurel bump (SWASHES section 4.1; data/DESIGN.md section 4).

// Subcritical, q = 4.42 m^2/s, outflow 2 m: H_out = 2 + q^2/(2 g 2^2) >= z_crest + 3 d_c/2, so the subcritical root
// of d + q^2/(2 g d^2) = H_out - z holds everywhere; at the crest (z = 0.2) d = 1.7073 m.
TEST(SteadyBedFlow, GoutalSubcriticalCrestDepthMatchesDesign) {
  const SteadyBedFlow flow = goutal_channel(4.42, 2.0);
  EXPECT_EQ(flow.regime(), SteadyRegime::Subcritical);
  EXPECT_NEAR(flow.crest_position_m(), 10.0, 1e-7);
  EXPECT_NEAR(flow.crest_elevation_m(), 0.2, 1e-14);
  EXPECT_NEAR(flow.at(10.0, 0.0).depth_m, 1.7073, kHalfUnitIn4thDecimal);
  EXPECT_NEAR(flow.at(25.0, 0.0).depth_m, 2.0, 1e-14);
  EXPECT_TRUE(std::isnan(flow.shock_position_m()));
}

// Transcritical without shock, q = 1.53 m^2/s (SWASHES's outflow 0.66 m is too low to hold a jump): critical at the
// crest, d = d_c = (q^2/g)^(1/3) = 0.6203 m, subcritical upstream and supercritical downstream, both with
// H_c = 0.2 + 3 d_c/2.
TEST(SteadyBedFlow, GoutalTranscriticalIsCriticalAtTheCrest) {
  const SteadyBedFlow flow = goutal_channel(1.53, 0.66);
  EXPECT_EQ(flow.regime(), SteadyRegime::TranscriticalNoShock);
  EXPECT_NEAR(flow.at(10.0, 0.0).depth_m, 0.6203, kHalfUnitIn4thDecimal);
  EXPECT_NEAR(flow.critical_depth_m(), 0.6203, kHalfUnitIn4thDecimal);
  EXPECT_NEAR(froude_number(flow.at(10.0, 0.0).depth_m, 1.53, kGravity), 1.0, 1e-7);
  EXPECT_LT(froude_number(flow.at(9.0, 0.0).depth_m, 1.53, kGravity), 1.0);
  EXPECT_GT(froude_number(flow.at(11.0, 0.0).depth_m, 1.53, kGravity), 1.0);
  EXPECT_NEAR(flow.critical_head_m(), 0.2 + 1.5 * flow.critical_depth_m(), 1e-14);
  // Continuous through the crest: the two branches meet at d_c (error ~ sqrt of the offset, the double root).
  EXPECT_NEAR(flow.at(10.0 - 1e-9, 0.0).depth_m, flow.critical_depth_m(), 1e-6);
  EXPECT_NEAR(flow.at(10.0 + 1e-9, 0.0).depth_m, flow.critical_depth_m(), 1e-6);
}

// Transcritical with shock, q = 0.18 m^2/s, outflow 0.33 m: supercritical with H_c downstream of the crest until
// M(d_super) = M(d_sub), M = q^2/(g d) + d^2/2, d_sub the subcritical root with H_out; data/DESIGN.md: shock at
// 11.6656 m, depth 0.07597 -> 0.25932 m.
TEST(SteadyBedFlow, GoutalShockSitsAtDesignPosition) {
  const SteadyBedFlow flow = goutal_channel(0.18, 0.33);
  EXPECT_EQ(flow.regime(), SteadyRegime::TranscriticalShock);
  EXPECT_NEAR(flow.shock_position_m(), 11.6656, kHalfUnitIn4thDecimal);
  EXPECT_NEAR(flow.depth_before_shock_m(), 0.07597, kHalfUnitIn5thDecimal);
  EXPECT_NEAR(flow.depth_after_shock_m(), 0.25932, kHalfUnitIn5thDecimal);
  EXPECT_NEAR(flow.at(25.0, 0.0).depth_m, 0.33, 1e-14);
  EXPECT_LT(flow.at(flow.shock_position_m() - 1e-9, 0.0).depth_m, 0.1);  // still supercritical
  EXPECT_EQ(flow.at(flow.shock_position_m(), 0.0).depth_m, flow.depth_after_shock_m());
}

// Rankine-Hugoniot for the stationary shock: q uniform, so momentum q^2/d + g d^2/2 is equal on both sides, to
// round-off; each side keeps its own head (H_c before, H_out after), the jump loses H_c - H_out > 0.
TEST(SteadyBedFlow, MomentumFunctionIsEqualAcrossTheShock) {
  for (const SteadyBedFlow& flow : {goutal_channel(0.18, 0.33), paper_channel(0.18, kNaN, 0.33)}) {
    const double q = flow.discharge_m2_per_s();
    const double before_m = flow.depth_before_shock_m();
    const double after_m = flow.depth_after_shock_m();
    EXPECT_NEAR(momentum_function_m2(before_m, q, kGravity), momentum_function_m2(after_m, q, kGravity), 1e-15);
    const double z_shock = flow.bed_elevation_m(flow.shock_position_m());
    EXPECT_NEAR(specific_energy_m(before_m, q, kGravity) + z_shock, flow.critical_head_m(), 1e-14);
    EXPECT_NEAR(specific_energy_m(after_m, q, kGravity) + z_shock, flow.outflow_head_m(), 1e-14);
    EXPECT_GT(flow.critical_head_m(), flow.outflow_head_m());
  }
}

// The paper's 10 m channel is the 25 m one with the bump moved from 10 m to 5 m; the flat bed downstream carries
// constant depths, so the shock moves with the bump: 6.6656 m (data/DESIGN.md, sub-case II).
TEST(SteadyBedFlow, PaperChannelShockSitsAtDesignPosition) {
  const SteadyBedFlow flow = paper_channel(0.18, kNaN, 0.33);
  EXPECT_EQ(flow.regime(), SteadyRegime::TranscriticalShock);
  EXPECT_NEAR(flow.shock_position_m(), 6.6656, kHalfUnitIn4thDecimal);
  EXPECT_NEAR(flow.shock_position_m(), goutal_channel(0.18, 0.33).shock_position_m() - 5.0, 1e-9);
  EXPECT_NEAR(flow.depth_before_shock_m(), 0.07597, kHalfUnitIn5thDecimal);
  EXPECT_NEAR(flow.depth_after_shock_m(), 0.25932, kHalfUnitIn5thDecimal);
}

// Sub-case III, q = 0.18 m^2/s with outflow 0.10 m: 0.10 m is below d_c = 0.1489 m, so it holds no jump; the flow
// leaves supercritical with H_c and the exact outflow depth is the supercritical root of d + q^2/(2 g d^2) = H_c,
// 0.0682 m (data/DESIGN.md).
TEST(SteadyBedFlow, PaperChannelLowTailwaterLeavesSupercritical) {
  const SteadyBedFlow flow = paper_channel(0.18, kNaN, 0.10);
  EXPECT_EQ(flow.regime(), SteadyRegime::TranscriticalNoShock);
  EXPECT_NEAR(flow.at(10.0, 0.0).depth_m, 0.0682, kHalfUnitIn4thDecimal);
  EXPECT_NEAR(flow.at(10.0, 0.0).depth_m,
              bernoulli_depth_m(0.18, flow.critical_head_m(), FlowBranch::Supercritical, kGravity), 1e-15);
  EXPECT_TRUE(std::isnan(flow.shock_position_m()));
  EXPECT_TRUE(std::isnan(flow.depth_before_shock_m()));
}

// Sub-case I, inflow 0.10 m at 4.0 m/s (q = 0.4 m^2/s): d_in < d_c = 0.2536 m and H_in = 0.1 + 0.4^2/(2 g 0.1^2)
// = 0.9155 m clears H_c = 0.2 + 3 d_c/2, so the flow is supercritical everywhere with H_in: Fr > 1 at every point and
// the depth back to 0.10 m past the bump.
TEST(SteadyBedFlow, PaperChannelSupercriticalInflowStaysSupercritical) {
  const SteadyBedFlow flow = paper_channel(0.4, 0.10, kNaN);
  EXPECT_EQ(flow.regime(), SteadyRegime::Supercritical);
  EXPECT_NEAR(flow.inflow_head_m(), 0.1 + 0.16 / (2.0 * kGravity * 0.01), 1e-14);
  for (double x_m : uniform_grid(0.0, 10.0, 200)) {
    EXPECT_GT(froude_number(flow.at(x_m, 0.0).depth_m, 0.4, kGravity), 1.0) << x_m;
  }
  EXPECT_NEAR(flow.at(0.0, 0.0).depth_m, 0.10, 1e-15);
  EXPECT_NEAR(flow.at(10.0, 0.0).depth_m, 0.10, 1e-15);
  EXPECT_GT(flow.at(5.0, 0.0).depth_m, 0.10);  // supercritical flow deepens over a bump
}

// Along every branch the exact solution keeps its head, d + q^2/(2 g d^2) + z(x) = H (Bernoulli), and carries the
// same discharge d u = q: checked at 2001 points for each of the six DESIGN.md cases, to round-off.
TEST(SteadyBedFlow, HeadIsConstantAlongEachBranchAndDischargeIsUniform) {
  const std::vector<SteadyBedFlow> cases{goutal_channel(4.42, 2.0),       goutal_channel(1.53, 0.66),
                                         goutal_channel(0.18, 0.33),      paper_channel(0.18, kNaN, 0.33),
                                         paper_channel(0.18, kNaN, 0.10), paper_channel(0.4, 0.10, kNaN)};
  for (const SteadyBedFlow& flow : cases) {
    const double q = flow.discharge_m2_per_s();
    for (double x_m : uniform_grid(0.0, flow.length_m(), 2000)) {
      const FlowState state = flow.at(x_m, 0.0);
      const double head_m = specific_energy_m(state.depth_m, q, kGravity) + flow.bed_elevation_m(x_m);
      // At the crest the root is a double root: H is still met, the depth only to ~sqrt(eps).
      EXPECT_NEAR(head_m, flow.head_m(x_m), 4e-15 * flow.head_m(x_m)) << flow.name() << " at " << x_m;
      EXPECT_NEAR(state.depth_m * state.velocity_m_per_s, q, 4e-16 * q) << flow.name() << " at " << x_m;
    }
  }
}

// The crest is found by sampling and Brent refinement when not given: an off-centre smooth bed
// z = 0.3 exp(-(x - 7.3)^2) has its crest at 7.3 m; passing the crest gives the same solution.
TEST(SteadyBedFlow, FindsTheCrestOfAnOffCentreBed) {
  const auto bed = [](double x_m) { return 0.3 * std::exp(-(x_m - 7.3) * (x_m - 7.3)); };
  const SteadyBedFlow found(0.5, bed, 20.0, kNaN, 0.2, kGravity);
  const SteadyBedFlow given(0.5, bed, 20.0, kNaN, 0.2, kGravity, 7.3);
  EXPECT_NEAR(found.crest_position_m(), 7.3, 1e-7);
  EXPECT_NEAR(found.critical_head_m(), given.critical_head_m(), 1e-14);
  EXPECT_EQ(found.regime(), given.regime());
  EXPECT_NEAR(found.at(3.0, 0.0).depth_m, given.at(3.0, 0.0).depth_m, 1e-14);
}

// ----------------------------------------------------------------------------------------------------------------
// Frictionless stationary jump.

// d2 = d1 (sqrt(1 + 8 Fr1^2) - 1)/2 with Fr1 = u1/sqrt(g d1) (Belanger); across it mass d1 u1 = d2 u2 and
// momentum M(d1) = M(d2) hold to round-off, and the head lost E1 - E2 equals (d2 - d1)^3/(4 d1 d2) (Chow 1959,
// eq. 15-6). Gharangik & Chaudhry Test 4 inflow, 0.043 m at 2.737 m/s: Fr1 = 4.214, d2 = 0.2357 m (matches
// conjugate_of_inflow_depth_0.043 = 0.235665 m in data/gharangik_chaudhry_1991_test4_derived.csv).
TEST(StationaryJump, ConjugateStateConservesMassAndMomentum) {
  const StationaryJump jump(0.043, 2.737, 1.0, kGravity);
  const double q = jump.discharge_m2_per_s();
  const double d1 = jump.upstream_depth_m();
  const double d2 = jump.downstream_depth_m();
  EXPECT_NEAR(jump.upstream_froude(), 4.214, kHalfUnitIn3rdDecimal);
  EXPECT_NEAR(d2, 0.235665, 5e-7);  // q = 0.043 x 2.737 = 0.117691 m^2/s, the CSV's q_in
  EXPECT_NEAR(d1 * jump.upstream_velocity_m_per_s(), d2 * jump.downstream_velocity_m_per_s(), 1e-16);
  EXPECT_NEAR(momentum_function_m2(d1, q, kGravity), momentum_function_m2(d2, q, kGravity), 1e-16);
  EXPECT_NEAR(specific_energy_m(d1, q, kGravity) - specific_energy_m(d2, q, kGravity), jump.head_loss_m(), 1e-15);
  EXPECT_EQ(jump.at(0.999, 0.0).depth_m, d1);
  EXPECT_EQ(jump.at(1.0, 0.0).depth_m, d2);
  EXPECT_EQ(jump.at(5.0, 2.0).velocity_m_per_s, jump.downstream_velocity_m_per_s());
  EXPECT_THROW(StationaryJump(0.5, 1.0, 1.0, kGravity), std::invalid_argument);  // Fr 0.45: no jump
}

// ----------------------------------------------------------------------------------------------------------------
// Frictional jump: Gharangik & Chaudhry (1991) Test 4, data/gharangik_chaudhry_1991_test4_{bc,derived}.csv.

// dd/dx = (S0 - Sf)/(1 - Fr^2), Sf = n^2 Q^2/(A^2 R^(4/3)), R = B d/(B + 2d), integrated from 0.043 m at 0.305 m
// downstream and from 0.222 m at 14 m upstream; the jump where Q^2/(g A) + B d^2/2 matches. The CSV's standard-step
// values: jump at 1.458177 m, h1 = 0.0457584 m, h2 = 0.226593 m, Fr1 = 3.83887, jump head loss 0.142583 m; and the
// inflow section's hc, R_in, Sf_in, E_in, M_in/B. Each to half a unit in the digit the CSV prints.
TEST(FrictionalJump, ReproducesGharangikChaudhryStandardStep) {
  const auto derived = read_quantities("gharangik_chaudhry_1991_test4_derived.csv");
  const FrictionalJumpSpec spec = gharangik_chaudhry_test4();
  const FrictionalJump jump(spec);
  const auto expect_printed = [&](const char* quantity, double computed) {
    const PrintedValue& expected = derived.at(quantity);
    EXPECT_NEAR(computed, expected.value, expected.half_unit) << quantity;
  };
  const double q = spec.discharge_m3_per_s / spec.width_m;
  expect_printed("jump_location_xJ_standard_step", jump.jump_position_m());
  expect_printed("h1_before_jump", jump.depth_before_jump_m());
  expect_printed("h2_after_jump", jump.depth_after_jump_m());
  expect_printed("Fr1_before_jump", jump.froude_number(jump.depth_before_jump_m()));
  expect_printed("jump_energy_loss", specific_energy_m(jump.depth_before_jump_m(), q, kGravity) -
                                         specific_energy_m(jump.depth_after_jump_m(), q, kGravity));
  expect_printed("hc", jump.critical_depth_m());
  expect_printed("R_in", spec.width_m * spec.inflow_depth_m / (spec.width_m + 2.0 * spec.inflow_depth_m));
  expect_printed("Sf_in", jump.friction_slope(spec.inflow_depth_m));
  expect_printed("E_in", specific_energy_m(spec.inflow_depth_m, q, kGravity));
  expect_printed("M_in_per_width", jump.momentum_function_m3(spec.inflow_depth_m) / spec.width_m);
  expect_printed("conjugate_of_inflow_depth_0.043", conjugate_depth_m(spec.inflow_depth_m, q, kGravity));
}

// The CSV's 1.458177 m is a chainage from x = 0 (the frame of x_in = 0.305 m and x_out = 14 m), not a distance from
// x_in: the jump stands 1.153177 m downstream of x_in. Read as a distance from x_in it would be at 1.763177 m; and
// starting the reach at x = 0 instead moves it to 1.138200 m; neither matches.
TEST(FrictionalJump, DesignJumpPositionIsAChainageFromTheFlumeOrigin) {
  const FrictionalJumpSpec spec = gharangik_chaudhry_test4();
  const FrictionalJump jump(spec);
  EXPECT_NEAR(jump.jump_position_m() - spec.inflow_position_m, 1.153177, 5e-7);
  EXPECT_GT(std::abs(jump.jump_position_m() - spec.inflow_position_m - 1.458177), 0.3);
  FrictionalJumpSpec from_origin = spec;
  from_origin.inflow_position_m = 0.0;
  EXPECT_NEAR(FrictionalJump(from_origin).jump_position_m(), 1.138200, 5e-7);
}

// Sensitivity rows printed in the SOURCE comment of data/gharangik_chaudhry_1991_test4_derived.csv (3 decimals):
// tailwater 0.221/0.223 m -> 1.589/1.329 m; n = 0.009/0.010/0.011 -> 1.077/0.808/0.613 m.
TEST(FrictionalJump, ReproducesTheCsvSensitivityRows) {
  const FrictionalJumpSpec base = gharangik_chaudhry_test4();
  struct Row {
    double tailwater_depth_m, manning_n, jump_position_m;
  };
  for (const Row& row : {Row{0.221, 0.008, 1.589}, Row{0.223, 0.008, 1.329}, Row{0.222, 0.009, 1.077},
                         Row{0.222, 0.010, 0.808}, Row{0.222, 0.011, 0.613}}) {
    FrictionalJumpSpec spec = base;
    spec.tailwater_depth_m = row.tailwater_depth_m;
    spec.manning_n = row.manning_n;
    EXPECT_NEAR(FrictionalJump(spec).jump_position_m(), row.jump_position_m, kHalfUnitIn3rdDecimal)
        << "tailwater " << row.tailwater_depth_m << " n " << row.manning_n;
  }
}

// Across the jump the momentum functions Q^2/(g A) + B d^2/2 are equal to round-off; the discharge B d u = Q is
// uniform; at() is the supercritical profile before the jump and the subcritical one from it on, with the boundary
// depths at x_in and x_out, and holds the end states outside [x_in, x_out].
TEST(FrictionalJump, MomentumIsEqualAcrossTheJumpAndDischargeIsUniform) {
  const FrictionalJumpSpec spec = gharangik_chaudhry_test4();
  const FrictionalJump jump(spec);
  const double momentum_m3 = jump.momentum_function_m3(jump.depth_before_jump_m());
  EXPECT_NEAR(jump.momentum_function_m3(jump.depth_after_jump_m()), momentum_m3, 1e-15);
  EXPECT_NEAR(jump.depth_after_jump_m(),
              conjugate_depth_m(jump.depth_before_jump_m(), spec.discharge_m3_per_s / spec.width_m, kGravity), 1e-12);
  EXPECT_EQ(jump.at(spec.inflow_position_m, 0.0).depth_m, spec.inflow_depth_m);
  EXPECT_EQ(jump.at(0.0, 0.0).depth_m, spec.inflow_depth_m);
  EXPECT_EQ(jump.at(spec.outflow_position_m, 0.0).depth_m, spec.tailwater_depth_m);
  EXPECT_EQ(jump.at(20.0, 0.0).depth_m, spec.tailwater_depth_m);
  EXPECT_NEAR(jump.at(jump.jump_position_m() - 1e-9, 0.0).depth_m, jump.depth_before_jump_m(), 1e-11);
  EXPECT_EQ(jump.at(jump.jump_position_m(), 0.0).depth_m, jump.depth_after_jump_m());
  for (double x_m : uniform_grid(spec.inflow_position_m, spec.outflow_position_m, 500)) {
    const FlowState state = jump.at(x_m, 0.0);
    EXPECT_NEAR(spec.width_m * state.depth_m * state.velocity_m_per_s, spec.discharge_m3_per_s, 1e-16) << x_m;
    if (x_m < jump.jump_position_m()) {
      EXPECT_GT(jump.froude_number(state.depth_m), 1.0) << x_m;
    } else {
      EXPECT_LT(jump.froude_number(state.depth_m), 1.0) << x_m;
    }
  }
}

// The stored profiles solve dd/dx = (S0 - Sf)/(1 - Fr^2): a central difference with step 1e-4 m (truncation
// ~1e-9 relative on these smooth profiles) matches the right-hand side, horizontal and on a mild slope S0 = 0.002.
TEST(FrictionalJump, ProfilesSolveTheGraduallyVariedFlowEquation) {
  for (double bed_slope : {0.0, 0.002}) {
    FrictionalJumpSpec spec = gharangik_chaudhry_test4();
    spec.bed_slope = bed_slope;
    const FrictionalJump jump(spec);
    const auto gradient = [&](double depth_m) {
      return (bed_slope - jump.friction_slope(depth_m)) / (1.0 - std::pow(jump.froude_number(depth_m), 2));
    };
    const double step_m = 1e-4;
    for (double x_m : {0.5, 1.0, 2.0}) {
      const double slope =
          (jump.supercritical_depth_m(x_m + step_m) - jump.supercritical_depth_m(x_m - step_m)) / (2.0 * step_m);
      EXPECT_NEAR(slope, gradient(jump.supercritical_depth_m(x_m)), 1e-8) << bed_slope << " " << x_m;
    }
    for (double x_m : {3.0, 8.0, 13.0}) {
      const double slope =
          (jump.subcritical_depth_m(x_m + step_m) - jump.subcritical_depth_m(x_m - step_m)) / (2.0 * step_m);
      EXPECT_NEAR(slope, gradient(jump.subcritical_depth_m(x_m)), 1e-8) << bed_slope << " " << x_m;
    }
    EXPECT_EQ(jump.bed_elevation_m(spec.outflow_position_m), 0.0);
    EXPECT_NEAR(jump.bed_elevation_m(spec.inflow_position_m), bed_slope * (14.0 - 0.305), 1e-15);
  }
}

// On a long horizontal reach the supercritical (H3) profile ends where it reaches critical depth; the jump still
// forms upstream of that end, because there M_super = M(d_c), the least momentum any depth carries. Beyond its end
// the profile is undefined (std::domain_error).
TEST(FrictionalJump, SupercriticalProfileEndsAtCriticalDepthAndTheJumpFormsBeforeIt) {
  FrictionalJumpSpec spec = gharangik_chaudhry_test4();
  spec.outflow_position_m = 100.0;
  spec.tailwater_depth_m = 0.113;  // just above d_c = 0.112186 m
  const FrictionalJump jump(spec);
  const double end_m = jump.supercritical_profile_end_m();
  EXPECT_LT(end_m, 100.0);
  EXPECT_NEAR(jump.supercritical_depth_m(end_m), jump.critical_depth_m(), 1e-4 * jump.critical_depth_m());
  EXPECT_LT(jump.supercritical_depth_m(end_m), jump.critical_depth_m());
  EXPECT_THROW((void)jump.supercritical_depth_m(end_m + 1e-3), std::domain_error);
  EXPECT_LT(jump.jump_position_m(), end_m);
  EXPECT_EQ(jump.subcritical_profile_end_m(), spec.inflow_position_m);  // the M2/H2 tailwater profile never ends
}

// No jump inside the reach: tailwater 0.24 m is deeper than even the inflow's conjugate 0.2357 m, so the jump is
// drowned at the gate; tailwater 0.15 m holds less momentum than the supercritical flow everywhere down to 14 m,
// so the jump is swept out; both throw std::domain_error. So do states on the wrong branch (invalid_argument).
TEST(FrictionalJump, RefusesDrownedAndSweptOutJumps) {
  FrictionalJumpSpec drowned = gharangik_chaudhry_test4();
  drowned.tailwater_depth_m = 0.24;
  EXPECT_THROW(FrictionalJump{drowned}, std::domain_error);
  FrictionalJumpSpec swept = gharangik_chaudhry_test4();
  swept.tailwater_depth_m = 0.15;
  EXPECT_THROW(FrictionalJump{swept}, std::domain_error);
  FrictionalJumpSpec subcritical_inflow = gharangik_chaudhry_test4();
  subcritical_inflow.inflow_depth_m = 0.2;
  EXPECT_THROW(FrictionalJump{subcritical_inflow}, std::invalid_argument);
  FrictionalJumpSpec supercritical_tailwater = gharangik_chaudhry_test4();
  supercritical_tailwater.tailwater_depth_m = 0.1;
  EXPECT_THROW(FrictionalJump{supercritical_tailwater}, std::invalid_argument);
}

}  // namespace
}  // namespace swesph
