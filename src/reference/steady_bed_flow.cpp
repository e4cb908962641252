// Steady frictionless flow over a bed with a crest; the equations, classification and check cases are in
// steady_bed_flow.hpp.
//
// Every root here is bracketed (TOMS 748 on an interval where the function changes sign): the shock lies between the
// last sample downstream of the crest where the supercritical flow carries more momentum and the next sample, where
// the subcritical tailwater does.
#include "reference/steady_bed_flow.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace swesph {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kCrestSamples = 20001;
constexpr int kShockSamples = 4000;

}  // namespace

SteadyBedFlow::SteadyBedFlow(double discharge_m2_per_s, std::function<double(double)> bed_elevation_m, double length_m,
                             double inflow_depth_m, double outflow_depth_m, double gravity_m_per_s2,
                             std::optional<double> crest_position_m)
    : discharge_m2_per_s_(discharge_m2_per_s),
      bed_elevation_m_(std::move(bed_elevation_m)),
      length_m_(length_m),
      gravity_m_per_s2_(gravity_m_per_s2) {
  if (!bed_elevation_m_) throw std::invalid_argument("SteadyBedFlow: a bed elevation function is required");
  detail::require_positive_gravity(gravity_m_per_s2, "SteadyBedFlow");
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
      shock_position_m_ = detail::bracketed_root(momentum_excess_of_tailwater, upstream_m, downstream_m);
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

}  // namespace swesph
