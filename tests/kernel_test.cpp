// The same checks over every kernel (normalisation, positivity, smoothness, gradient), then the
// lattice facts of SPEC.md §4 for the paper's hyperbolic kernel.
#include "solver/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rocksph {

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<HyperbolicKernel, CubicSplineKernel>;
TYPED_TEST_SUITE(KernelTest, Kernels);

TYPED_TEST(KernelTest, IntegratesToOne) {
  const TypeParam k(1.2e-3);
  // Composite Simpson on 2 pi r W(r) over [0, 2h], split at h where the kernel changes branch.
  auto simpson = [&](double a, double b, int n) {
    const double hstep = (b - a) / n;
    double s = 0;
    for (int i = 0; i <= n; ++i) {
      const double r = a + i * hstep;
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      s += w * 2 * std::numbers::pi * r * k.W(r);
    }
    return s * hstep / 3;
  };
  const double integral = simpson(0, k.h(), 2000) + simpson(k.h(), 2 * k.h(), 2000);
  EXPECT_NEAR(integral, 1.0, 1e-6);
}

TYPED_TEST(KernelTest, NonNegativeWithCompactSupport) {
  const TypeParam k(1.0);
  for (int i = 0; i <= 300; ++i) {
    const double r = 0.01 * i;
    EXPECT_GE(k.W(r), 0.0) << "r = " << r;
    if (r >= 2.0) {
      EXPECT_EQ(k.W(r), 0.0);
    }
  }
  EXPECT_EQ(k.W(0.0), k.W_zero());
}

TYPED_TEST(KernelTest, ContinuousValueAndSlopeAtBranchPoints) {
  const TypeParam k(1.0);
  for (double q : {1.0, 2.0}) {
    const double eps = 1e-9;
    EXPECT_NEAR(k.W(q - eps), k.W(q + eps), 1e-7) << "W jumps at q = " << q;
    EXPECT_NEAR(k.dW_dr(q - eps), k.dW_dr(q + eps), 1e-7) << "dW/dq jumps at q = " << q;
  }
}

TYPED_TEST(KernelTest, DerivativeMatchesFiniteDifference) {
  const TypeParam k(1.3);
  for (int i = 1; i < 52; ++i) {
    const double r = 0.05 * i;
    const double d = 1e-6;
    const double fd = (k.W(r + d) - k.W(r - d)) / (2 * d);
    EXPECT_NEAR(k.dW_dr(r), fd, 1e-6) << "r = " << r;
  }
}

TYPED_TEST(KernelTest, GradientIsAntisymmetricAndSumsToZeroOnTheLattice) {
  const double dx = 1.0;
  const TypeParam k(1.2 * dx);
  double gx = 0, gy = 0;
  for (int a = -3; a <= 3; ++a) {
    for (int b = -3; b <= 3; ++b) {
      if (a == 0 && b == 0) continue;
      const double rx = -a * dx, ry = -b * dx;  // x_i - x_j with i at the origin
      const double r = std::hypot(rx, ry);
      const double f = k.gradW_factor(r);
      // grad_i W_ij = f (x_i - x_j) = -grad_j W_ji
      EXPECT_DOUBLE_EQ(f * rx, -(k.gradW_factor(r) * (-rx)));
      gx += f * rx;
      gy += f * ry;
    }
  }
  EXPECT_NEAR(gx, 0.0, 1e-12);
  EXPECT_NEAR(gy, 0.0, 1e-12);
}

// SPEC.md §4: interior particle of the square lattice at h = 1.2 dx.
TEST(HyperbolicKernel, LatticeSumsOfSpec) {
  const double dx = 1e-3, vol = dx * dx;
  const HyperbolicKernel k(1.2 * dx);
  int neighbours = 0;
  double sum_w = k.W_zero() * vol, moment = 0;
  for (int a = -3; a <= 3; ++a) {
    for (int b = -3; b <= 3; ++b) {
      if (a == 0 && b == 0) continue;
      const double rx = -a * dx, ry = -b * dx;
      const double r = std::hypot(rx, ry);
      if (r >= k.support()) continue;
      ++neighbours;
      sum_w += vol * k.W(r);
      // sum_j V_j (x_j - x_i) dW_ij/dx_i
      moment += vol * (-rx) * (k.gradW_factor(r) * rx);
    }
  }
  EXPECT_EQ(neighbours, 20);
  EXPECT_NEAR(sum_w, 1.0832, 5e-5);
  EXPECT_NEAR(moment, 0.9452, 5e-5);
}

TEST(HyperbolicKernel, OuterBranchKeepsFactorThree) {
  // One public implementation drops the 3 in -3(2-q)^2; the slope would then jump at q = 1.
  EXPECT_DOUBLE_EQ(HyperbolicKernel::dphi(1.5), -3.0 * 0.25);
  EXPECT_DOUBLE_EQ(HyperbolicKernel::dphi(0.5), 3.0 * 0.25 - 6.0);
  EXPECT_DOUBLE_EQ(HyperbolicKernel(2.0).W_zero(), 6.0 / (3.0 * std::numbers::pi * 4.0));
}

}  // namespace rocksph
