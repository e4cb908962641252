// Steady hydraulic jump with bed friction in a rectangular channel (a gradually-varied-flow reference).
//
// Channel of width B, Manning n, bed slope S0 >= 0 (bed falling in +x), discharge Q [m^3/s]; at depth d the flow
// area is A = B d, the wetted perimeter B + 2 d, the hydraulic radius R = B d/(B + 2 d). The steady depth obeys the
// gradually-varied-flow equation (Chow 1959, Open-Channel Hydraulics, eq. 9-13; Henderson 1966, ch. 4):
//   dd/dx = (S0 - Sf)/(1 - Fr^2),   Sf = n^2 Q^2/(A^2 R^(4/3)),   Fr^2 = Q^2 B/(g A^3),
// singular at the critical depth d_c = (Q^2/(g B^2))^(1/3). A supercritical inflow depth d_in is given at x_in and a
// (subcritical) tailwater depth d_tail at x_out. The supercritical profile is integrated downstream from x_in and the
// subcritical profile upstream from x_out (Boost.Odeint, Dormand-Prince 5(4) with step control, relative and absolute
// tolerance 1e-12); a profile that reaches the critical depth ends there (its depth stays on its branch). The jump,
// taken as a discontinuity (its length neglected), stands where the momentum functions
//   M(d) = Q^2/(g A) + B d^2/2   [m^3]
// of the two profiles are equal (momentum conservation across a short jump; Chow 1959 section 15-2): TOMS 748 on the
// first sign change of M_super - M_sub from upstream, over a dense sample of the reach the two profiles share.
// No jump inside the reach (std::domain_error):
//   - the tailwater profile carries more momentum than the inflow at x_in: the jump is drowned (pushed upstream of
//     x_in, a submerged jump at the gate);
//   - the supercritical profile carries more momentum than the tailwater everywhere down to x_out: the jump is swept
//     out of the reach downstream;
//   - the two profiles share no stretch of the reach (each reaches critical depth before meeting the other).
// Outside [x_in, x_out], at() holds the end state (inflow state upstream of x_in, tailwater downstream of x_out).
//
// Check case (data/gharangik_chaudhry_1991_test4_derived.csv, the standard-step worked example for Gharangik &
// Chaudhry 1991 Test 4: Q = 0.05413786 m^3/s, B = 0.46 m, d_in = 0.043 m at x_in = 0.305 m, d_tail = 0.222 m at
// 14.0 m, n = 0.008, horizontal): the jump at 1.458177 m, h1 = 0.0457584 m, h2 = 0.226593 m. That position is a
// chainage from x = 0 (the frame of x_in and x_out), not a distance from x_in: integrating from x_in = 0.305 m puts
// the jump at x = 1.458177 m, 1.153177 m downstream of x_in; read as a distance from x_in it would sit at 1.763177 m,
// and a reach started at x = 0 instead (inflow at 0, tailwater at 14 m) puts it at 1.138200 m. Both miss.
#pragma once

#include <string>
#include <vector>

#include "reference/reference_solution.hpp"

namespace swesph {

struct FrictionalJumpSpec {
  double discharge_m3_per_s = 0.0;
  double width_m = 0.0;
  double manning_n = 0.0;  // s m^(-1/3)
  double bed_slope = 0.0;  // S0 = -dz/dx >= 0
  double inflow_position_m = 0.0;
  double inflow_depth_m = 0.0;  // supercritical
  double outflow_position_m = 0.0;
  double tailwater_depth_m = 0.0;  // subcritical
  double gravity_m_per_s2 = 9.81;
};

class FrictionalJump final : public ReferenceSolution {
 public:
  explicit FrictionalJump(const FrictionalJumpSpec& spec);

  // Depth and velocity Q/(B d): the supercritical profile for x < jump, the subcritical one from the jump on.
  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;
  // z(x) = S0 (x_out - x): zero at the outlet.
  double bed_elevation_m(double x_m) const;

  double jump_position_m() const { return jump_position_m_; }
  double depth_before_jump_m() const { return depth_before_jump_m_; }
  double depth_after_jump_m() const { return depth_after_jump_m_; }
  double critical_depth_m() const { return critical_depth_m_; }
  // M(d) = Q^2/(g B d) + B d^2/2 [m^3], Froude^2 = Q^2/(g B^2 d^3), Sf = n^2 Q^2/(A^2 R^(4/3)).
  double momentum_function_m3(double depth_m) const;
  double froude_number(double depth_m) const;
  double friction_slope(double depth_m) const;
  // The two profiles on their own (each defined from its boundary up to where it ends, at the far boundary or at
  // critical depth); throw std::domain_error outside that range.
  double supercritical_depth_m(double x_m) const;
  double subcritical_depth_m(double x_m) const;
  // Where each profile ends: x_out (resp. x_in), or the point where it reaches critical depth inside the reach.
  double supercritical_profile_end_m() const { return supercritical_.end_m; }
  double subcritical_profile_end_m() const { return subcritical_.end_m; }
  const FrictionalJumpSpec& spec() const { return spec_; }

 private:
  // A profile stored as the accepted steps of the adaptive integration in its own marching coordinate
  // s = |x - x_start|; depths between nodes are recomputed by integrating from the preceding node.
  struct Profile {
    double start_m = 0.0;    // x where the integration starts (x_in or x_out)
    double direction = 1.0;  // +1 integrated in +x, -1 in -x
    double end_m = 0.0;      // x where it ends: exactly the far boundary, or where it reaches critical depth
    std::vector<double> distance_m;
    std::vector<double> depth_m;
  };

  // dd/ds along a profile marching in direction (+1 or -1): direction (S0 - Sf)/(1 - Fr^2).
  double depth_gradient(double depth_m, double direction) const;
  Profile integrate_profile(double start_m, double start_depth_m, double far_end_m) const;
  double depth_on_profile_m(const Profile& profile, double x_m) const;

  FrictionalJumpSpec spec_;
  double critical_depth_m_ = 0.0;
  Profile supercritical_;
  Profile subcritical_;
  double jump_position_m_ = 0.0;
  double depth_before_jump_m_ = 0.0;
  double depth_after_jump_m_ = 0.0;
};

}  // namespace swesph
