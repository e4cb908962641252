// Frictionless steady open-channel flow per unit width: specific energy, momentum function, Bernoulli depths,
// Belanger jumps, and three steady exact solutions built from them (step, bed with a crest, flat-bed jump).
//
// q = d u is the discharge per unit width [m^2/s], uniform in a steady flow (mass); only q^2 enters, so the sign of
// q (the flow direction) does not matter. With g the gravity and d the depth above the local bed z(x):
//   critical depth          d_c = (q^2/g)^(1/3)                         (Froude q/(d sqrt(g d)) = 1)
//   specific energy         E(d) = d + q^2/(2 g d^2),  minimum E_c = E(d_c) = 3 d_c/2
//   Bernoulli (energy)      d + q^2/(2 g d^2) + z(x) = H  (constant head H), i.e. the cubic
//                           d^3 - (H - z) d^2 + q^2/(2g) = 0: no root below E_c, two positive roots above it,
//                           the subcritical one in [d_c, E] and the supercritical one in [q/sqrt(2 g E), d_c]
//   momentum function       M(d) = q^2/(g d) + d^2/2 [m^2] (momentum flux plus hydrostatic thrust, over g),
//                           conserved across a stationary shock on a flat bed (Rankine-Hugoniot)
//   Belanger (conjugate)    d2/d1 = (sqrt(1 + 8 Fr1^2) - 1)/2, Fr1 = q/(d1 sqrt(g d1)), the nontrivial root of
//                           M(d1) = M(d2); symmetric, so it maps either conjugate onto the other
// Sources: Chow (1959) Open-Channel Hydraulics, ch. 3 and 15; Henderson (1966) Open Channel Flow, ch. 2-3;
// SWASHES, Delestre et al. (2013) Int. J. Numer. Meth. Fluids 72(3) 269-300, section 4.1 (and its code);
// Goutal & Maurel (1997) Proc. 2nd Workshop on Dam-Break Wave Simulation, EDF HE-43/97/016/B.
//
// Steady step (data/DESIGN.md section 4): mass d1 u1 = d2 u2 = q over an upward step of height dz, plus a closure:
//   Energy    d1 + u1^2/(2g) = d2 + u2^2/(2g) + dz
//   Momentum  d1 u1^2 + g (d1 - dz)^2/2 = d2 u2^2 + g d2^2/2 (the step face carries the upstream hydrostatic
//             pressure; the same face-force form as step_dam_break.hpp, which reproduces DESIGN.md's values)
//   DESIGN: inflow 3.4 m at 1.419 m/s, outflow 3.27 m -> dz = 0.1217 m (energy), 0.1215 m (momentum).
//
// Steady flow over a bed with a crest (SteadyBedFlow), classified as in SWASHES / Goutal & Maurel (1997), with
// H_c = z_crest + E_c the head of critical flow at the crest x_crest (the highest bed point):
//   (a) Supercritical: an inflow depth is given, is supercritical (d_in < d_c), and its head
//       H_in = d_in + q^2/(2 g d_in^2) + z(0) >= H_c: the supercritical Bernoulli root with H_in everywhere.
//   (b) Subcritical: the outflow depth d_out is subcritical (d_out >= d_c) and its head
//       H_out = d_out + q^2/(2 g d_out^2) + z(L) >= H_c: the subcritical root with H_out everywhere.
//   (c) Transcritical: critical at the crest; subcritical with H_c upstream of it, supercritical with H_c downstream.
//       If d_out is subcritical and M(d_out) > M(supercritical depth at L), a stationary shock stands at the
//       x_s > x_crest where M(supercritical root with H_c) = M(subcritical root with H_out), with the subcritical
//       root with H_out from x_s to L (TranscriticalShock). Otherwise the flow leaves supercritical
//       (TranscriticalNoShock) and the exact outflow depth is the supercritical root with H_c at L.
//   A supercritical d_out (or NaN: not given) is not a downstream control: a supercritical outlet imposes nothing.
//   (SWASHES tests H_out >= H_c without checking d_out >= d_c; the two agree on every case with d_out >= d_c.)
//   A supercritical inflow whose head does not clear the crest falls through to (b)/(c), as in SWASHES.
//   The classification assumes a single crest: z non-decreasing up to x_crest and non-increasing after it.
// DESIGN (g = 9.81, bump 0.2 (1 - (x - 10)^2/4) on 8 < x < 12 in a 25 m channel): q = 4.42 with d_out = 2 m ->
// crest depth 1.7073 m; q = 1.53 -> d_c = 0.6203 m at the crest; q = 0.18, d_out = 0.33 m -> shock at 11.6656 m,
// 0.07597 -> 0.25932 m. In the paper's 10 m channel (bump centred at 5 m) the same shock sits at 6.6656 m.
//
// Depths are above the local bed; velocities are q/d; at(x, t) ignores t (the solutions are steady).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "reference/reference_solution.hpp"
#include "scene/scene.hpp"

