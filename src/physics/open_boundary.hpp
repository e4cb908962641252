// What an open end imposes, by the local flow regime, through the Riemann invariants u +/- 2c, c = sqrt(g d)
// (rectangular and unit-width sections; Vacondio et al., J. Hydraul. Eng. 138(6) 2012; data/DESIGN.md section 3).
//
// n is the end's outward normal: -1 at x = 0, +1 at x = length. The characteristic that leaves the channel
// through the end (speed u + n c, outward when subcritical) carries R_out = u + 2 n c from the interior, so
//     u_B + 2 n c_B = u_I + 2 n c_I.                                         (outgoing invariant)
// At x = 0 this is u_B - 2 c_B = u_I - 2 c_I, i.e. d_B = [sqrt(d_I) + (u_B - u_I)/(2 sqrt g)]^2 for an imposed
// velocity; at x = length with an imposed depth, u_B = u_I + 2 sqrt(g) (sqrt(d_I) - sqrt(d_B)).
//   supercritical inflow  (the imposed depth and flow give |u_B| > c_B, into the channel): both imposed;
//   supercritical outflow (interior u_I n > c_I): nothing imposed, the interior state, unless an imposed depth
//                           drowns it (its momentum function q_I^2/(g d_B) + d_B^2/2 at the stream's discharge
//                           exceeds the stream's): then a jump runs in, and the end holds d_B with u_B = q_I/d_B;
//                           the same test on the stream farther in sweeps out a jump stuck at the end itself;
//   subcritical           : the imposed flow (discharge or velocity) if the case gives one, else the imposed
//                           depth; the other quantity from R_out. An end that imposes nothing is non-reflecting:
//                           the incoming invariant R_in = u - 2 n c keeps its initial value.
// An end cannot pull the flow through critical: a subcritical solution that comes out supercritical (a tailwater
// set below critical depth, an imposed velocity too fast) is replaced by the critical state on R_out; a discharge
// the interior cannot carry subcritically enters at its own critical depth (the discharge is kept).
// A supercritical inflow that imposes only one quantity takes the other from the interior. A dry end (no water
// within reach, interior depth 0) that imposes nothing stays dry (depth 0: no buffer).
#pragma once
#include <string_view>

#include "scene/scene.hpp"

namespace swesph {

enum class EndSide { Left, Right };  // x = 0, x = length
inline double outward_normal(EndSide side) { return side == EndSide::Left ? -1.0 : 1.0; }

enum class EndRegime { SubcriticalInflow, SubcriticalOutflow, SupercriticalInflow, SupercriticalOutflow };
std::string_view regime_name(EndRegime regime);

struct EndState {
  double depth_m = 0.0;
  double velocity_m_per_s = 0.0;  // positive in +x
};

struct EndCondition {
  EndState state;
  EndRegime regime = EndRegime::SubcriticalInflow;
  bool critical_limited = false;  // the subcritical solution was limited to critical flow
};

// The boundary state at `time_s`. `interior` is the flow just inside the end; `stream` the flow farther in (four
// kernel supports), which decides whether a tailwater holds or is swept out when a jump stands at the end itself
// (the near probe then sits in the jump); `incoming_invariant` is R_in at t = 0 (used by ends that impose
// nothing); `width_m` turns a discharge into a discharge per unit width; `minimum_depth_m` floors the depth an
// imposed velocity can leave.
EndCondition open_end_condition(const OpenEndSpec& spec, EndSide side, const EndState& interior, const EndState& stream,
                                double incoming_invariant, double time_s, double width_m, double gravity_m_per_s2,
                                double minimum_depth_m);

// R = u + 2 k c for the direction k (+1 or -1).
double riemann_invariant(const EndState& state, double direction, double gravity_m_per_s2);

}  // namespace swesph
