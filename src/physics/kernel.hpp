// SPH smoothing kernels in one dimension, support radius 2l (l = smoothing length, m).
//   cubic spline (Monaghan & Lattanzio 1985): W = 2/(3l) {1 - 1.5q^2 + 0.75q^3, q<1; 0.25(2-q)^3, q<2}
//   Wendland C2 (Wendland 1995, 1D):          W = 5/(8l) (1 - q/2)^3 (1 + 1.5q),  q<2
// with q = |r|/l. gradient() is dW/dr for signed r = x_i - x_j; d_dl() is dW/dl at fixed r.
// Each shape is a type, so the hot loops are compiled once per kernel (with_kernel); Kernel is the
// run-time choice for code where a branch per call does not matter.
#pragma once
#include <cmath>

#include "scene/scene.hpp"

namespace swesph {

inline constexpr double kernel_support_factor = 2.0;  // support radius / smoothing length

struct CubicSplineShape {  // f(q) = l W and its derivative df/dq
  static double value(double q) {
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return (2.0 / 3.0) * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return (1.0 / 6.0) * t * t * t;
  }
  static double derivative(double q) {
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return (2.0 / 3.0) * (-3.0 * q + 2.25 * q * q);
    const double t = 2.0 - q;
    return -0.5 * t * t;
  }
};

struct WendlandC2Shape {
  static double value(double q) {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return 0.625 * t * t * t * (1.0 + 1.5 * q);
  }
  static double derivative(double q) {  // d/dq [t^3 (1 + 1.5q)], t = 1 - q/2
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return 0.625 * (-1.5 * t * t * (1.0 + 1.5 * q) + 1.5 * t * t * t);
  }
};

// Kernel functions for one shape, given r (m, signed) and 1/l (1/m).
template <class Shape>
struct KernelOf {
  static double value(double r, double inv_l) { return Shape::value(std::abs(r) * inv_l) * inv_l; }
  static double gradient(double r, double inv_l) {
    const double g = Shape::derivative(std::abs(r) * inv_l) * inv_l * inv_l;
    return r >= 0.0 ? g : -g;
  }
  static double d_dl(double r, double inv_l) {  // d/dl [f(q)/l] = -(f + q f')/l^2
    const double q = std::abs(r) * inv_l;
    return -(Shape::value(q) + q * Shape::derivative(q)) * inv_l * inv_l;
  }
  // W and dW/dl together (the depth iteration needs both): one evaluation of q, f and f'.
  static void value_and_d_dl(double r, double inv_l, double& value, double& derivative_l) {
    const double q = std::abs(r) * inv_l;
    const double f = Shape::value(q);
    value = f * inv_l;
    derivative_l = -(f + q * Shape::derivative(q)) * inv_l * inv_l;
  }
};

// Calls f(KernelOf<Shape>{}) for the scene's kernel type.
template <class F>
decltype(auto) with_kernel(KernelType type, F&& f) {
  if (type == KernelType::WendlandC2) return f(KernelOf<WendlandC2Shape>{});
  return f(KernelOf<CubicSplineShape>{});
}

class Kernel {
 public:
  explicit Kernel(KernelType type) : type_(type) {}
  static constexpr double support_factor = kernel_support_factor;
  KernelType type() const { return type_; }
  double value(double r, double l) const {
    return with_kernel(type_, [&](auto k) { return k.value(r, 1.0 / l); });
  }
  double gradient(double r, double l) const {
    return with_kernel(type_, [&](auto k) { return k.gradient(r, 1.0 / l); });
  }
  double d_dl(double r, double l) const {
    return with_kernel(type_, [&](auto k) { return k.d_dl(r, 1.0 / l); });
  }

 private:
  KernelType type_;
};

}  // namespace swesph
