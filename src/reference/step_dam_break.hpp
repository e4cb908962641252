// Dam break over an upward bed step, the dam standing on the step edge.
//
// Bed 0 with still water d0 for x < x_step; bed dz with still water d_R > 0 (depth above the step) for x >= x_step.
// The exact solution (SWASHES, Delestre et al. 2013; Han & Warnecke 2014; Alcrudo & Benkhaldoun 2001) is
// self-similar in xi = (x - x_step)/t:
//   xi <= -c0              : (d0, 0)                                   c0 = sqrt(g d0)
//   -c0 < xi <= u1 - c1    : rarefaction, d = (2 c0 - xi)^2/(9 g), u = 2 (xi + c0)/3
//   u1 - c1 < xi < 0       : (d1, u1), with u1 = 2 (c0 - c1)          (Riemann invariant u + 2c through the fan)
//   0 <= xi <= S           : (d2, u2) on the step                      (stationary jump at the step edge)
//   xi > S                 : (d_R, 0)
// Shock into the still water (Rankine-Hugoniot): u2 = (d2 - d_R) sqrt(g (d2 + d_R)/(2 d2 d_R)), S = d2 u2/(d2 - d_R).
// Across the stationary step, mass d1 u1 = d2 u2 = q, plus one closure:
//   Energy   (SWASHES; Han & Warnecke 2014):       d1 + u1^2/(2g) = d2 + u2^2/(2g) + dz
//   Momentum (Alcrudo & Benkhaldoun 2001; Bernetti, Titarev & Toro 2008): the step face, of height dz, carries the
//            hydrostatic pressure of the upstream water, force g dz (d1 - dz/2) per unit width, so
//            d1 u1^2 + g d1^2/2 - g dz (d1 - dz/2) = d2 u2^2 + g d2^2/2,
//            i.e. d1 u1^2 + g (d1 - dz)^2/2 = d2 u2^2 + g d2^2/2 (momentum flux measured above the step top).
//            This face-force form is the one that reproduces data/DESIGN.md's values (d1 = 3.11268, d2 = 1.88854,
//            S = 5.17274 for 4 m | 1 m over a 1 m step); other plausible forms do not: g dz (d1 + d2)/2 gives
//            d1 = 3.08561, g dz d1 gives 3.25085, g dz (d2 + dz/2) gives 3.06677.
// Solved as nested 1D bracketed problems in d1 on the subcritical branch [4 d0/9, d0] (c1 >= 2 c0/3, so q(d1) is
// monotone there): q = d1 u1 -> d2 from the shock's discharge d2 u2(d2) = q (monotone in d2 > d_R) -> residual of
// the closure. Only the subcritical-on-both-sides structure above is handled; anything else throws.
// Depths are above the local bed: bed_elevation_m(x) is 0 upstream of the step and dz on it.
#pragma once

#include "reference/reference_solution.hpp"
#include "scene/scene.hpp"

namespace swesph {

class StepDamBreak final : public ReferenceSolution {
 public:
  StepDamBreak(double upstream_depth_m, double downstream_depth_m, double step_position_m, double step_height_m,
               StepClosure closure, double gravity_m_per_s2 = 9.81);

  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;
  double bed_elevation_m(double x_m) const;

  // State between the rarefaction tail and the step (bed 0).
  double upstream_intermediate_depth_m() const { return upstream_intermediate_depth_m_; }
  double upstream_intermediate_velocity_m_per_s() const { return upstream_intermediate_velocity_m_per_s_; }
  // State between the step and the shock (on the step; depth above the step top).
  double step_intermediate_depth_m() const { return step_intermediate_depth_m_; }
  double step_intermediate_velocity_m_per_s() const { return step_intermediate_velocity_m_per_s_; }
  double shock_speed_m_per_s() const { return shock_speed_m_per_s_; }
  double shock_position_m(double t_s) const;
  StepClosure closure() const { return closure_; }

 private:
  double upstream_depth_m_;
  double downstream_depth_m_;
  double step_position_m_;
  double step_height_m_;
  StepClosure closure_;
  double gravity_m_per_s2_;
  double upstream_intermediate_depth_m_ = 0.0;
  double upstream_intermediate_velocity_m_per_s_ = 0.0;
  double step_intermediate_depth_m_ = 0.0;
  double step_intermediate_velocity_m_per_s_ = 0.0;
  double shock_speed_m_per_s_ = 0.0;
};

}  // namespace swesph
