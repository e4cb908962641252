// Dam break onto a dry, flat, frictionless bed: Ritter (1892).
//
// Upstream still water of depth d0 at x < x_dam, dry bed beyond; c0 = sqrt(g d0). With xi = (x - x_dam)/t:
//   xi <= -c0          : d = d0,                        u = 0            (undisturbed)
//   -c0 < xi <= 2 c0   : d = (2 c0 - xi)^2 / (9 g),     u = 2 (xi + c0)/3 (centred rarefaction)
//   xi > 2 c0          : d = 0,                         u = 0            (dry)
// So the front runs at 2 c0, the dam site holds d = 4 d0/9 and u = 2 c0/3 for all t > 0, and the rarefaction head
// runs upstream at c0. The solution assumes an infinite reservoir: a closed upstream wall reflects the head, after
// which the formula no longer holds (valid_until_s).
#pragma once

#include "reference/reference_solution.hpp"

namespace swesph {

class RitterDamBreak final : public ReferenceSolution {
 public:
  RitterDamBreak(double upstream_depth_m, double dam_position_m, double gravity_m_per_s2 = 9.81);

  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;

  // Wet/dry front position x_dam + 2 c0 t [m].
  double front_position_m(double t_s) const;
  // Time [s] at which the rarefaction head (speed c0 upstream) reaches a wall at upstream_wall_x_m; after it the
  // reflected wave makes the formula wrong. Throws if the wall is not upstream of the dam.
  double valid_until_s(double upstream_wall_x_m) const;

  double upstream_depth_m() const { return upstream_depth_m_; }
  double dam_position_m() const { return dam_position_m_; }
  double upstream_celerity_m_per_s() const { return upstream_celerity_m_per_s_; }

 private:
  double upstream_depth_m_;
  double dam_position_m_;
  double gravity_m_per_s2_;
  double upstream_celerity_m_per_s_;  // c0 = sqrt(g d0)
};

}  // namespace swesph
