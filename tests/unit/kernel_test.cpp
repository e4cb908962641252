// The 1D smoothing kernels (cubic spline and Wendland C2): normalisation, consistency of the analytic derivatives
// with the value, compact support of radius 2l, and the cubic spline's partition of unity on a lattice at l = dx.
// Every claim except the last is checked for both KernelType values.
#include "physics/kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace swesph {
namespace {

constexpr std::array<KernelType, 2> kKernels = {KernelType::CubicSpline, KernelType::WendlandC2};

std::string name_of(KernelType type) { return type == KernelType::CubicSpline ? "cubic_spline" : "wendland_c2"; }

// Composite 5-point Gauss-Legendre rule of f over [a, b] with `pieces` equal sub-intervals. Exact (to round-off) for
// piecewise polynomials of degree <= 9 whose break points lie on sub-interval ends.
template <class F>
double gauss_legendre(F&& f, double a, double b, int pieces) {
  constexpr std::array<double, 5> node = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                          0.9061798459386640};
  constexpr std::array<double, 5> weight = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                            0.2369268850561891, 0.2369268850561891};
  const double h = (b - a) / pieces;
  double sum = 0.0;
  for (int k = 0; k < pieces; ++k) {
    const double mid = a + (k + 0.5) * h;
    for (std::size_t g = 0; g < node.size(); ++g) sum += weight[g] * f(mid + 0.5 * h * node[g]);
  }
  return 0.5 * h * sum;
}

// Both kernels are piecewise polynomials in r (degree 3 and 4) with breaks at r = 0, +-l, +-2l, so a rule whose
// pieces end on those points integrates W exactly: the integral over the support must be 1 to 1e-10 for any l.
TEST(Kernel, IntegratesToOne) {
  for (KernelType type : kKernels) {
    SCOPED_TRACE(name_of(type));
    const Kernel kernel(type);
    for (double l : {0.01, 0.3, 1.0, 2.5, 40.0}) {
      const double integral = gauss_legendre([&](double r) { return kernel.value(r, l); }, -2.0 * l, 2.0 * l, 64);
      EXPECT_NEAR(integral, 1.0, 1e-10) << "l = " << l;
      // The gradient is odd, so it integrates to zero (no net self-force).
      const double gradient_integral =
          gauss_legendre([&](double r) { return kernel.gradient(r, l); }, -2.0 * l, 2.0 * l, 64);
      EXPECT_NEAR(gradient_integral * l, 0.0, 1e-12) << "l = " << l;
    }
  }
}

// gradient() must be dW/dr for signed r (the momentum equation's force direction depends on its sign): compare with a
// central difference of value() across the support, both signs of r, several l.
TEST(Kernel, GradientMatchesFiniteDifference) {
  for (KernelType type : kKernels) {
    SCOPED_TRACE(name_of(type));
    const Kernel kernel(type);
    for (double l : {0.05, 1.0, 3.0}) {
      const double scale = 1.0 / (l * l);  // |dW/dr| is O(1/l^2)
      const double h = 1e-5 * l;
      for (int k = -199; k <= 199; ++k) {
        const double r = 0.01 * k * l + 0.0013 * l;  // q from about -1.99 to 1.99, avoiding the break points exactly
        const double difference = (kernel.value(r + h, l) - kernel.value(r - h, l)) / (2.0 * h);
        EXPECT_NEAR(kernel.gradient(r, l), difference, 1e-8 * scale) << "l = " << l << ", r = " << r;
      }
      // Sign convention: W decreases away from r = 0, so dW/dr < 0 for r > 0 and > 0 for r < 0.
      EXPECT_LT(kernel.gradient(0.5 * l, l), 0.0);
      EXPECT_GT(kernel.gradient(-0.5 * l, l), 0.0);
    }
  }
}

