// Lake at rest: still water with a flat surface over an arbitrary bed.
//
//   d(x) = max(0, eta - z(x)),   u(x) = 0,   for all t
// with eta the surface elevation [m] and z(x) the bed elevation [m] (same datum). Bed above the surface is dry
// (d = 0), so emerged humps and islands are part of the exact solution. This is the well-balancing test: a scheme
// must hold it to round-off.
#pragma once

#include <functional>

#include "reference/reference_solution.hpp"

namespace swesph {

class StillWater final : public ReferenceSolution {
 public:
  StillWater(double surface_elevation_m, std::function<double(double)> bed_elevation_m);

  FlowState at(double x_m, double t_s) const override;
  std::string name() const override;

  double surface_elevation_m() const { return surface_elevation_m_; }
  double bed_elevation_m(double x_m) const { return bed_elevation_m_(x_m); }

 private:
  double surface_elevation_m_;
  std::function<double(double)> bed_elevation_m_;
};

}  // namespace swesph
