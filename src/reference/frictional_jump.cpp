// Steady frictional hydraulic jump; the equations, method and check case are in frictional_jump.hpp.
//
// Why step-by-step control instead of integrate_adaptive over the reach: the right-hand side is singular at the
// critical depth, where a profile ends. Each trial step that lands on the wrong side of (or within a relative 1e-6
// of) the critical depth, or returns a non-finite depth, is refused and retried at half the length; the profile
// ends once the refused step is shorter than 1e-13 of the reach. Dormand-Prince is FSAL: the derivative is passed
// in and out explicitly so that a refused step leaves no stale state in the stepper.
#include "reference/frictional_jump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace swesph {

namespace {

namespace odeint = boost::numeric::odeint;

constexpr double kIntegrationTolerance = 1e-12;  // relative and absolute, per step
constexpr double kCriticalMargin = 1e-6;         // a profile ends this close (relative) to the critical depth
constexpr double kShortestStepFraction = 1e-13;  // of the reach: the end of a profile
constexpr int kMaxSteps = 1000000;
constexpr int kJumpSamples = 2000;

using Stepper = odeint::runge_kutta_dopri5<double>;

}  // namespace

FrictionalJump::FrictionalJump(const FrictionalJumpSpec& spec) : spec_(spec) {
  const double g = spec.gravity_m_per_s2;
  if (!(g > 0.0) || !(spec.discharge_m3_per_s > 0.0) || !(spec.width_m > 0.0) || !(spec.manning_n >= 0.0) ||
      !(spec.bed_slope >= 0.0)) {
    throw std::invalid_argument(
        "FrictionalJump: gravity, discharge and width must be positive, Manning n and bed slope non-negative");
  }
  if (!(spec.outflow_position_m > spec.inflow_position_m) || !std::isfinite(spec.outflow_position_m) ||
      !std::isfinite(spec.inflow_position_m)) {
    throw std::invalid_argument("FrictionalJump: the outflow must lie downstream of the inflow (finite positions)");
  }
  const double unit_discharge = spec.discharge_m3_per_s / spec.width_m;
  critical_depth_m_ = std::cbrt(unit_discharge * unit_discharge / g);
  if (!(spec.inflow_depth_m > 0.0) || !(spec.inflow_depth_m < critical_depth_m_)) {
    throw std::invalid_argument(fmt::format(
        "FrictionalJump: the inflow depth {:.6g} m must be supercritical (positive, below the critical {:.6g} m)",
        spec.inflow_depth_m, critical_depth_m_));
  }
  if (!(spec.tailwater_depth_m > critical_depth_m_)) {
    throw std::invalid_argument(
        fmt::format("FrictionalJump: the tailwater depth {:.6g} m must be subcritical (above the critical {:.6g} m)",
                    spec.tailwater_depth_m, critical_depth_m_));
  }

  supercritical_ = integrate_profile(spec.inflow_position_m, spec.inflow_depth_m, spec.outflow_position_m);
  subcritical_ = integrate_profile(spec.outflow_position_m, spec.tailwater_depth_m, spec.inflow_position_m);

  // The stretch both profiles cover.
  const double supercritical_end_m = supercritical_.end_m;
  const double subcritical_end_m = subcritical_.end_m;
  const double upstream_m = std::max(spec.inflow_position_m, subcritical_end_m);
  const double downstream_m = std::min(spec.outflow_position_m, supercritical_end_m);
  if (!(upstream_m < downstream_m)) {
    throw std::domain_error(fmt::format(
        "FrictionalJump: no jump forms inside the reach: the supercritical profile reaches critical depth at x = "
        "{:.6g} m, upstream of x = {:.6g} m where the tailwater profile reaches it; the two never meet",
        supercritical_end_m, subcritical_end_m));
  }
  // Momentum excess of the supercritical flow over the tailwater: positive pushes the jump downstream.
  const auto momentum_excess = [&](double x_m) {
    return momentum_function_m3(depth_on_profile_m(supercritical_, x_m)) -
           momentum_function_m3(depth_on_profile_m(subcritical_, x_m));
  };
  const double excess_upstream = momentum_excess(upstream_m);
  if (excess_upstream < 0.0) {
    if (upstream_m == spec.inflow_position_m) {
      throw std::domain_error(
          "FrictionalJump: no jump forms inside the reach: the tailwater profile carries more momentum than the "
          "inflow at x_in, so the jump is drowned (pushed upstream of x_in: a submerged jump)");
    }
    throw std::domain_error(
        "FrictionalJump: no jump forms inside the reach: the tailwater profile ends at critical depth where the "
        "supercritical flow carries less momentum than critical flow");
  }
  const double excess_downstream = momentum_excess(downstream_m);
  if (excess_downstream > 0.0) {
    if (downstream_m == spec.outflow_position_m) {
      throw std::domain_error(
          "FrictionalJump: no jump forms inside the reach: the supercritical flow carries more momentum than the "
          "tailwater all the way to x_out, so the jump is swept out of the reach downstream");
    }
    throw std::domain_error(fmt::format(
        "FrictionalJump: no jump forms inside the reach: the supercritical profile reaches critical depth at x = "
        "{:.6g} m before the tailwater can hold a jump",
        supercritical_end_m));
  }

  // First sign change from upstream, then TOMS 748 inside it.
  double low_m = upstream_m;
  double value_low = excess_upstream;
  double high_m = downstream_m;
  double value_high = excess_downstream;
  for (int i = 1; i <= kJumpSamples; ++i) {
    const double x_m = upstream_m + (downstream_m - upstream_m) * i / kJumpSamples;
    const double value = i == kJumpSamples ? excess_downstream : momentum_excess(x_m);
    if (value <= 0.0) {
      high_m = x_m;
      value_high = value;
      break;
    }
    low_m = x_m;
    value_low = value;
  }
  if (value_low == 0.0) {
    jump_position_m_ = low_m;
  } else if (value_high == 0.0) {
    jump_position_m_ = high_m;
  } else {
    std::uintmax_t iterations = 300;
    const auto bracket = boost::math::tools::toms748_solve(momentum_excess, low_m, high_m, value_low, value_high,
                                                           boost::math::tools::eps_tolerance<double>(), iterations);
    jump_position_m_ = 0.5 * (bracket.first + bracket.second);
  }
  depth_before_jump_m_ = depth_on_profile_m(supercritical_, jump_position_m_);
  depth_after_jump_m_ = depth_on_profile_m(subcritical_, jump_position_m_);
}