// d_dl() must be dW/dl at fixed r (it feeds the Newton derivative and the grad-h factor Omega): compare with a
// central difference of value() in l across the support.
TEST(Kernel, SmoothingLengthDerivativeMatchesFiniteDifference) {
  for (KernelType type : kKernels) {
    SCOPED_TRACE(name_of(type));
    const Kernel kernel(type);
    for (double l : {0.05, 1.0, 3.0}) {
      const double scale = 1.0 / (l * l);
      const double h = 1e-5 * l;
      for (int k = -199; k <= 199; ++k) {
        const double r = 0.01 * k * l + 0.0013 * l;
        const double difference = (kernel.value(r, l + h) - kernel.value(r, l - h)) / (2.0 * h);
        EXPECT_NEAR(kernel.d_dl(r, l), difference, 1e-8 * scale) << "l = " << l << ", r = " << r;
      }
    }
  }
}

// The neighbour search and the ghost walls assume a support radius of exactly 2l: value, gradient and d_dl must be
// exactly zero for |r| >= 2l, and the value positive just inside.
TEST(Kernel, VanishesBeyondTwoSmoothingLengths) {
  EXPECT_EQ(Kernel::support_factor, 2.0);
  for (KernelType type : kKernels) {
    SCOPED_TRACE(name_of(type));
    const Kernel kernel(type);
    for (double l : {0.02, 1.0, 7.0}) {
      for (double q : {2.0, 2.0 + 1e-12, 2.001, 2.5, 3.0, 100.0}) {
        for (double sign : {1.0, -1.0}) {
          const double r = sign * q * l;
          EXPECT_EQ(kernel.value(r, l), 0.0) << "l = " << l << ", r = " << r;
          EXPECT_EQ(kernel.gradient(r, l), 0.0) << "l = " << l << ", r = " << r;
          EXPECT_EQ(kernel.d_dl(r, l), 0.0) << "l = " << l << ", r = " << r;
        }
      }
      EXPECT_GT(kernel.value(1.999 * l, l), 0.0) << "l = " << l;
      EXPECT_GT(kernel.value(-1.999 * l, l), 0.0) << "l = " << l;
      EXPECT_LT(kernel.value(1.999 * l, l), 1e-6 / l) << "l = " << l;  // continuous at the edge of the support
    }
  }
}

// Sum over a uniform lattice of dx * W(x_i - x_j, l) at lattice points x_i.
double lattice_sum(const Kernel& kernel, double dx, double l) {
  double sum = 0.0;
  for (int j = -10; j <= 10; ++j) sum += dx * kernel.value(-j * dx, l);
  return sum;
}

// At l = dx the cubic spline's lattice sum is exactly 2/3 + 2 (1/6) = 1, which makes a still, uniform lake come out
// with its exact depth (the well-balanced and lattice tests in rates_test rely on it); at l = 1.5 dx it is not.
TEST(Kernel, CubicSplineSumsToOneOnLatticeAtRatioOne) {
  const Kernel kernel(KernelType::CubicSpline);
  for (double dx : {0.05, 0.1, 1.0 / 3.0, 2.0, 17.3}) {
    EXPECT_NEAR(lattice_sum(kernel, dx, dx), 1.0, 1e-14) << "dx = " << dx;
  }
  // At l/dx = 1.5: q = 0, 2/3, 4/3 give shapes 2/3, 10/27, 4/81, so the sum is (122/81)/1.5 = 244/243 = 1 + 1/243.
  for (double dx : {0.05, 1.0}) {
    const double sum = lattice_sum(kernel, dx, 1.5 * dx);
    EXPECT_NEAR(sum, 244.0 / 243.0, 1e-14)
        << "measured lattice sum at l/dx = 1.5: " << sum << " (expected 1 + 1/243 = 1.0041152...), dx = " << dx;
    EXPECT_GT(sum - 1.0, 1e-3) << "at l/dx = 1.5 the sum is 1 + O(1e-3), measured " << sum;
  }
}

}  // namespace
}  // namespace swesph