namespace swesph {

// d_c = (q^2/g)^(1/3) [m].
double critical_depth_m(double discharge_m2_per_s, double gravity_m_per_s2);
// E = d + q^2/(2 g d^2) [m], energy above the local bed.
double specific_energy_m(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2);

enum class FlowBranch { Subcritical, Supercritical };

// Root of d + q^2/(2 g d^2) = E on the given branch. E = E(d_c) returns d_c; E below it throws std::domain_error.
// q = 0: the subcritical root is E (still water), the supercritical one 0 (dry).
double bernoulli_depth_m(double discharge_m2_per_s, double specific_energy_m, FlowBranch branch,
                         double gravity_m_per_s2);
// M = q^2/(g d) + d^2/2 [m^2].
double momentum_function_m2(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2);
// Froude number q/(d sqrt(g d)) (absolute value).
double froude_number(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2);
// Belanger d2/d1 = (sqrt(1 + 8 Fr^2) - 1)/2.
double belanger_depth_ratio(double froude);
// The depth with the same momentum function on the other branch: d * belanger_depth_ratio(Fr(d)).
double conjugate_depth_m(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2);

// Height dz of the upward step that carries (d1, u1) upstream to depth d2 on the step, u2 = d1 u1/d2, by the closure
// above. Negative means a downward step. Throws std::invalid_argument for non-positive depths and std::domain_error
// when the momentum closure has no real step (d2^2 + 2 q (u2 - u1)/g < 0).
double steady_step_height_m(double inflow_depth_m, double inflow_velocity_m_per_s, double outflow_depth_m,
                            StepClosure closure, double gravity_m_per_s2);

// Piecewise-constant steady flow over an upward step at x_step: (d_in, u_in) for x < x_step, (d_out, q/d_out) on the
// step (x >= x_step), with the step height from steady_step_height_m.
class SteadyStep final : public ReferenceSolution {
 public:
  SteadyStep(double inflow_depth_m, double inflow_velocity_m_per_s, double outflow_depth_m, double step_position_m,
             StepClosure closure, double gravity_m_per_s2 = 9.81);

  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;
  double bed_elevation_m(double x_m) const;

  double step_height_m() const { return step_height_m_; }
  double step_position_m() const { return step_position_m_; }
  double discharge_m2_per_s() const { return discharge_m2_per_s_; }
  double inflow_depth_m() const { return inflow_depth_m_; }
  double inflow_velocity_m_per_s() const { return inflow_velocity_m_per_s_; }
  double outflow_depth_m() const { return outflow_depth_m_; }
  double outflow_velocity_m_per_s() const { return discharge_m2_per_s_ / outflow_depth_m_; }
  StepClosure closure() const { return closure_; }

