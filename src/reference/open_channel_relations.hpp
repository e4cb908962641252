// Frictionless steady open-channel relations per unit width: specific energy, momentum function, Bernoulli depths,
// Belanger jumps, and the step closures; the steady exact solutions built from them are in steady_step.hpp,
// steady_bed_flow.hpp and stationary_jump.hpp.
//
// q = d u is the discharge per unit width [m^2/s], uniform in a steady flow (mass); only q^2 enters, so the sign of
// q (the flow direction) does not matter. With g the gravity and d the depth above the local bed z(x):
//   critical depth          d_c = (q^2/g)^(1/3)                         (Froude q/(d sqrt(g d)) = 1)
//   specific energy         E(d) = d + q^2/(2 g d^2),  minimum E_c = E(d_c) = 3 d_c/2
//   Bernoulli (energy)      d + q^2/(2 g d^2) + z(x) = H  (constant head H), i.e. the cubic
//                           d^3 - (H - z) d^2 + q^2/(2g) = 0: no root below E_c, two positive roots above it,
//                           the subcritical one in [d_c, E] and the supercritical one in [q/sqrt(2 g E), d_c]
//   momentum function       M(d) = q^2/(g d) + d^2/2 [m^2] (momentum flux plus hydrostatic thrust, over g),
//                           conserved across a stationary shock on a flat bed (Rankine-Hugoniot)
//   Belanger (conjugate)    d2/d1 = (sqrt(1 + 8 Fr1^2) - 1)/2, Fr1 = q/(d1 sqrt(g d1)), the nontrivial root of
//                           M(d1) = M(d2); symmetric, so it maps either conjugate onto the other
// Steady step: mass d1 u1 = d2 u2 = q over an upward step of height dz, plus a closure:
//   Energy    d1 + u1^2/(2g) = d2 + u2^2/(2g) + dz
//   Momentum  d1 u1^2 + g (d1 - dz)^2/2 = d2 u2^2 + g d2^2/2 (the step face carries the upstream hydrostatic
//             pressure; the same face-force form as step_dam_break.hpp, which reproduces DESIGN.md's values)
// Sources: Chow (1959) Open-Channel Hydraulics, ch. 3 and 15; Henderson (1966) Open Channel Flow, ch. 2-3;
// SWASHES, Delestre et al. (2013) Int. J. Numer. Meth. Fluids 72(3) 269-300, section 4.1 (and its code);
// Goutal & Maurel (1997) Proc. 2nd Workshop on Dam-Break Wave Simulation, EDF HE-43/97/016/B.
#pragma once

#include <boost/math/tools/toms748_solve.hpp>
#include <cstdint>
#include <stdexcept>

#include "scene/scene.hpp"

namespace swesph {

// d_c = (q^2/g)^(1/3) [m].
double critical_depth_m(double discharge_m2_per_s, double gravity_m_per_s2);
// E = d + q^2/(2 g d^2) [m], energy above the local bed.
double specific_energy_m(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2);

enum class FlowBranch { Subcritical, Supercritical };

// Root of d + q^2/(2 g d^2) = E on the given branch. E = E(d_c) returns d_c; E below it throws std::domain_error.
// q = 0: the subcritical root is E (still water), the supercritical one 0 (dry).
double bernoulli_depth_m(double discharge_m2_per_s, double specific_energy_m, FlowBranch branch,
                         double gravity_m_per_s2);
// M = q^2/(g d) + d^2/2 [m^2].
double momentum_function_m2(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2);
// Froude number q/(d sqrt(g d)) (absolute value).
double froude_number(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2);
// Belanger d2/d1 = (sqrt(1 + 8 Fr^2) - 1)/2.
double belanger_depth_ratio(double froude);
// The depth with the same momentum function on the other branch: d * belanger_depth_ratio(Fr(d)).
double conjugate_depth_m(double depth_m, double discharge_m2_per_s, double gravity_m_per_s2);

// Height dz of the upward step that carries (d1, u1) upstream to depth d2 on the step, u2 = d1 u1/d2, by the closure
// above. Negative means a downward step. Throws std::invalid_argument for non-positive depths and std::domain_error
// when the momentum closure has no real step (d2^2 + 2 q (u2 - u1)/g < 0).
double steady_step_height_m(double inflow_depth_m, double inflow_velocity_m_per_s, double outflow_depth_m,
                            StepClosure closure, double gravity_m_per_s2);

// Helpers shared by the steady open-channel solutions.
namespace detail {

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

// Throws std::invalid_argument naming `where` unless gravity_m_per_s2 > 0.
void require_positive_gravity(double gravity_m_per_s2, const char* where);

}  // namespace detail

}  // namespace swesph
