// Ritter (1892) dry-bed dam break; the formulas are in ritter_dam_break.hpp.
#include "reference/ritter_dam_break.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/rarefaction_fan.hpp"

namespace swesph {

RitterDamBreak::RitterDamBreak(double upstream_depth_m, double dam_position_m, double gravity_m_per_s2)
    : upstream_depth_m_(upstream_depth_m),
      dam_position_m_(dam_position_m),
      gravity_m_per_s2_(gravity_m_per_s2),
      upstream_celerity_m_per_s_(std::sqrt(gravity_m_per_s2 * upstream_depth_m)) {
  if (!(upstream_depth_m > 0.0) || !(gravity_m_per_s2 > 0.0) || !std::isfinite(dam_position_m)) {
    throw std::invalid_argument("RitterDamBreak: upstream depth and gravity must be positive, dam position finite");
  }
}

FlowState RitterDamBreak::at(double x_m, double t_s) const {
  if (t_s <= 0.0) {  // initial state; the dam site itself counts as upstream (still water against the gate)
    return x_m <= dam_position_m_ ? FlowState{upstream_depth_m_, 0.0} : FlowState{0.0, 0.0};
  }
  const double c0 = upstream_celerity_m_per_s_;
  const double similarity_m_per_s = (x_m - dam_position_m_) / t_s;  // xi = (x - x_dam)/t
  if (similarity_m_per_s <= -c0) return {upstream_depth_m_, 0.0};
  if (similarity_m_per_s > 2.0 * c0) return {0.0, 0.0};
  return rarefaction_fan(similarity_m_per_s, c0, gravity_m_per_s2_);
}

std::string RitterDamBreak::name() const { return "Ritter dry-bed dam break"; }

double RitterDamBreak::front_position_m(double t_s) const {
  return dam_position_m_ + 2.0 * upstream_celerity_m_per_s_ * std::max(t_s, 0.0);
}

double RitterDamBreak::valid_until_s(double upstream_wall_x_m) const {
  if (!(upstream_wall_x_m < dam_position_m_)) {
    throw std::invalid_argument("RitterDamBreak::valid_until_s: the wall must lie upstream of the dam");
  }
  return (dam_position_m_ - upstream_wall_x_m) / upstream_celerity_m_per_s_;
}

}  // namespace swesph