double FrictionalJump::momentum_function_m3(double depth_m) const {
  const double area_m2 = spec_.width_m * depth_m;
  return spec_.discharge_m3_per_s * spec_.discharge_m3_per_s / (spec_.gravity_m_per_s2 * area_m2) +
         0.5 * spec_.width_m * depth_m * depth_m;
}

double FrictionalJump::froude_number(double depth_m) const {
  const double area_m2 = spec_.width_m * depth_m;
  return spec_.discharge_m3_per_s * std::sqrt(spec_.width_m / (spec_.gravity_m_per_s2 * area_m2 * area_m2 * area_m2));
}

double FrictionalJump::friction_slope(double depth_m) const {
  const double area_m2 = spec_.width_m * depth_m;
  const double hydraulic_radius_m = area_m2 / (spec_.width_m + 2.0 * depth_m);
  const double n_q = spec_.manning_n * spec_.discharge_m3_per_s;
  return n_q * n_q / (area_m2 * area_m2 * std::pow(hydraulic_radius_m, 4.0 / 3.0));
}

double FrictionalJump::depth_gradient(double depth_m, double direction) const {
  const double area_m2 = spec_.width_m * depth_m;
  const double froude_squared = spec_.discharge_m3_per_s * spec_.discharge_m3_per_s * spec_.width_m /
                                (spec_.gravity_m_per_s2 * area_m2 * area_m2 * area_m2);
  return direction * (spec_.bed_slope - friction_slope(depth_m)) / (1.0 - froude_squared);
}

