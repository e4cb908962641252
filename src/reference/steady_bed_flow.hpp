// Steady frictionless flow over a bed with a crest, per unit width, built from the relations in
// open_channel_relations.hpp (Bernoulli depths on either branch, momentum function).
//
// Classified as in SWASHES / Goutal & Maurel (1997), with H_c = z_crest + E_c the head of critical flow at the crest
// x_crest (the highest bed point):
//   (a) Supercritical: an inflow depth is given, is supercritical (d_in < d_c), and its head
//       H_in = d_in + q^2/(2 g d_in^2) + z(0) >= H_c: the supercritical Bernoulli root with H_in everywhere.
//   (b) Subcritical: the outflow depth d_out is subcritical (d_out >= d_c) and its head
//       H_out = d_out + q^2/(2 g d_out^2) + z(L) >= H_c: the subcritical root with H_out everywhere.
//   (c) Transcritical: critical at the crest; subcritical with H_c upstream of it, supercritical with H_c downstream.
//       If d_out is subcritical and M(d_out) > M(supercritical depth at L), a stationary shock stands at the
//       x_s > x_crest where M(supercritical root with H_c) = M(subcritical root with H_out), with the subcritical
//       root with H_out from x_s to L (TranscriticalShock). Otherwise the flow leaves supercritical
//       (TranscriticalNoShock) and the exact outflow depth is the supercritical root with H_c at L.
//   A supercritical d_out (or NaN: not given) is not a downstream control: a supercritical outlet imposes nothing.
//   (SWASHES tests H_out >= H_c without checking d_out >= d_c; the two agree on every case with d_out >= d_c.)
//   A supercritical inflow whose head does not clear the crest falls through to (b)/(c), as in SWASHES.
//   The classification assumes a single crest: z non-decreasing up to x_crest and non-increasing after it.
// DESIGN (g = 9.81, bump 0.2 (1 - (x - 10)^2/4) on 8 < x < 12 in a 25 m channel): q = 4.42 with d_out = 2 m ->
// crest depth 1.7073 m; q = 1.53 -> d_c = 0.6203 m at the crest; q = 0.18, d_out = 0.33 m -> shock at 11.6656 m,
// 0.07597 -> 0.25932 m. In the paper's 10 m channel (bump centred at 5 m) the same shock sits at 6.6656 m.
// Sources: SWASHES, Delestre et al. (2013) Int. J. Numer. Meth. Fluids 72(3) 269-300, section 4.1 (and its code);
// Goutal & Maurel (1997) Proc. 2nd Workshop on Dam-Break Wave Simulation, EDF HE-43/97/016/B.
//
// Depths are above the local bed; velocities are q/d; at(x, t) ignores t (the solution is steady).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "reference/open_channel_relations.hpp"
#include "reference/reference_solution.hpp"

namespace swesph {

enum class SteadyRegime { Subcritical, Supercritical, TranscriticalNoShock, TranscriticalShock };

// Steady frictionless flow of discharge q over the bed z(x) on [0, length], classified as above.
// inflow_depth_m: used only if supercritical; NaN = not given. outflow_depth_m: a downstream control only if
// subcritical; NaN = not given. crest_position_m: the highest bed point; if absent, found by sampling z at 20001
// points on [0, length] and refining the best one with Brent's method.
class SteadyBedFlow final : public ReferenceSolution {
 public:
  SteadyBedFlow(double discharge_m2_per_s, std::function<double(double)> bed_elevation_m, double length_m,
                double inflow_depth_m, double outflow_depth_m, double gravity_m_per_s2 = 9.81,
                std::optional<double> crest_position_m = std::nullopt);

  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;
  double bed_elevation_m(double x_m) const { return bed_elevation_m_(x_m); }

  SteadyRegime regime() const { return regime_; }
  double discharge_m2_per_s() const { return discharge_m2_per_s_; }
  double critical_depth_m() const { return critical_depth_m_; }
  double crest_position_m() const { return crest_position_m_; }
  double crest_elevation_m() const { return crest_elevation_m_; }
  // H_c = z_crest + E(d_c): the head of critical flow at the crest.
  double critical_head_m() const { return critical_head_m_; }
  // H_in, H_out from the given depths (NaN where a depth is not given).
  double inflow_head_m() const { return inflow_head_m_; }
  double outflow_head_m() const { return outflow_head_m_; }
  // Total head d + q^2/(2 g d^2) + z of the exact solution at x (the head of the branch that holds there).
  double head_m(double x_m) const;
  // Stationary shock (NaN unless regime() is TranscriticalShock): position and the depths on either side.
  double shock_position_m() const { return shock_position_m_; }
  double depth_before_shock_m() const { return depth_before_shock_m_; }
  double depth_after_shock_m() const { return depth_after_shock_m_; }
  double length_m() const { return length_m_; }

 private:
  double depth_on_branch_m(double head_m, double x_m, FlowBranch branch) const;

  double discharge_m2_per_s_;
  std::function<double(double)> bed_elevation_m_;
  double length_m_;
  double gravity_m_per_s2_;
  double critical_depth_m_ = 0.0;
  double crest_position_m_ = 0.0;
  double crest_elevation_m_ = 0.0;
  double critical_head_m_ = 0.0;
  double inflow_head_m_ = 0.0;
  double outflow_head_m_ = 0.0;
  SteadyRegime regime_ = SteadyRegime::Subcritical;
  double shock_position_m_ = 0.0;
  double depth_before_shock_m_ = 0.0;
  double depth_after_shock_m_ = 0.0;
};

}  // namespace swesph
