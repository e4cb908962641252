// Dam break over an upward step; wave structure, closures and solution strategy are in step_dam_break.hpp.
//
// Why nested bisection rather than 2x2 Newton: every inner and outer function is monotone or sign-bracketed on a
// known interval, so bisection cannot wander onto the wrong (supercritical) branch, whatever the depths; ~50
// halvings per level reach 1e-14 relative, and the solve runs once per construction.
#include "reference/step_dam_break.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/rarefaction_fan.hpp"

namespace swesph {

namespace {

constexpr double kRelativeTolerance = 1e-14;
constexpr int kMaxHalvings = 200;

// Root of a continuous function with function(low) and function(high) of opposite sign (or zero).
template <typename Function>
double bisect(Function function, double low, double high) {
  double value_low = function(low);
  for (int halving = 0; halving < kMaxHalvings; ++halving) {
    const double middle = 0.5 * (low + high);
    if (high - low <= kRelativeTolerance * std::max(std::abs(low), std::abs(high))) return middle;
    const double value_middle = function(middle);
    if (value_middle == 0.0) return middle;
    if ((value_middle > 0.0) == (value_low > 0.0)) {
      low = middle;
      value_low = value_middle;
    } else {
      high = middle;
    }
  }
  return 0.5 * (low + high);
}

// Velocity behind a shock running into still water of depth still_depth_m, given the depth behind it:
// u = (d - d_R) sqrt(g (d + d_R)/(2 d d_R)).
double velocity_behind_shock_m_per_s(double depth_m, double still_depth_m, double gravity_m_per_s2) {
  return (depth_m - still_depth_m) *
         std::sqrt(gravity_m_per_s2 * (depth_m + still_depth_m) / (2.0 * depth_m * still_depth_m));
}

// Depth behind the shock that carries unit discharge q [m^2/s]; d u(d) increases monotonically from 0 at d_R.
double depth_behind_shock_for_discharge_m(double discharge_m2_per_s, double still_depth_m, double gravity_m_per_s2) {
  const auto discharge_mismatch = [&](double depth_m) {
    return depth_m * velocity_behind_shock_m_per_s(depth_m, still_depth_m, gravity_m_per_s2) - discharge_m2_per_s;
  };
  if (discharge_m2_per_s <= 0.0) return still_depth_m;
  double upper_m = 2.0 * still_depth_m;
  while (discharge_mismatch(upper_m) < 0.0) upper_m *= 2.0;  // terminates: d u(d) grows like d^2
  return bisect(discharge_mismatch, still_depth_m, upper_m);
}

}  // namespace

StepDamBreak::StepDamBreak(double upstream_depth_m, double downstream_depth_m, double step_position_m,
                           double step_height_m, StepClosure closure, double gravity_m_per_s2)
    : upstream_depth_m_(upstream_depth_m),
      downstream_depth_m_(downstream_depth_m),
      step_position_m_(step_position_m),
      step_height_m_(step_height_m),
      closure_(closure),
      gravity_m_per_s2_(gravity_m_per_s2) {
  if (!(gravity_m_per_s2 > 0.0) || !std::isfinite(step_position_m) || !(step_height_m >= 0.0)) {
    throw std::invalid_argument("StepDamBreak: gravity must be positive, step position finite, step height >= 0");
  }
  if (!(downstream_depth_m > 0.0)) {
    throw std::invalid_argument("StepDamBreak: the bed over the step must be wet (downstream depth > 0)");
  }
  if (!(upstream_depth_m > downstream_depth_m + step_height_m)) {
    throw std::invalid_argument(
        "StepDamBreak: the upstream surface must stand above the downstream surface (d0 > d_R + dz)");
  }

  const double g = gravity_m_per_s2;
  const double upstream_celerity = std::sqrt(g * upstream_depth_m);
  const auto rarefaction_velocity = [&](double depth_m) {  // u1 = 2 (c0 - c1)
    return 2.0 * (upstream_celerity - std::sqrt(g * depth_m));
  };

  // Residual of the step closure as a function of the depth d1 upstream of the step.
  const auto closure_residual = [&](double depth_upstream_m) {
    const double velocity_upstream = rarefaction_velocity(depth_upstream_m);
    const double discharge = depth_upstream_m * velocity_upstream;
    const double depth_step_m = depth_behind_shock_for_discharge_m(discharge, downstream_depth_m, g);
    const double velocity_step = velocity_behind_shock_m_per_s(depth_step_m, downstream_depth_m, g);
    if (closure == StepClosure::Energy) {
      const double head_upstream_m = depth_upstream_m + velocity_upstream * velocity_upstream / (2.0 * g);
      const double head_step_m = depth_step_m + velocity_step * velocity_step / (2.0 * g) + step_height_m;
      return head_upstream_m - head_step_m;
    }
    // Hydrostatic pressure of the upstream water on the step face, over the face's wetted height min(dz, d1).
    const double submerged_above_step_m = std::max(depth_upstream_m - step_height_m, 0.0);
    const double face_force =
        0.5 * g * (depth_upstream_m * depth_upstream_m - submerged_above_step_m * submerged_above_step_m);
    const double momentum_upstream =
        depth_upstream_m * velocity_upstream * velocity_upstream + 0.5 * g * depth_upstream_m * depth_upstream_m;
    const double momentum_step = depth_step_m * velocity_step * velocity_step + 0.5 * g * depth_step_m * depth_step_m;
    return momentum_upstream - face_force - momentum_step;
  };

  // Subcritical branch of the rarefaction: c1 from 2 c0/3 (critical, d1 = 4 d0/9) to c0 (d1 = d0). At d1 = d0 the
  // residual is positive (checked above: upstream surface higher); it must be non-positive at the critical end.
  const double critical_depth_m = 4.0 * upstream_depth_m / 9.0;
  if (closure_residual(critical_depth_m) > 0.0) {
    throw std::invalid_argument(
        "StepDamBreak: no subcritical state upstream of the step; the flow is critical at the step and this "
        "wave structure does not apply");
  }
  const double depth_upstream_m = bisect(closure_residual, critical_depth_m, upstream_depth_m);
  const double velocity_upstream = rarefaction_velocity(depth_upstream_m);
  const double depth_step_m =
      depth_behind_shock_for_discharge_m(depth_upstream_m * velocity_upstream, downstream_depth_m, g);
  const double velocity_step = velocity_behind_shock_m_per_s(depth_step_m, downstream_depth_m, g);
  if (!(velocity_step < std::sqrt(g * depth_step_m))) {
    throw std::invalid_argument(
        "StepDamBreak: the flow on the step would be supercritical; this wave structure does not apply");
  }

  upstream_intermediate_depth_m_ = depth_upstream_m;
  upstream_intermediate_velocity_m_per_s_ = velocity_upstream;
  step_intermediate_depth_m_ = depth_step_m;
  step_intermediate_velocity_m_per_s_ = velocity_step;
  shock_speed_m_per_s_ = depth_step_m * velocity_step / (depth_step_m - downstream_depth_m);
}

FlowState StepDamBreak::at(double x_m, double t_s) const {
  if (t_s <= 0.0) {
    return {x_m < step_position_m_ ? upstream_depth_m_ : downstream_depth_m_, 0.0};
  }
  const double upstream_celerity = std::sqrt(gravity_m_per_s2_ * upstream_depth_m_);
  const double intermediate_celerity = std::sqrt(gravity_m_per_s2_ * upstream_intermediate_depth_m_);
  const double similarity_m_per_s = (x_m - step_position_m_) / t_s;  // xi = (x - x_step)/t
  if (similarity_m_per_s <= -upstream_celerity) return {upstream_depth_m_, 0.0};
  if (similarity_m_per_s <= upstream_intermediate_velocity_m_per_s_ - intermediate_celerity) {
    return rarefaction_fan(similarity_m_per_s, upstream_celerity, gravity_m_per_s2_);
  }
  if (similarity_m_per_s < 0.0) return {upstream_intermediate_depth_m_, upstream_intermediate_velocity_m_per_s_};
  if (similarity_m_per_s <= shock_speed_m_per_s_) {
    return {step_intermediate_depth_m_, step_intermediate_velocity_m_per_s_};
  }
  return {downstream_depth_m_, 0.0};
}

std::string StepDamBreak::name() const {
  return closure_ == StepClosure::Energy ? "dam break over a step (energy closure)"
                                         : "dam break over a step (momentum closure)";
}

double StepDamBreak::bed_elevation_m(double x_m) const { return x_m < step_position_m_ ? 0.0 : step_height_m_; }

double StepDamBreak::shock_position_m(double t_s) const {
  return step_position_m_ + shock_speed_m_per_s_ * std::max(t_s, 0.0);
}

}  // namespace swesph
