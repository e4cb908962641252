#include "physics/open_boundary.hpp"

#include <cmath>

namespace swesph {
namespace {

EndState from_celerity(double celerity, double velocity, double g) { return {celerity * celerity / g, velocity}; }

// The critical state on the outgoing invariant, flowing out of (outward = true) or into the channel.
// Outward u = n c: 3 n c = R; inward u = -n c: n c = R.
EndState critical_on_invariant(double outgoing, double n, bool outward, double g, double minimum_celerity) {
  const double celerity = std::max(outward ? n * outgoing / 3.0 : n * outgoing, minimum_celerity);
  return from_celerity(celerity, outward ? n * celerity : -n * celerity, g);
}

// Subcritical state with discharge per unit width q: q g / c^2 + 2 n c = R_out on c >= c_crit = (|q| g)^(1/3),
// where n (q g / c^2 + 2 n c) increases with c (|u|/c < 1 there), so the root is unique and bracketed.
EndCondition with_discharge(double q, double outgoing, double n, double g, double minimum_celerity) {
  const auto residual = [&](double c) { return n * (q * g / (c * c) + 2.0 * n * c - outgoing); };
  const double critical = std::max(std::cbrt(std::abs(q) * g), minimum_celerity);
  EndCondition result;
  if (residual(critical) > 0.0) {  // the interior cannot carry q subcritically: critical flow
    result.state = from_celerity(critical, q * g / (critical * critical), g);
    result.critical_limited = true;
    return result;
  }
  double lo = critical, hi = 2.0 * critical + std::abs(outgoing);
  while (residual(hi) <= 0.0) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? hi : lo) = mid;
  }
  const double c = 0.5 * (lo + hi);
  result.state = from_celerity(c, q * g / (c * c), g);
  return result;
}

EndCondition limited_if_supercritical(EndState state, double outgoing, double n, double g, double minimum_celerity) {
  EndCondition result{state};
  if (std::abs(state.velocity_m_per_s) > std::sqrt(g * state.depth_m)) {
    result.state = critical_on_invariant(outgoing, n, state.velocity_m_per_s * n > 0.0, g, minimum_celerity);
    result.critical_limited = true;
  }
  return result;
}

}  // namespace

std::string_view regime_name(EndRegime regime) {
  switch (regime) {
    case EndRegime::SubcriticalInflow:
      return "subcritical inflow";
    case EndRegime::SubcriticalOutflow:
      return "subcritical outflow";
    case EndRegime::SupercriticalInflow:
      return "supercritical inflow";
    case EndRegime::SupercriticalOutflow:
      break;
  }
  return "supercritical outflow";
}

double riemann_invariant(const EndState& state, double direction, double g) {
  return state.velocity_m_per_s + 2.0 * direction * std::sqrt(g * state.depth_m);
}

