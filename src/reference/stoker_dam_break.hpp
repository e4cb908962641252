// Dam break onto a wet, flat, frictionless bed: Stoker (1957).
//
// Left still water d_L, right still water d_R < d_L, dam at x_dam; c = sqrt(g d). The wave is a left rarefaction,
// a constant intermediate state (d_m, u_m), and a right-running shock. The intermediate depth solves
//   2 (c_L - c_m) = (d_m - d_R) sqrt(g (d_m + d_R) / (2 d_m d_R)),   c_m = sqrt(g d_m)
// (the left side is the rarefaction's Riemann invariant u + 2c, the right side the shock's Rankine-Hugoniot
// relation), then u_m = 2 (c_L - c_m) and the shock speed S = d_m u_m / (d_m - d_R) (mass across the shock).
// With xi = (x - x_dam)/t:
//   xi <= -c_L             : (d_L, 0)
//   -c_L < xi <= u_m - c_m : d = (2 c_L - xi)^2/(9 g), u = 2 (xi + c_L)/3
//   u_m - c_m < xi <= S    : (d_m, u_m)
//   xi > S                 : (d_R, 0)
// d_R = 0 is Ritter's case (RitterDamBreak); it is refused here because the shock relation is singular there.
#pragma once

#include "reference/reference_solution.hpp"

namespace swesph {

class StokerDamBreak final : public ReferenceSolution {
 public:
  StokerDamBreak(double upstream_depth_m, double downstream_depth_m, double dam_position_m,
                 double gravity_m_per_s2 = 9.81);

  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;

  double intermediate_depth_m() const { return intermediate_depth_m_; }
  double intermediate_velocity_m_per_s() const { return intermediate_velocity_m_per_s_; }
  double shock_speed_m_per_s() const { return shock_speed_m_per_s_; }
  double shock_position_m(double t_s) const;

  double upstream_depth_m() const { return upstream_depth_m_; }
  double downstream_depth_m() const { return downstream_depth_m_; }
  double dam_position_m() const { return dam_position_m_; }

 private:
  double upstream_depth_m_;
  double downstream_depth_m_;
  double dam_position_m_;
  double gravity_m_per_s2_;
  double intermediate_depth_m_ = 0.0;
  double intermediate_velocity_m_per_s_ = 0.0;
  double shock_speed_m_per_s_ = 0.0;
};

}  // namespace swesph
