// The centred rarefaction fan of a dam break into still water upstream of depth d0 (celerity c0 = sqrt(g d0)),
// at similarity variable xi = (x - x_dam)/t inside the fan: the Riemann invariant u + 2c = 2 c0 carried from the
// still water and the fan's characteristics xi = u - c give
//   c = (2 c0 - xi)/3,   depth = c^2/g,   u = 2 (xi + c0)/3.
// Shared by the Ritter, Stoker and step dam breaks.
#pragma once
#include "reference/reference_solution.hpp"

namespace swesph {

inline FlowState rarefaction_fan(double similarity_m_per_s, double upstream_celerity_m_per_s, double gravity_m_per_s2) {
  const double celerity = (2.0 * upstream_celerity_m_per_s - similarity_m_per_s) / 3.0;
  return {celerity * celerity / gravity_m_per_s2, 2.0 * (similarity_m_per_s + upstream_celerity_m_per_s) / 3.0};
}

}  // namespace swesph
