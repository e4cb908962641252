// Frictionless steady open-channel relations; the equations and sources are in open_channel_relations.hpp.
//
// Every root here is bracketed (TOMS 748 on an interval where the function changes sign), so a solve cannot land on
// the wrong branch: the Bernoulli cubic's subcritical root lies in [d_c, E], its supercritical root in
// [q/sqrt(2 g E), d_c].
#include "reference/open_channel_relations.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace swesph {

namespace detail {

void require_positive_gravity(double gravity_m_per_s2, const char* where) {
  if (!(gravity_m_per_s2 > 0.0)) throw std::invalid_argument(fmt::format("{}: gravity must be positive", where));
}

}  // namespace detail

double critical_depth_m(double discharge_m2_per_s, double gravity_m_per_s2) {
  detail::require_positive_gravity(gravity_m_per_s2, "critical_depth_m");
  return std::cbrt(discharge_m2_per_s * discharge_m2_per_s / gravity_m_per_s2);
}

double specific_energy_m(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2) {
  return depth_m + discharge_m2_per_s * discharge_m2_per_s / (2.0 * gravity_m_per_s2 * depth_m * depth_m);
}

double bernoulli_depth_m(double discharge_m2_per_s, double specific_energy, FlowBranch branch,
                         double gravity_m_per_s2) {
  detail::require_positive_gravity(gravity_m_per_s2, "bernoulli_depth_m");
  if (!std::isfinite(specific_energy)) {
    throw std::domain_error(fmt::format("bernoulli_depth_m: specific energy {} m is not finite", specific_energy));
  }
  if (discharge_m2_per_s == 0.0) {
    if (specific_energy < 0.0) throw std::domain_error("bernoulli_depth_m: negative specific energy with q = 0");
    return branch == FlowBranch::Subcritical ? specific_energy : 0.0;
  }
  const double q = discharge_m2_per_s;
  const double g = gravity_m_per_s2;
  const double critical_m = critical_depth_m(q, g);
  const double critical_energy_m = specific_energy_m(critical_m, q, g);  // 3 d_c/2 up to rounding
  if (specific_energy < critical_energy_m) {
    throw std::domain_error(fmt::format(
        "bernoulli_depth_m: specific energy {:.9g} m is below the critical energy 3 d_c/2 = {:.9g} m for q = {:.9g} "
        "m^2/s: no steady depth carries this discharge with this energy (the flow must go critical upstream)",
        specific_energy, critical_energy_m, q));
  }
  if (specific_energy == critical_energy_m) return critical_m;
  const auto residual = [&](double depth_m) { return specific_energy_m(depth_m, q, g) - specific_energy; };
  if (branch == FlowBranch::Subcritical) return detail::bracketed_root(residual, critical_m, specific_energy);
  // E(d) > q^2/(2 g d^2) = E at d = |q|/sqrt(2 g E): the residual is positive there (it equals d).
  const double lowest_m = std::abs(q) / std::sqrt(2.0 * g * specific_energy);
  return detail::bracketed_root(residual, lowest_m, critical_m);
}

double momentum_function_m2(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2) {
  return discharge_m2_per_s * discharge_m2_per_s / (gravity_m_per_s2 * depth_m) + 0.5 * depth_m * depth_m;
}

double froude_number(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2) {
  return std::abs(discharge_m2_per_s) / (depth_m * std::sqrt(gravity_m_per_s2 * depth_m));
}

double belanger_depth_ratio(double froude) { return 0.5 * (std::sqrt(1.0 + 8.0 * froude * froude) - 1.0); }

double conjugate_depth_m(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2) {
  if (!(depth_m > 0.0)) throw std::invalid_argument("conjugate_depth_m: depth must be positive");
  return depth_m * belanger_depth_ratio(froude_number(depth_m, discharge_m2_per_s, gravity_m_per_s2));
}

double steady_step_height_m(double inflow_depth_m, double inflow_velocity_m_per_s, double outflow_depth_m,
                            StepClosure closure, double gravity_m_per_s2) {
  detail::require_positive_gravity(gravity_m_per_s2, "steady_step_height_m");
  if (!(inflow_depth_m > 0.0) || !(outflow_depth_m > 0.0)) {
    throw std::invalid_argument("steady_step_height_m: inflow and outflow depths must be positive");
  }
  const double g = gravity_m_per_s2;
  const double discharge = inflow_depth_m * inflow_velocity_m_per_s;
  const double outflow_velocity = discharge / outflow_depth_m;
  if (closure == StepClosure::Energy) {
    // dz = (d1 + u1^2/(2g)) - (d2 + u2^2/(2g))
    return inflow_depth_m + inflow_velocity_m_per_s * inflow_velocity_m_per_s / (2.0 * g) - outflow_depth_m -
           outflow_velocity * outflow_velocity / (2.0 * g);
  }
  // (d1 - dz)^2 = d2^2 + 2 (d2 u2^2 - d1 u1^2)/g = d2^2 + 2 q (u2 - u1)/g; the root with d1 - dz >= 0.
  const double squared_m2 =
      outflow_depth_m * outflow_depth_m + 2.0 * discharge * (outflow_velocity - inflow_velocity_m_per_s) / g;
  if (squared_m2 < 0.0) {
    throw std::domain_error(
        "steady_step_height_m: the momentum closure has no step for these states (d2^2 + 2 q (u2 - u1)/g < 0)");
  }
  return inflow_depth_m - std::sqrt(squared_m2);
}

}  // namespace swesph
