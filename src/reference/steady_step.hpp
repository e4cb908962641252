// Steady frictionless flow over an upward step (data/DESIGN.md section 4).
//
// Mass d1 u1 = d2 u2 = q over an upward step of height dz, plus a closure (steady_step_height_m,
// open_channel_relations.hpp):
//   Energy    d1 + u1^2/(2g) = d2 + u2^2/(2g) + dz
//   Momentum  d1 u1^2 + g (d1 - dz)^2/2 = d2 u2^2 + g d2^2/2 (the step face carries the upstream hydrostatic
//             pressure; the same face-force form as step_dam_break.hpp, which reproduces DESIGN.md's values)
//   DESIGN: inflow 3.4 m at 1.419 m/s, outflow 3.27 m -> dz = 0.1217 m (energy), 0.1215 m (momentum).
//
// Depths are above the local bed; velocities are q/d; at(x, t) ignores t (the solution is steady).
#pragma once

#include <string>

#include "reference/reference_solution.hpp"
#include "scene/scene.hpp"

namespace swesph {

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

}  // namespace swesph