 private:
  double inflow_depth_m_;
  double inflow_velocity_m_per_s_;
  double outflow_depth_m_;
  double step_position_m_;
  StepClosure closure_;
  double discharge_m2_per_s_;
  double step_height_m_;
};

enum class SteadyRegime { Subcritical, Supercritical, TranscriticalNoShock, TranscriticalShock };

// Steady frictionless flow of discharge q over the bed z(x) on [0, length], classified as above.
// inflow_depth_m: used only if supercritical; NaN = not given. outflow_depth_m: a downstream control only if
// subcritical; NaN = not given. crest_position_m: the highest bed point; if absent, found by sampling z at 20001
// points on [0, length] and refining the best one with Brent's method.
class SteadyBedFlow final : public ReferenceSolution {
 public:
  SteadyBedFlow(double discharge_m2_per_s, std::function<double(double)> bed_elevation_m, double length_m,
                double inflow_depth_m, double outflow_depth_m, double gravity_m_per_s2 = 9.81,
                std::optional<double> crest_position_m = std::nullopt);

  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;
  double bed_elevation_m(double x_m) const { return bed_elevation_m_(x_m); }

  SteadyRegime regime() const { return regime_; }
  double discharge_m2_per_s() const { return discharge_m2_per_s_; }
  double critical_depth_m() const { return critical_depth_m_; }
  double crest_position_m() const { return crest_position_m_; }
  double crest_elevation_m() const { return crest_elevation_m_; }
  // H_c = z_crest + E(d_c): the head of critical flow at the crest.
  double critical_head_m() const { return critical_head_m_; }
  // H_in, H_out from the given depths (NaN where a depth is not given).
  double inflow_head_m() const { return inflow_head_m_; }
  double outflow_head_m() const { return outflow_head_m_; }
  // Total head d + q^2/(2 g d^2) + z of the exact solution at x (the head of the branch that holds there).
  double head_m(double x_m) const;
  // Stationary shock (NaN unless regime() is TranscriticalShock): position and the depths on either side.
  double shock_position_m() const { return shock_position_m_; }
  double depth_before_shock_m() const { return depth_before_shock_m_; }
  double depth_after_shock_m() const { return depth_after_shock_m_; }
  double length_m() const { return length_m_; }

 private:
  double depth_on_branch_m(double head_m, double x_m, FlowBranch branch) const;

  double discharge_m2_per_s_;
  std::function<double(double)> bed_elevation_m_;
  double length_m_;
  double gravity_m_per_s2_;
  double critical_depth_m_ = 0.0;
  double crest_position_m_ = 0.0;
  double crest_elevation_m_ = 0.0;
  double critical_head_m_ = 0.0;
  double inflow_head_m_ = 0.0;
  double outflow_head_m_ = 0.0;
  SteadyRegime regime_ = SteadyRegime::Subcritical;
  double shock_position_m_ = 0.0;
  double depth_before_shock_m_ = 0.0;
  double depth_after_shock_m_ = 0.0;
};

// Frictionless hydraulic jump standing at x_jump on a flat bed: supercritical (d1, u1) for x < x_jump, the Belanger
// conjugate d2 = d1 (sqrt(1 + 8 Fr1^2) - 1)/2 with u2 = q/d2 for x >= x_jump. Head lost in the jump:
// (d2 - d1)^3/(4 d1 d2) (Chow 1959, eq. 15-6).
class StationaryJump final : public ReferenceSolution {
 public:
  StationaryJump(double upstream_depth_m, double upstream_velocity_m_per_s, double jump_position_m,
                 double gravity_m_per_s2 = 9.81);

  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;

  double jump_position_m() const { return jump_position_m_; }
  double discharge_m2_per_s() const { return upstream_depth_m_ * upstream_velocity_m_per_s_; }
  double upstream_depth_m() const { return upstream_depth_m_; }
  double upstream_velocity_m_per_s() const { return upstream_velocity_m_per_s_; }
  double upstream_froude() const { return upstream_froude_; }
  double downstream_depth_m() const { return downstream_depth_m_; }
  double downstream_velocity_m_per_s() const { return discharge_m2_per_s() / downstream_depth_m_; }
  double head_loss_m() const;

 private:
  double upstream_depth_m_;
  double upstream_velocity_m_per_s_;
  double jump_position_m_;
  double upstream_froude_ = 0.0;
  double downstream_depth_m_ = 0.0;
};

}  // namespace swesph