EndCondition open_end_condition(const OpenEndSpec& spec, EndSide side, const EndState& interior, const EndState& stream,
                                double incoming_invariant, double time_s, double width_m, double g,
                                double minimum_depth_m) {
  const double n = outward_normal(side);
  const double interior_celerity = std::sqrt(g * interior.depth_m);
  const double outgoing = riemann_invariant(interior, n, g);
  const double minimum_celerity = std::sqrt(g * minimum_depth_m);
  const bool gives_flow = spec.flow != ImposedFlow::None && spec.flow_value;
  const bool gives_depth = spec.depth_m.has_value();
  const double flow = gives_flow ? spec.flow_value->at(time_s) : 0.0;
  const double discharge_per_width = flow / width_m;
  const double depth = gives_depth ? spec.depth_m->at(time_s) : interior.depth_m;
  // Velocity the imposed flow gives at a depth.
  const auto velocity_at = [&](double d) {
    return spec.flow == ImposedFlow::Discharge ? discharge_per_width / d : flow;
  };

  const auto regime_of = [&](const EndState& s, bool supercritical) {
    const bool inflow = s.velocity_m_per_s * n < 0.0;
    if (supercritical) return inflow ? EndRegime::SupercriticalInflow : EndRegime::SupercriticalOutflow;
    return inflow ? EndRegime::SubcriticalInflow : EndRegime::SubcriticalOutflow;
  };

  // A dry end that imposes nothing stays dry: no buffer, nothing enters.
  if (!(interior.depth_m > 0.0) && !gives_flow && !gives_depth) return {{0.0, 0.0}, EndRegime::SubcriticalOutflow};

  // Supercritical inflow as imposed: both characteristics enter, both quantities are imposed.
  if (gives_flow && gives_depth) {
    const EndState imposed{depth, velocity_at(depth)};
    if (imposed.velocity_m_per_s * n < 0.0 && std::abs(imposed.velocity_m_per_s) > std::sqrt(g * depth))
      return {imposed, EndRegime::SupercriticalInflow};
  }
  // Supercritical outflow: every characteristic leaves, nothing is imposed, unless an imposed tailwater
  // drowns it: if the tailwater's momentum function at the interior discharge q_I, q_I^2/(g d_B) + d_B^2/2,
  // exceeds the stream's, a jump forms at the end and runs into the channel. The end then holds the tailwater
  // depth with the stream's discharge (mass across the jump), u_B = q_I / d_B.
  const auto drowns = [&](const EndState& s) {  // does the imposed tailwater out-push this supercritical stream?
    const double q = s.velocity_m_per_s * s.depth_m;
    const auto momentum = [&](double d) { return q * q / (g * d) + 0.5 * d * d; };
    return gives_depth && depth > s.depth_m && momentum(depth) > momentum(s.depth_m);
  };
  const auto supercritical_outflow = [&](const EndState& s) {
    return s.depth_m > 0.0 && s.velocity_m_per_s * n > std::sqrt(g * s.depth_m);
  };
  if (supercritical_outflow(interior)) {
    if (drowns(interior)) {
      const double q = interior.velocity_m_per_s * interior.depth_m;
      return {{depth, q / depth}, EndRegime::SubcriticalOutflow};
    }
    return {interior, EndRegime::SupercriticalOutflow};
  }
  // A jump standing at the end itself (the near probe in it, the stream farther in supercritical) that the
  // tailwater cannot hold is swept out: the end passes the stream on.
  if (gives_depth && supercritical_outflow(stream) && !drowns(stream)) return {stream, EndRegime::SupercriticalOutflow};
  // Supercritical inflow from the interior's side with one quantity given: impose it, the other from inside.
  if (-interior.velocity_m_per_s * n > interior_celerity) {
    EndState s = interior;
    if (gives_depth) s.depth_m = depth;
    if (gives_flow) s.velocity_m_per_s = velocity_at(s.depth_m);
    return {s, EndRegime::SupercriticalInflow};
  }

  // Subcritical: one quantity imposed, the other from the outgoing invariant.
  EndCondition result;
  if (gives_flow && spec.flow == ImposedFlow::Discharge) {
    result = with_discharge(discharge_per_width, outgoing, n, g, minimum_celerity);
  } else if (gives_flow) {  // velocity: c_B = n (R_out - u_B) / 2
    const double c = std::max(n * (outgoing - flow) / 2.0, minimum_celerity);
    result = limited_if_supercritical(from_celerity(c, flow, g), outgoing, n, g, minimum_celerity);
  } else if (gives_depth) {  // depth: u_B = R_out - 2 n c_B
    const double c = std::sqrt(g * depth);
    result = limited_if_supercritical({depth, outgoing - 2.0 * n * c}, outgoing, n, g, minimum_celerity);
  } else {  // nothing imposed: non-reflecting, R_in held at its initial value
    const double c = std::max(n * (outgoing - incoming_invariant) / 4.0, minimum_celerity);
    result = limited_if_supercritical(from_celerity(c, 0.5 * (outgoing + incoming_invariant), g), outgoing, n, g,
                                      minimum_celerity);
  }
  result.regime = regime_of(result.state, false);  // critical-limited states count as subcritical, flagged
  return result;
}

}  // namespace swesph
