// Channel cross-sections: the map between wetted area A (m^2) and depth d (m), and the geometry the
// momentum and friction terms need. Unit width: A = d (volumes in m^2 per metre of width).
// Rectangular of width B: A = B d, wetted perimeter P = B + 2d, hydrostatic thrust I1 = B d^2 / 2.
// The interface admits trapezoidal and tabulated sections, which invert A(d) numerically.
#pragma once
#include <memory>

#include "scene/scene.hpp"

namespace swesph {

class CrossSection {
 public:
  virtual ~CrossSection() = default;
  virtual double area_m2(double depth_m, double x_m) const = 0;
  virtual double depth_m(double area_m2, double x_m) const = 0;
  virtual double wetted_perimeter_m(double depth_m, double x_m) const = 0;
  virtual double top_width_m(double depth_m, double x_m) const = 0;
  // First moment of area about the surface, I1 = integral of (d - y) b(y) dy (m^3): pressure = g I1.
  virtual double hydrostatic_thrust_m3(double depth_m, double x_m) const = 0;
  double hydraulic_radius_m(double depth_m, double x_m) const {
    return area_m2(depth_m, x_m) / wetted_perimeter_m(depth_m, x_m);
  }
};

// Width B (m), constant along the channel. Unit width is B = 1 with no side walls (a wide channel:
// hydraulic radius = depth).
class RectangularSection final : public CrossSection {
 public:
  RectangularSection(double width_m, bool side_walls) : width_m_(width_m), side_walls_(side_walls) {}
  double area_m2(double depth, double) const override { return width_m_ * depth; }
  double depth_m(double area, double) const override { return area / width_m_; }
  double wetted_perimeter_m(double depth, double) const override {
    return side_walls_ ? width_m_ + 2.0 * depth : width_m_;
  }
  double top_width_m(double, double) const override { return width_m_; }
  double hydrostatic_thrust_m3(double depth, double) const override { return 0.5 * width_m_ * depth * depth; }

 private:
  double width_m_;
  bool side_walls_;
};

inline std::unique_ptr<CrossSection> make_cross_section(const ChannelSpec& channel) {
  if (channel.section == SectionType::Rectangular) return std::make_unique<RectangularSection>(channel.width_m, true);
  return std::make_unique<RectangularSection>(1.0, false);
}

}  // namespace swesph
