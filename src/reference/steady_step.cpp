// Steady flow over an upward step; the equations and the check case are in steady_step.hpp.
#include "reference/steady_step.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "reference/open_channel_relations.hpp"

namespace swesph {

SteadyStep::SteadyStep(double inflow_depth_m, double inflow_velocity_m_per_s, double outflow_depth_m,
                       double step_position_m, StepClosure closure, double gravity_m_per_s2)
    : inflow_depth_m_(inflow_depth_m),
      inflow_velocity_m_per_s_(inflow_velocity_m_per_s),
      outflow_depth_m_(outflow_depth_m),
      step_position_m_(step_position_m),
      closure_(closure),
      discharge_m2_per_s_(inflow_depth_m * inflow_velocity_m_per_s),
      step_height_m_(
          steady_step_height_m(inflow_depth_m, inflow_velocity_m_per_s, outflow_depth_m, closure, gravity_m_per_s2)) {
  if (!std::isfinite(step_position_m)) throw std::invalid_argument("SteadyStep: step position must be finite");
  if (step_height_m_ < 0.0) {
    throw std::invalid_argument(fmt::format(
        "SteadyStep: these states need a downward step ({:.6g} m); only upward steps are modelled", step_height_m_));
  }
}

FlowState SteadyStep::at(double x_m, double /*t_s: the solution is steady*/) const {
  if (x_m < step_position_m_) return {inflow_depth_m_, inflow_velocity_m_per_s_};
  return {outflow_depth_m_, outflow_velocity_m_per_s()};
}

std::string SteadyStep::name() const {
  return closure_ == StepClosure::Energy ? "steady flow over a step (energy closure)"
                                         : "steady flow over a step (momentum closure)";
}

double SteadyStep::bed_elevation_m(double x_m) const { return x_m < step_position_m_ ? 0.0 : step_height_m_; }

}  // namespace swesph
