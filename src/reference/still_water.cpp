// Lake at rest; the formula is in still_water.hpp.
#include "reference/still_water.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace swesph {

StillWater::StillWater(double surface_elevation_m, std::function<double(double)> bed_elevation_m)
    : surface_elevation_m_(surface_elevation_m), bed_elevation_m_(std::move(bed_elevation_m)) {
  if (!bed_elevation_m_) throw std::invalid_argument("StillWater: a bed elevation function is required");
}

FlowState StillWater::at(double x_m, double /*t_s: the solution is steady*/) const {
  return {std::max(0.0, surface_elevation_m_ - bed_elevation_m_(x_m)), 0.0};
}

std::string StillWater::name() const { return "lake at rest"; }

}  // namespace swesph
