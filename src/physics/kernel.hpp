// SPH smoothing kernels in one dimension, support radius 2l (l = smoothing length, m).
//   cubic spline (Monaghan & Lattanzio 1985): W = 2/(3l) {1 - 1.5q^2 + 0.75q^3, q<1; 0.25(2-q)^3, q<2}
//   Wendland C2 (Wendland 1995, 1D):          W = 5/(8l) (1 - q/2)^3 (1 + 1.5q),  q<2
// with q = |r|/l. gradient() is dW/dr for signed r = x_i - x_j; d_dl() is dW/dl at fixed r.
#pragma once
#include <cmath>

#include "scene/scene.hpp"

namespace swesph {

class Kernel {
 public:
  explicit Kernel(KernelType type) : type_(type) {}
  static constexpr double support_factor = 2.0;  // support radius / smoothing length

  double value(double r, double l) const {
    const double q = std::abs(r) / l;
    return shape(q) / l;
  }
  double gradient(double r, double l) const {
    const double q = std::abs(r) / l;
    const double g = shape_derivative(q) / (l * l);
    return r >= 0.0 ? g : -g;
  }
  double d_dl(double r, double l) const {  // d/dl [f(q)/l] = -(f + q f')/l^2
    const double q = std::abs(r) / l;
    return -(shape(q) + q * shape_derivative(q)) / (l * l);
  }

 private:
  double shape(double q) const {  // l * W as a function of q
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::WendlandC2) {
      const double t = 1.0 - 0.5 * q;
      return 0.625 * t * t * t * (1.0 + 1.5 * q);
    }
    if (q < 1.0) return (2.0 / 3.0) * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return (2.0 / 3.0) * 0.25 * t * t * t;
  }
  double shape_derivative(double q) const {  // d shape / dq
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::WendlandC2) {
      const double t = 1.0 - 0.5 * q;
      return 0.625 * (-1.5 * t * t * (1.0 + 1.5 * q) + 1.5 * t * t * t);
    }
    if (q < 1.0) return (2.0 / 3.0) * (-3.0 * q + 2.25 * q * q);
    const double t = 2.0 - q;
    return (2.0 / 3.0) * (-0.75 * t * t);
  }
  KernelType type_;
};

}  // namespace swesph
