// Stoker wet-bed dam break; the wave structure and the intermediate-state equation are in stoker_dam_break.hpp.
//
// The residual f(d_m) = 2 (c_L - c_m) - (d_m - d_R) sqrt(g (d_m + d_R)/(2 d_m d_R)) is strictly decreasing on
// [d_R, d_L], positive at d_R and negative at d_L, so the root is bracketed there and unique. Newton converges in a
// handful of steps from the bracket midpoint; each step is kept inside the shrinking bracket (bisection otherwise),
// so the solve cannot diverge for any depth ratio, down to the tiny ratios where f is steep near d_R.
#include "reference/stoker_dam_break.hpp"

#include <cmath>
#include <stdexcept>

#include "reference/rarefaction_fan.hpp"

namespace swesph {

namespace {

struct ResidualAndSlope {
  double value;
  double slope_per_m;
};

// f(d_m) and df/dd_m for the intermediate-state equation.
ResidualAndSlope intermediate_state_residual(double depth_m, double upstream_depth_m, double downstream_depth_m,
                                             double gravity_m_per_s2) {
  const double upstream_celerity = std::sqrt(gravity_m_per_s2 * upstream_depth_m);
  const double celerity = std::sqrt(gravity_m_per_s2 * depth_m);
  // w = g (d_m + d_R)/(2 d_m d_R) = g/(2 d_R) + g/(2 d_m)
  const double shock_factor = gravity_m_per_s2 * (depth_m + downstream_depth_m) / (2.0 * depth_m * downstream_depth_m);
  const double shock_factor_slope = -gravity_m_per_s2 / (2.0 * depth_m * depth_m);
  const double root_factor = std::sqrt(shock_factor);
  const double jump_m = depth_m - downstream_depth_m;
  const double value = 2.0 * (upstream_celerity - celerity) - jump_m * root_factor;
  const double slope = -gravity_m_per_s2 / celerity - root_factor - jump_m * shock_factor_slope / (2.0 * root_factor);
  return {value, slope};
}

}  // namespace

StokerDamBreak::StokerDamBreak(double upstream_depth_m, double downstream_depth_m, double dam_position_m,
                               double gravity_m_per_s2)
    : upstream_depth_m_(upstream_depth_m),
      downstream_depth_m_(downstream_depth_m),
      dam_position_m_(dam_position_m),
      gravity_m_per_s2_(gravity_m_per_s2) {
  if (!(gravity_m_per_s2 > 0.0) || !std::isfinite(dam_position_m)) {
    throw std::invalid_argument("StokerDamBreak: gravity must be positive and the dam position finite");
  }
  if (!(downstream_depth_m > 0.0) || !(downstream_depth_m < upstream_depth_m)) {
    throw std::invalid_argument(
        "StokerDamBreak: need 0 < downstream depth < upstream depth (use RitterDamBreak for a dry bed)");
  }

  // Bracketed Newton on [d_R, d_L]: f(d_R) > 0 > f(d_L).
  double low_m = downstream_depth_m;
  double high_m = upstream_depth_m;
  double depth_m = 0.5 * (low_m + high_m);
  constexpr double relative_tolerance = 1e-14;
  constexpr int max_iterations = 200;  // bisection alone needs ~50 halvings to reach 1e-14 of d_L
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const auto residual = intermediate_state_residual(depth_m, upstream_depth_m, downstream_depth_m, gravity_m_per_s2);
    if (residual.value == 0.0) break;
    if (residual.value > 0.0) {
      low_m = depth_m;
    } else {
      high_m = depth_m;
    }
    double next_m = depth_m - residual.value / residual.slope_per_m;
    if (!(next_m > low_m && next_m < high_m)) next_m = 0.5 * (low_m + high_m);  // Newton left the bracket
    const double change_m = std::abs(next_m - depth_m);
    depth_m = next_m;
    if (change_m <= relative_tolerance * upstream_depth_m || high_m - low_m <= relative_tolerance * upstream_depth_m) {
      break;
    }
  }

  intermediate_depth_m_ = depth_m;
  intermediate_velocity_m_per_s_ =
      2.0 * (std::sqrt(gravity_m_per_s2 * upstream_depth_m) - std::sqrt(gravity_m_per_s2 * depth_m));
  shock_speed_m_per_s_ = depth_m * intermediate_velocity_m_per_s_ / (depth_m - downstream_depth_m);
}

FlowState StokerDamBreak::at(double x_m, double t_s) const {
  if (t_s <= 0.0) {  // initial state; the dam site itself counts as upstream
    return {x_m <= dam_position_m_ ? upstream_depth_m_ : downstream_depth_m_, 0.0};
  }
  const double upstream_celerity = std::sqrt(gravity_m_per_s2_ * upstream_depth_m_);
  const double intermediate_celerity = std::sqrt(gravity_m_per_s2_ * intermediate_depth_m_);
  const double similarity_m_per_s = (x_m - dam_position_m_) / t_s;  // xi = (x - x_dam)/t
  if (similarity_m_per_s <= -upstream_celerity) return {upstream_depth_m_, 0.0};
  if (similarity_m_per_s <= intermediate_velocity_m_per_s_ - intermediate_celerity) {
    return rarefaction_fan(similarity_m_per_s, upstream_celerity, gravity_m_per_s2_);
  }
  if (similarity_m_per_s <= shock_speed_m_per_s_) return {intermediate_depth_m_, intermediate_velocity_m_per_s_};
  return {downstream_depth_m_, 0.0};
}

std::string StokerDamBreak::name() const { return "Stoker wet-bed dam break"; }

double StokerDamBreak::shock_position_m(double t_s) const {
  return dam_position_m_ + shock_speed_m_per_s_ * (t_s > 0.0 ? t_s : 0.0);
}

}  // namespace swesph
