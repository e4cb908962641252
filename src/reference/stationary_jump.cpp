// Frictionless stationary hydraulic jump on a flat bed; the equations are in stationary_jump.hpp.
#include "reference/stationary_jump.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "reference/open_channel_relations.hpp"

namespace swesph {

StationaryJump::StationaryJump(double upstream_depth_m, double upstream_velocity_m_per_s, double jump_position_m,
                               double gravity_m_per_s2)
    : upstream_depth_m_(upstream_depth_m),
      upstream_velocity_m_per_s_(upstream_velocity_m_per_s),
      jump_position_m_(jump_position_m) {
  detail::require_positive_gravity(gravity_m_per_s2, "StationaryJump");
  if (!(upstream_depth_m > 0.0) || !(upstream_velocity_m_per_s > 0.0) || !std::isfinite(jump_position_m)) {
    throw std::invalid_argument(
        "StationaryJump: upstream depth and velocity must be positive (flow in +x), the position finite");
  }
  upstream_froude_ = froude_number(upstream_depth_m, discharge_m2_per_s(), gravity_m_per_s2);
  if (!(upstream_froude_ > 1.0)) {
    throw std::invalid_argument(
        fmt::format("StationaryJump: the upstream flow must be supercritical (Froude {:.6g} <= 1)", upstream_froude_));
  }
  downstream_depth_m_ = upstream_depth_m * belanger_depth_ratio(upstream_froude_);
}

FlowState StationaryJump::at(double x_m, double /*t_s: the solution is steady*/) const {
  if (x_m < jump_position_m_) return {upstream_depth_m_, upstream_velocity_m_per_s_};
  return {downstream_depth_m_, downstream_velocity_m_per_s()};
}

std::string StationaryJump::name() const { return "stationary hydraulic jump (Belanger)"; }

double StationaryJump::head_loss_m() const {
  const double rise_m = downstream_depth_m_ - upstream_depth_m_;
  return rise_m * rise_m * rise_m / (4.0 * upstream_depth_m_ * downstream_depth_m_);
}

}  // namespace swesph