FrictionalJump::Profile FrictionalJump::integrate_profile(double start_m, double start_depth_m,
                                                          double far_end_m) const {
  const double direction = far_end_m > start_m ? 1.0 : -1.0;
  const double reach_m = std::abs(far_end_m - start_m);
  const bool supercritical = start_depth_m < critical_depth_m_;
  const double stop_depth_m = critical_depth_m_ * (supercritical ? 1.0 - kCriticalMargin : 1.0 + kCriticalMargin);
  const auto on_branch = [&](double depth_m) {
    return std::isfinite(depth_m) && depth_m > 0.0 && (supercritical ? depth_m < stop_depth_m : depth_m > stop_depth_m);
  };
  const auto system = [&](const double& depth_m, double& gradient, double /*distance_m*/) {
    gradient = depth_gradient(depth_m, direction);
  };

  Profile profile;
  profile.start_m = start_m;
  profile.direction = direction;
  profile.distance_m.push_back(0.0);
  profile.depth_m.push_back(start_depth_m);
  profile.end_m = start_m;
  if (!on_branch(start_depth_m)) return profile;  // starts within the margin of critical: nothing to integrate

  auto stepper = odeint::make_controlled(kIntegrationTolerance, kIntegrationTolerance, Stepper());
  double distance_m = 0.0;
  double depth_m = start_depth_m;
  double gradient = 0.0;
  system(depth_m, gradient, distance_m);
  double step_m = 1e-4 * reach_m;
  const double shortest_step_m = kShortestStepFraction * reach_m;
  for (int attempt = 0; attempt < kMaxSteps && distance_m < reach_m; ++attempt) {
    const bool last = step_m >= reach_m - distance_m;
    const double tried_m = last ? reach_m - distance_m : step_m;
    double trial_distance_m = distance_m;
    double trial_step_m = tried_m;
    double new_depth_m = 0.0;
    double new_gradient = 0.0;
    const auto result =
        stepper.try_step(system, depth_m, gradient, trial_distance_m, new_depth_m, new_gradient, trial_step_m);
    if (result == odeint::fail) {
      step_m = trial_step_m;  // shortened by the controller
      if (step_m < shortest_step_m) break;
      continue;
    }
    if (!on_branch(new_depth_m)) {
      if (tried_m < shortest_step_m) break;  // the profile ends here, at critical depth
      step_m = 0.5 * tried_m;
      continue;
    }
    distance_m = last ? reach_m : trial_distance_m;
    depth_m = new_depth_m;
    gradient = new_gradient;
    step_m = trial_step_m;
    profile.distance_m.push_back(distance_m);
    profile.depth_m.push_back(depth_m);
  }
  profile.end_m = distance_m == reach_m ? far_end_m : start_m + direction * distance_m;
  return profile;
}

double FrictionalJump::depth_on_profile_m(const Profile& profile, double x_m) const {
  const double distance_m = profile.direction * (x_m - profile.start_m);
  if (!(distance_m >= 0.0) || distance_m > profile.distance_m.back()) {
    throw std::domain_error(
        fmt::format("FrictionalJump: x = {:.9g} m is outside the {} profile, which covers [{:.9g}, {:.9g}] m", x_m,
                    profile.direction > 0.0 ? "supercritical" : "subcritical", std::min(profile.start_m, profile.end_m),
                    std::max(profile.start_m, profile.end_m)));
  }
  // The last node at or before the requested distance, then integrate the remainder of that step.
  const auto node = std::upper_bound(profile.distance_m.begin(), profile.distance_m.end(), distance_m) - 1;
  const std::size_t index = static_cast<std::size_t>(node - profile.distance_m.begin());
  double depth_m = profile.depth_m[index];
  const double remaining_m = distance_m - *node;
  if (remaining_m > 0.0) {
    const double direction = profile.direction;
    const auto system = [&](const double& depth, double& gradient, double /*distance_m*/) {
      gradient = depth_gradient(depth, direction);
    };
    odeint::integrate_adaptive(odeint::make_controlled(kIntegrationTolerance, kIntegrationTolerance, Stepper()), system,
                               depth_m, *node, distance_m, remaining_m);
  }
  return depth_m;
}

double FrictionalJump::supercritical_depth_m(double x_m) const { return depth_on_profile_m(supercritical_, x_m); }

double FrictionalJump::subcritical_depth_m(double x_m) const { return depth_on_profile_m(subcritical_, x_m); }

FlowState FrictionalJump::at(double x_m, double /*t_s: the solution is steady*/) const {
  const double x_clamped_m = std::clamp(x_m, spec_.inflow_position_m, spec_.outflow_position_m);
  const double depth_m = x_clamped_m < jump_position_m_ ? depth_on_profile_m(supercritical_, x_clamped_m)
                                                        : depth_on_profile_m(subcritical_, x_clamped_m);
  return {depth_m, spec_.discharge_m3_per_s / (spec_.width_m * depth_m)};
}

std::string FrictionalJump::name() const { return "steady hydraulic jump with Manning friction"; }

double FrictionalJump::bed_elevation_m(double x_m) const { return spec_.bed_slope * (spec_.outflow_position_m - x_m); }

}  // namespace swesph
