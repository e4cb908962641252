// Frictionless hydraulic jump standing on a flat bed (Belanger), per unit width, q = d1 u1 (relations in
// open_channel_relations.hpp):
//   momentum function    M(d) = q^2/(g d) + d^2/2, conserved across a stationary shock on a flat bed
//                        (Rankine-Hugoniot)
//   Belanger (conjugate) d2/d1 = (sqrt(1 + 8 Fr1^2) - 1)/2, Fr1 = q/(d1 sqrt(g d1)), the nontrivial root of
//                        M(d1) = M(d2)
//   head loss            (d2 - d1)^3/(4 d1 d2) (Chow 1959, eq. 15-6)
// Sources: Chow (1959) Open-Channel Hydraulics, ch. 3 and 15; Henderson (1966) Open Channel Flow, ch. 2-3.
//
// Depths are above the local bed; velocities are q/d; at(x, t) ignores t (the solution is steady).
#pragma once

#include <string>

#include "reference/reference_solution.hpp"

namespace swesph {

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
