// An analytic (exact) solution of the 1D shallow water equations, sampled at a point and time.
//
// Every verification case compares the SPH field against one of these:
//   FlowState at(x, t) = { water depth above the local bed d(x, t) [m], depth-averaged velocity u(x, t) [m/s] }.
// Depth is always measured from the local bed, never from a datum, so that error norms compare like with like
// over steps and humps; a solution with a non-flat bed exposes its own bed_elevation_m(x).
#pragma once

#include <string>

namespace swesph {

struct FlowState {
  double depth_m;           // water depth above the local bed
  double velocity_m_per_s;  // depth-averaged velocity, positive in +x
};

class ReferenceSolution {
 public:
  virtual ~ReferenceSolution() = default;
  // Exact state at position x_m [m] and time t_s [s] (t_s <= 0 gives the initial state).
  virtual FlowState at(double x_m, double t_s) const = 0;
  // Human-readable name, used in reports and plot legends.
  virtual std::string name() const = 0;
};

}  // namespace swesph
