// Frictionless steady open-channel relations and solutions; the equations and sources are in steady_open_channel.hpp.
//
// Every root here is bracketed (TOMS 748 on an interval where the function changes sign), so a solve cannot land on
// the wrong branch: the Bernoulli cubic's subcritical root lies in [d_c, E], its supercritical root in
// [q/sqrt(2 g E), d_c]; the shock lies between the last sample downstream of the crest where the supercritical flow
// carries more momentum and the next sample, where the subcritical tailwater does.
#include "reference/steady_open_channel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

namespace swesph {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kCrestSamples = 20001;
constexpr int kShockSamples = 4000;

// Root of a continuous function that changes sign (or vanishes) on [low, high], to full double precision.
template <typename Function>
double bracketed_root(Function function, double low, double high) {
  const double value_low = function(low);
  const double value_high = function(high);
  if (value_low == 0.0) return low;
  if (value_high == 0.0) return high;
  if ((value_low > 0.0) == (value_high > 0.0)) {
    throw std::logic_error("bracketed_root: the function does not change sign on the bracket");
  }
  std::uintmax_t iterations = 300;
  const auto bracket = boost::math::tools::toms748_solve(function, low, high, value_low, value_high,
                                                         boost::math::tools::eps_tolerance<double>(), iterations);
  return 0.5 * (bracket.first + bracket.second);
}

void require_positive_gravity(double gravity_m_per_s2, const char* where) {
  if (!(gravity_m_per_s2 > 0.0)) throw std::invalid_argument(fmt::format("{}: gravity must be positive", where));
}

}  // namespace

double critical_depth_m(double discharge_m2_per_s, double gravity_m_per_s2) {
  require_positive_gravity(gravity_m_per_s2, "critical_depth_m");
  return std::cbrt(discharge_m2_per_s * discharge_m2_per_s / gravity_m_per_s2);
}

double specific_energy_m(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2) {
  return depth_m + discharge_m2_per_s * discharge_m2_per_s / (2.0 * gravity_m_per_s2 * depth_m * depth_m);
}

double bernoulli_depth_m(double discharge_m2_per_s, double specific_energy, FlowBranch branch,
                         double gravity_m_per_s2) {
  require_positive_gravity(gravity_m_per_s2, "bernoulli_depth_m");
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
  if (branch == FlowBranch::Subcritical) return bracketed_root(residual, critical_m, specific_energy);
  // E(d) > q^2/(2 g d^2) = E at d = |q|/sqrt(2 g E): the residual is positive there (it equals d).
  const double lowest_m = std::abs(q) / std::sqrt(2.0 * g * specific_energy);
  return bracketed_root(residual, lowest_m, critical_m);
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
  require_positive_gravity(gravity_m_per_s2, "steady_step_height_m");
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

// ---------------------------------------------------------------------------------------------------------------
// SteadyStep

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

// ---------------------------------------------------------------------------------------------------------------
// SteadyBedFlow

SteadyBedFlow::SteadyBedFlow(double discharge_m2_per_s, std::function<double(double)> bed_elevation_m, double length_m,
                             double inflow_depth_m, double outflow_depth_m, double gravity_m_per_s2,
                             std::optional<double> crest_position_m)
    : discharge_m2_per_s_(discharge_m2_per_s),
      bed_elevation_m_(std::move(bed_elevation_m)),
      length_m_(length_m),
      gravity_m_per_s2_(gravity_m_per_s2) {
  if (!bed_elevation_m_) throw std::invalid_argument("SteadyBedFlow: a bed elevation function is required");
  require_positive_gravity(gravity_m_per_s2, "SteadyBedFlow");
  if (!(length_m > 0.0) || !std::isfinite(length_m)) {
    throw std::invalid_argument("SteadyBedFlow: the channel length must be positive and finite");
  }
  if (!(discharge_m2_per_s > 0.0)) throw std::invalid_argument("SteadyBedFlow: the discharge must be positive");
  if (!std::isnan(inflow_depth_m) && !(inflow_depth_m > 0.0)) {
    throw std::invalid_argument("SteadyBedFlow: a given inflow depth must be positive");
  }
  if (!std::isnan(outflow_depth_m) && !(outflow_depth_m > 0.0)) {
    throw std::invalid_argument("SteadyBedFlow: a given outflow depth must be positive");
  }

  const double q = discharge_m2_per_s;
  const double g = gravity_m_per_s2;

  // Crest: given, or the best of a dense sample refined by Brent's method between its neighbours.
  if (crest_position_m) {
    crest_position_m_ = *crest_position_m;
  } else {
    int best = 0;
    double best_elevation = -std::numeric_limits<double>::infinity();
    const double spacing_m = length_m / (kCrestSamples - 1);
    for (int i = 0; i < kCrestSamples; ++i) {
      const double elevation = bed_elevation_m_(i * spacing_m);
      if (elevation > best_elevation) {
        best_elevation = elevation;
        best = i;
      }
    }
    const double low_m = std::max(0.0, (best - 1) * spacing_m);
    const double high_m = std::min(length_m, (best + 1) * spacing_m);
    const auto depth_below_crest = [&](double x_m) { return -bed_elevation_m_(x_m); };
    const auto refined = boost::math::tools::brent_find_minima(depth_below_crest, low_m, high_m,
                                                               std::numeric_limits<double>::digits / 2);
    crest_position_m_ = -refined.second >= best_elevation ? refined.first : best * spacing_m;
  }
  crest_elevation_m_ = bed_elevation_m_(crest_position_m_);

  critical_depth_m_ = swesph::critical_depth_m(q, g);
  critical_head_m_ = crest_elevation_m_ + specific_energy_m(critical_depth_m_, q, g);
  inflow_head_m_ = std::isnan(inflow_depth_m) ? kNaN : specific_energy_m(inflow_depth_m, q, g) + bed_elevation_m_(0.0);
  outflow_head_m_ =
      std::isnan(outflow_depth_m) ? kNaN : specific_energy_m(outflow_depth_m, q, g) + bed_elevation_m_(length_m);
  shock_position_m_ = kNaN;
  depth_before_shock_m_ = kNaN;
  depth_after_shock_m_ = kNaN;

  const bool supercritical_inflow = !std::isnan(inflow_depth_m) && inflow_depth_m < critical_depth_m_;
  const bool subcritical_outflow = !std::isnan(outflow_depth_m) && outflow_depth_m >= critical_depth_m_;
  if (supercritical_inflow && inflow_head_m_ >= critical_head_m_) {
    regime_ = SteadyRegime::Supercritical;  // (a)
    return;
  }
  if (subcritical_outflow && outflow_head_m_ >= critical_head_m_) {
    regime_ = SteadyRegime::Subcritical;  // (b)
    return;
  }
  // (c) Critical at the crest. A shock stands downstream if the tailwater carries more momentum at the outlet.
  regime_ = SteadyRegime::TranscriticalNoShock;
  if (!subcritical_outflow) return;
  // M(subcritical root with H_out) - M(supercritical root with H_c). Where H_out - z < E_c (near the crest) the
  // subcritical root does not exist; there it is continued by d_c, so the difference stays continuous and negative.
  const auto momentum_excess_of_tailwater = [&](double x_m) {
    const double tailwater_m = depth_on_branch_m(outflow_head_m_, x_m, FlowBranch::Subcritical);
    const double supercritical_m = depth_on_branch_m(critical_head_m_, x_m, FlowBranch::Supercritical);
    return momentum_function_m2(tailwater_m, q, g) - momentum_function_m2(supercritical_m, q, g);
  };
  if (!(momentum_excess_of_tailwater(length_m) > 0.0)) return;
  // Search upstream from the outlet for the first sample where the supercritical flow carries more momentum.
  const double spacing_m = (length_m - crest_position_m_) / kShockSamples;
  double downstream_m = length_m;
  for (int i = 1; i <= kShockSamples; ++i) {
    const double upstream_m = length_m - i * spacing_m;
    if (momentum_excess_of_tailwater(upstream_m) <= 0.0) {
      shock_position_m_ = bracketed_root(momentum_excess_of_tailwater, upstream_m, downstream_m);
      break;
    }
    downstream_m = upstream_m;
  }
  if (std::isnan(shock_position_m_)) {
    throw std::logic_error("SteadyBedFlow: no shock bracket found downstream of the crest");  // not reachable
  }
  regime_ = SteadyRegime::TranscriticalShock;
  depth_before_shock_m_ = depth_on_branch_m(critical_head_m_, shock_position_m_, FlowBranch::Supercritical);
  depth_after_shock_m_ = depth_on_branch_m(outflow_head_m_, shock_position_m_, FlowBranch::Subcritical);
}

double SteadyBedFlow::depth_on_branch_m(double head_m, double x_m, FlowBranch branch) const {
  // Rounding can put H - z a few ulps below E_c at the crest itself: that is critical flow.
  const double critical_energy_m = specific_energy_m(critical_depth_m_, discharge_m2_per_s_, gravity_m_per_s2_);
  const double energy_m = std::max(head_m - bed_elevation_m_(x_m), critical_energy_m);
  return bernoulli_depth_m(discharge_m2_per_s_, energy_m, branch, gravity_m_per_s2_);
}

double SteadyBedFlow::head_m(double x_m) const {
  switch (regime_) {
    case SteadyRegime::Supercritical:
      return inflow_head_m_;
    case SteadyRegime::Subcritical:
      return outflow_head_m_;
    case SteadyRegime::TranscriticalShock:
      if (x_m >= shock_position_m_) return outflow_head_m_;
      break;
    case SteadyRegime::TranscriticalNoShock:
      break;
  }
  return critical_head_m_;
}

FlowState SteadyBedFlow::at(double x_m, double /*t_s: the solution is steady*/) const {
  double depth_m = 0.0;
  switch (regime_) {
    case SteadyRegime::Supercritical:
      depth_m = depth_on_branch_m(inflow_head_m_, x_m, FlowBranch::Supercritical);
      break;
    case SteadyRegime::Subcritical:
      depth_m = depth_on_branch_m(outflow_head_m_, x_m, FlowBranch::Subcritical);
      break;
    case SteadyRegime::TranscriticalShock:
    case SteadyRegime::TranscriticalNoShock:
      if (x_m < crest_position_m_) {
        depth_m = depth_on_branch_m(critical_head_m_, x_m, FlowBranch::Subcritical);
      } else if (x_m == crest_position_m_) {
        depth_m = critical_depth_m_;
      } else if (regime_ == SteadyRegime::TranscriticalShock && x_m >= shock_position_m_) {
        depth_m = depth_on_branch_m(outflow_head_m_, x_m, FlowBranch::Subcritical);
      } else {
        depth_m = depth_on_branch_m(critical_head_m_, x_m, FlowBranch::Supercritical);
      }
      break;
  }
  return {depth_m, discharge_m2_per_s_ / depth_m};
}

std::string SteadyBedFlow::name() const {
  switch (regime_) {
    case SteadyRegime::Supercritical:
      return "steady supercritical flow over a bed";
    case SteadyRegime::Subcritical:
      return "steady subcritical flow over a bed";
    case SteadyRegime::TranscriticalNoShock:
      return "steady transcritical flow over a bed (no shock)";
    case SteadyRegime::TranscriticalShock:
      break;
  }
  return "steady transcritical flow over a bed (with shock)";
}

// ---------------------------------------------------------------------------------------------------------------
// StationaryJump

StationaryJump::StationaryJump(double upstream_depth_m, double upstream_velocity_m_per_s, double jump_position_m,
                               double gravity_m_per_s2)
    : upstream_depth_m_(upstream_depth_m),
      upstream_velocity_m_per_s_(upstream_velocity_m_per_s),
      jump_position_m_(jump_position_m) {
  require_positive_gravity(gravity_m_per_s2, "StationaryJump");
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
